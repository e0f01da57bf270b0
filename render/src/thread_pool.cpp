// Fork-join pool for the renderer's stages. A worker enters a generation by counting
// itself in active_ and then checking that the caller has not closed it; the caller
// closes it after its own share and waits only for workers that entered. Both sides use
// sequentially consistent operations, so either the worker sees the close and stays out,
// or the caller sees the worker and waits: a worker never runs a stale job.
#include "thread_pool.h"

#include <algorithm>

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
}  // namespace

ThreadPool::ThreadPool(int threads) : shares_(static_cast<std::size_t>(std::max(threads, 1))) {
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
    const int n = static_cast<int>(shares_.size());
    // Own share first, then the others' in turn. A cursor only grows, so an index is taken
    // once whoever takes it.
    for (int k = 0; k < n; ++k) {
        Share& s = shares_[static_cast<std::size_t>((threadIndex + k) % n)];
        for (;;) {
            const int i = s.next.fetch_add(1, std::memory_order_relaxed);
            if (i >= s.end) break;
            fn(i, threadIndex);
        }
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
        active_.fetch_add(1);
        if (closed_.load() < seen) runJob(threadIndex);
        active_.fetch_sub(1);
    }
}

void ThreadPool::parallelFor(int count, const std::function<void(int, int)>& fn, const int* split) {
    if (count <= 0) return;
    if (workers_.empty() || count == 1) {
        for (int i = 0; i < count; ++i) fn(i, 0);
        return;
    }
    job_ = &fn;
    const int n = size();
    for (int t = 0; t < n; ++t) {
        const int lo = split ? split[t] : static_cast<int>(static_cast<std::int64_t>(count) * t / n);
        const int hi = split ? split[t + 1] : static_cast<int>(static_cast<std::int64_t>(count) * (t + 1) / n);
        shares_[static_cast<std::size_t>(t)].next.store(lo, std::memory_order_relaxed);
        shares_[static_cast<std::size_t>(t)].end = hi;
    }
    const std::uint64_t gen = generation_.fetch_add(1) + 1;  // publishes the job
    if (sleepers_.load() > 0) {
        std::lock_guard lock(mutex_);
        wake_.notify_all();
    }
    runJob(0);
    closed_.store(gen);
    while (active_.load() != 0) SKYLIT_PAUSE();
}

}  // namespace skylit::render
