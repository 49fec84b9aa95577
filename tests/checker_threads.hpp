#pragma once
// Test helper: the verdicts of copies of one checker on two threads, each copy checking every
// configuration in order (what the benchmarks' thread pools do with a prototype checker).
#include <array>
#include <cstddef>
#include <thread>
#include <vector>

namespace pcaprm_test {

template <class Checker, class Configurations>
[[nodiscard]] std::array<std::vector<char>, 2> verdicts_on_two_threads(const Checker& prototype,
                                                                       const Configurations& cs) {
    std::array<std::vector<char>, 2> got{std::vector<char>(cs.size()),
                                         std::vector<char>(cs.size())};
    std::vector<std::thread> threads;
    for (std::size_t w = 0; w < 2; ++w)
        threads.emplace_back([&, w] {
            auto mine = prototype; // one checker per thread
            for (std::size_t k = 0; k < cs.size(); ++k)
                got[w][k] = mine.is_valid(cs[k]);
        });
    for (auto& th : threads)
        th.join();
    return got;
}

} // namespace pcaprm_test
