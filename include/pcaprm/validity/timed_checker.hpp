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
    // The batched check (collision::fcl_checker::valid_lanes), when the checker has it: timed
    // as one call per configuration.
    static constexpr std::size_t batch_lanes = [] {
        if constexpr (requires { Checker::batch_lanes; })
            return std::size_t{Checker::batch_lanes};
        else
            return std::size_t{0};
    }();
    template <class Configuration>
    requires requires(Checker& c, const Configuration* const* q) { c.valid_lanes(q, 1); }
    [[nodiscard]] unsigned valid_lanes(const Configuration* const* qs, std::size_t n) {
        const auto t0 = std::chrono::steady_clock::now();
        const unsigned ok = inner->valid_lanes(qs, n);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        calls += n;
        return ok;
    }
    template <class Configuration>
    requires requires(Checker& c, const Configuration* const* q) { c.all_valid(q, 1); }
    [[nodiscard]] bool all_valid(const Configuration* const* qs, std::size_t n) {
        const auto t0 = std::chrono::steady_clock::now();
        const bool ok = inner->all_valid(qs, n);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        calls += n;
        return ok;
    }
    template <class C = Checker>
    requires requires(const C& c) { c.lanes_tier(); }
    [[nodiscard]] bool lanes_tier() const { return inner->lanes_tier(); }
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
