#pragma once
// The benchmarks' run seeds and medians, with no dependency: bench_runner.hpp and the standalone
// side-by-side programs (check_side_by_side.cpp, edge_checks.cpp) share them.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bench {

[[nodiscard]] constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

// The seed of run `run` (0-based) under --seed `base`. The same run index gets the same seed for
// every task, sampler and grid cell (common random numbers across the compared configurations).
[[nodiscard]] constexpr std::uint64_t run_seed(std::uint64_t base, std::size_t run) noexcept {
    return splitmix64(splitmix64(base) ^ (0xD1B54A32D192ED03ULL * (run + 1)));
}

// The median of v (the mean of the two middle values for an even count; 0 for none).
[[nodiscard]] inline double median_of(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

} // namespace bench
