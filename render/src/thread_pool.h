// A small fork-join pool for the renderer's stages: parallelFor gives each thread (the
// workers and the calling thread) a contiguous share of the indices, which it takes
// through its own atomic cursor; a thread that runs out takes what is left of the
// others' shares. It returns when all are done. Shares, not one shared counter, because
// the same index then goes to the same thread frame after frame, so the data a block or
// a tile row writes stays in that core's cache: on the 2-vCPU VM, a 1280x720 clear whose
// rows changed threads every frame ran 1.5x slower on 2 threads than on 1.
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
    // Thread t's share is [split[t], split[t + 1]); without `split` (size() + 1 ascending
    // boundaries from 0 to count), equal shares. Not reentrant: one parallelFor at a time
    // per pool.
    void parallelFor(int count, const std::function<void(int, int)>& fn, const int* split = nullptr);

private:
    void workerLoop(int threadIndex);
    void runJob(int threadIndex);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    const std::function<void(int, int)>* job_ = nullptr;  // published by generation_
    struct alignas(64) Share {                            // a line each: the cursors are bumped by different threads
        std::atomic<int> next{0};
        int end = 0;
    };
    std::vector<Share> shares_;   // per thread
    std::atomic<int> active_{0};  // workers inside the current generation's job
    std::atomic<int> sleepers_{0};
    std::atomic<std::uint64_t> generation_{0};
    std::atomic<std::uint64_t> closed_{0};  // the last generation the caller has closed
    std::atomic<bool> stop_{false};
};

}  // namespace skylit::render
