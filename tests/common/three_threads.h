// A lent parallel-for for tests of the per-object stages: it runs the chunks on three
// threads, each taking every third chunk in reverse order, so that a chunk writing
// outside its own objects, or a result that depends on the order or the partition, shows.
#pragma once

#include <functional>
#include <thread>
#include <vector>

namespace skylit::test {

inline void threeThreadsReversed(int n, const std::function<void(int)>& fn) {
    std::vector<std::thread> ts;
    for (int k = 0; k < 3; ++k) {
        ts.emplace_back([&, k] {
            for (int i = n - 1 - k; i >= 0; i -= 3) fn(i);
        });
    }
    for (auto& t : ts) t.join();
}

}  // namespace skylit::test
