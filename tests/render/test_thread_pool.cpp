// The renderer's fork-join pool (render/src/thread_pool.h): every index runs exactly once
// whatever the thread count, with equal or given shares, empty shares and shares that
// others must finish; a thread's own share goes to it when nobody has to steal; and many
// short jobs back to back (the frame's stages) never run a stale job or lose an index.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "../../render/src/thread_pool.h"

namespace {

using skylit::render::ThreadPool;

// Runs count indices through the pool and checks each ran once and on a valid thread.
void expectEachOnce(ThreadPool& pool, int count, const int* split) {
    std::vector<std::atomic<int>> hits(static_cast<std::size_t>(count));
    std::atomic<bool> badThread{false};
    pool.parallelFor(
        count,
        [&](int i, int t) {
            hits[static_cast<std::size_t>(i)].fetch_add(1);
            if (t < 0 || t >= pool.size()) badThread = true;
        },
        split);
    for (int i = 0; i < count; ++i)
        ASSERT_EQ(hits[static_cast<std::size_t>(i)].load(), 1) << "index " << i << " of " << count;
    EXPECT_FALSE(badThread.load());
}

TEST(ThreadPool, EveryIndexRunsOnceForAnyCountAndThreadCount) {
    for (int threads : {1, 2, 3, 5}) {
        ThreadPool pool(threads);
        for (int count = 0; count <= 40; ++count) expectEachOnce(pool, count, nullptr);
        for (int rep = 0; rep < 2000; ++rep) expectEachOnce(pool, 1 + rep % 17, nullptr);
    }
}

TEST(ThreadPool, GivenSharesIncludingEmptyOnesAreAllRun) {
    ThreadPool pool(3);
    const int shares[][4] = {{0, 0, 0, 10}, {0, 10, 10, 10}, {0, 1, 9, 10}, {0, 5, 5, 10}};
    for (const auto& s : shares) {
        for (int rep = 0; rep < 200; ++rep) expectEachOnce(pool, 10, s);
    }
}

TEST(ThreadPool, AThreadKeepsItsOwnShareWhenNobodySteals) {
    // Each index sleeps long enough that a thread busy with its own share never runs out
    // before the other has started; then each share stays with its owner.
    ThreadPool pool(2);
    const int split[3] = {0, 4, 8};
    int kept = 0;
    for (int rep = 0; rep < 5; ++rep) {
        std::vector<int> ranOn(8, -1);
        pool.parallelFor(
            8,
            [&](int i, int t) {
                ranOn[static_cast<std::size_t>(i)] = t;
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            },
            split);
        bool own = true;
        for (int i = 0; i < 8; ++i) own = own && ranOn[static_cast<std::size_t>(i)] == (i < 4 ? 0 : 1);
        kept += own ? 1 : 0;
    }
    // A worker that a busy machine starts more than 20 ms late loses indices to the caller,
    // so one round in five is asked for; with one shared counter the two threads would
    // interleave the indices and no round would keep its shares.
    EXPECT_GE(kept, 1);
}

TEST(ThreadPool, WorkDoneInTheJobIsVisibleAfterItReturns) {
    ThreadPool pool(2);
    std::vector<long> out(1000);
    for (int rep = 0; rep < 500; ++rep) {
        pool.parallelFor(static_cast<int>(out.size()), [&](int i, int) { out[static_cast<std::size_t>(i)] = i * rep; });
        for (std::size_t i = 0; i < out.size(); ++i) ASSERT_EQ(out[i], static_cast<long>(i) * rep);
    }
}

}  // namespace
