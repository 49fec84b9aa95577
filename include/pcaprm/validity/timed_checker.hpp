#pragma once
// A checker wrapper that counts and times every check of the checker it points to: the
// benchmarks' collision-time share (bench_table1, bench_mbm), for any checker and configuration
// type. steady_clock, two reads per check: ~40 ns against several microseconds per FCL check.
//
//   auto base = apps::make_tx90_sah_checker(task);
//   timed_checker<decltype(base)> timed{&base};
//   auto r = apps::plan_grasp(timed, task, kind, rng, options);   // timed.seconds, timed.calls
#include <chrono>
#include <cstddef>

namespace pcaprm {

template <class Checker>
struct timed_checker {
    Checker* inner = nullptr;
    double seconds = 0.0;
    std::size_t calls = 0;
    template <class Configuration>
    [[nodiscard]] bool is_valid(const Configuration& q) {
        const auto t0 = std::chrono::steady_clock::now();
        const bool ok = inner->is_valid(q);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++calls;
        return ok;
    }
    // The certified motion check, when the checker has it (timed as checking time too).
    template <class Configuration>
    requires requires(Checker& c, const Configuration& q) { c.motion_certified(q, q); }
    [[nodiscard]] bool motion_certified(const Configuration& a, const Configuration& b) {
        const auto t0 = std::chrono::steady_clock::now();
        const bool ok = inner->motion_certified(a, b);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return ok;
    }
    template <class C = Checker>
    requires requires(const C& c) { c.certification_counts(); }
    [[nodiscard]] auto certification_counts() const { return inner->certification_counts(); }
};

} // namespace pcaprm
