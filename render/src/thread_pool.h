// A small fork-join pool for the renderer's stages: parallelFor hands out indices through
// an atomic counter to the workers and the calling thread, and returns when all are done.
// Workers spin briefly between jobs before they sleep, because a frame runs its stages
// back to back and waking a sleeping thread can cost tens of microseconds on a virtual
// machine. The caller never waits for a worker that has not started: once it has taken
// the last index it closes the generation, and a worker that arrives later stays out, so
// a worker descheduled by a busy machine costs nothing. Which thread runs which index is
// not deterministic; callers make their results independent of it.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace skylit::render {

class ThreadPool {
public:
    explicit ThreadPool(int threads);  // total threads including the caller, >= 1
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;
    int size() const { return static_cast<int>(workers_.size()) + 1; }
    // Calls fn(index, threadIndex) for index in [0, count); threadIndex in [0, size()).
    // Not reentrant: one parallelFor at a time per pool.
    void parallelFor(int count, const std::function<void(int, int)>& fn);

private:
    void workerLoop(int threadIndex);
    void runJob(int threadIndex);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    const std::function<void(int, int)>* job_ = nullptr;  // published by generation_
    int jobCount_ = 0;
    std::atomic<int> next_{0};
    std::atomic<int> active_{0};  // workers inside the current generation's job
    std::atomic<int> sleepers_{0};
    std::atomic<std::uint64_t> generation_{0};
    std::atomic<std::uint64_t> closed_{0};  // the last generation the caller has closed
    std::atomic<bool> stop_{false};
};

}  // namespace skylit::render
