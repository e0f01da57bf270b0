// Fork-join pool for the renderer's stages.
#include "thread_pool.h"

namespace skylit::render {

ThreadPool::ThreadPool(int threads) {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
}

void ThreadPool::runJob(const std::function<void(int, int)>& fn, int count, int threadIndex) {
    for (;;) {
        const int i = next_.fetch_add(1, std::memory_order_relaxed);
        if (i >= count) break;
        fn(i, threadIndex);
    }
}

void ThreadPool::workerLoop(int threadIndex) {
    std::uint64_t seen = 0;
    for (;;) {
        const std::function<void(int, int)>* job = nullptr;
        int count = 0;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            // A worker that wakes after its generation finished finds no job and sleeps
            // again; one that takes the job is counted in busy_, which the caller awaits.
            job = job_;
            count = jobCount_;
            if (!job) continue;
            ++busy_;
        }
        runJob(*job, count, threadIndex);
        {
            std::lock_guard lock(mutex_);
            if (--busy_ == 0) done_.notify_one();
        }
    }
}

void ThreadPool::parallelFor(int count, const std::function<void(int, int)>& fn) {
    if (count <= 0) return;
    if (workers_.empty() || count == 1) {
        for (int i = 0; i < count; ++i) fn(i, 0);
        return;
    }
    {
        std::lock_guard lock(mutex_);
        job_ = &fn;
        jobCount_ = count;
        next_.store(0, std::memory_order_relaxed);
        ++generation_;
    }
    wake_.notify_all();
    runJob(fn, count, 0);
    std::unique_lock lock(mutex_);
    // A worker that has not woken yet for this generation would still run the job; wait
    // until every index is taken and every worker that joined has finished.
    done_.wait(lock, [&] { return busy_ == 0 && next_.load(std::memory_order_relaxed) >= jobCount_; });
    job_ = nullptr;
}

}  // namespace skylit::render
