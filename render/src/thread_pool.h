// A small fork-join pool: parallelFor hands out indices through an atomic counter to the
// workers and the calling thread, and returns when all are done. Which thread runs which
// index is not deterministic; callers make results independent of it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace skylit::render {

class ThreadPool {
public:
    explicit ThreadPool(int threads);  // total threads including the caller, >= 1
    ~ThreadPool();
    int size() const { return static_cast<int>(workers_.size()) + 1; }
    // Calls fn(index, threadIndex) for index in [0, count); threadIndex in [0, size()).
    void parallelFor(int count, const std::function<void(int, int)>& fn);

private:
    void workerLoop(int threadIndex);
    void runJob(const std::function<void(int, int)>& fn, int count, int threadIndex);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(int, int)>* job_ = nullptr;
    int jobCount_ = 0;
    std::atomic<int> next_{0};
    int busy_ = 0;
    std::uint64_t generation_ = 0;
    bool stop_ = false;
};

}  // namespace skylit::render
