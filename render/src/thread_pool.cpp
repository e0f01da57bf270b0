// Fork-join pool for the renderer's stages. Every worker takes part in every generation
// (it may find no index left), and parallelFor waits until all have finished, so a worker
// can never run a stale job or miss a generation.
#include "thread_pool.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define SKYLIT_PAUSE() _mm_pause()
#else
#define SKYLIT_PAUSE() std::this_thread::yield()
#endif

namespace skylit::render {

namespace {
// About 50-100 microseconds of pause instructions before a worker blocks.
constexpr int kSpinIterations = 20000;
}

ThreadPool::ThreadPool(int threads) {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

ThreadPool::~ThreadPool() {
    stop_.store(true);
    generation_.fetch_add(1);
    {
        std::lock_guard lock(mutex_);
        wake_.notify_all();
    }
    for (auto& t : workers_) t.join();
}

void ThreadPool::runJob(int threadIndex) {
    const auto& fn = *job_;
    const int count = jobCount_;
    for (;;) {
        const int i = next_.fetch_add(1, std::memory_order_relaxed);
        if (i >= count) break;
        fn(i, threadIndex);
    }
}

void ThreadPool::workerLoop(int threadIndex) {
    std::uint64_t seen = 0;
    for (;;) {
        int spins = 0;
        while (generation_.load() == seen && spins < kSpinIterations) {
            SKYLIT_PAUSE();
            ++spins;
        }
        if (generation_.load() == seen) {
            std::unique_lock lock(mutex_);
            sleepers_.fetch_add(1);
            wake_.wait(lock, [&] { return generation_.load() != seen; });
            sleepers_.fetch_sub(1);
        }
        seen = generation_.load();
        if (stop_.load()) return;
        runJob(threadIndex);
        pending_.fetch_sub(1, std::memory_order_release);
    }
}

void ThreadPool::parallelFor(int count, const std::function<void(int, int)>& fn) {
    if (count <= 0) return;
    if (workers_.empty() || count == 1) {
        for (int i = 0; i < count; ++i) fn(i, 0);
        return;
    }
    job_ = &fn;
    jobCount_ = count;
    next_.store(0, std::memory_order_relaxed);
    pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1);  // publishes the job (sequentially consistent)
    if (sleepers_.load() > 0) {
        std::lock_guard lock(mutex_);
        wake_.notify_all();
    }
    runJob(0);
    while (pending_.load(std::memory_order_acquire) != 0) SKYLIT_PAUSE();
}

}  // namespace skylit::render
