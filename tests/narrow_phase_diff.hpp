#pragma once
// The differential test of the analytic narrow phase at checker level (issue 18, item 1): the
// FCL checker of a shipped task with narrow_phase::fcl (the reference) and with
// narrow_phase::analytic, on the same configurations. A disagreement is allowed only where FCL
// itself is within its tolerance of the boundary: its clearance of the configuration (the
// closest pair's distance, or minus its penetration) is within `band` of 0. Used by
// test_narrow_phase (the short version in CTest), tests/tools/narrow_phase_diff (the long one,
// docs/benchmarks.md) and tests/fuzz/fuzz_narrow_phase.cpp.
#include "pcaprm/apps/tx90_sah_checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace pcaprm::testing {

struct narrow_phase_counts {
    std::size_t configurations = 0, free = 0, colliding = 0;
    std::size_t disagree = 0;              // every disagreement
    std::size_t disagree_outside_band = 0; // the ones FCL's clearance does not explain: must be 0
    double largest_disagreeing_gap = 0.0;  // |clearance| of the disagreements, the largest
    std::size_t fcl_calls_fcl = 0, fcl_calls_analytic = 0; // pair tests that reached FCL

    narrow_phase_counts& operator+=(const narrow_phase_counts& o) noexcept {
        configurations += o.configurations;
        free += o.free;
        colliding += o.colliding;
        disagree += o.disagree;
        disagree_outside_band += o.disagree_outside_band;
        largest_disagreeing_gap = std::max(largest_disagreeing_gap, o.largest_disagreeing_gap);
        fcl_calls_fcl += o.fcl_calls_fcl;
        fcl_calls_analytic += o.fcl_calls_analytic;
        return *this;
    }
};

// The two checkers of a task.
struct checker_pair {
    apps::tx90_sah_checker reference, analytic;

    explicit checker_pair(const tasks::task& t)
        : reference(apps::make_tx90_sah_checker(t)), analytic(apps::make_tx90_sah_checker(t)) {
        analytic.set_narrow_phase(collision::narrow_phase::analytic);
    }

    void compare(const robots::tx90_sah::configuration& c, narrow_phase_counts& n,
                 double band = 1e-6) {
        const std::size_t f0 = reference.fcl_calls(), a0 = analytic.fcl_calls();
        const bool want = reference.is_valid(c);
        const bool got = analytic.is_valid(c);
        n.fcl_calls_fcl += reference.fcl_calls() - f0;
        n.fcl_calls_analytic += analytic.fcl_calls() - a0;
        ++n.configurations;
        (want ? n.free : n.colliding) += 1;
        if (want == got) return;
        ++n.disagree;
        const double gap = std::abs(reference.clearance(c));
        n.largest_disagreeing_gap = std::max(n.largest_disagreeing_gap, gap);
        if (!(gap <= band)) ++n.disagree_outside_band;
    }
};

// Configurations of a task as a planner checks them, `n` of each kind: uniform in [0, 1]^11;
// near the goal (+-0.02 and +-0.1 per control, clamped); on edges (a uniform point of the segment
// from the goal to a configuration near it, +-0.05, and of init -> goal).
[[nodiscard]] inline std::vector<robots::tx90_sah::configuration>
planner_like_configurations(const tasks::task& t, std::size_t n, std::uint64_t seed) {
    using configuration = robots::tx90_sah::configuration;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0), s(-1.0, 1.0);
    const auto near = [&](const configuration& c, double r) {
        configuration q;
        for (int i = 0; i < 11; ++i)
            q(i) = std::clamp(c(i) + r * s(rng), 0.0, 1.0);
        return q;
    };
    std::vector<configuration> out;
    out.reserve(5 * n);
    for (std::size_t k = 0; k < n; ++k) {
        configuration q;
        for (int i = 0; i < 11; ++i)
            q(i) = u(rng);
        out.push_back(q);
        out.push_back(near(t.goal, 0.02));
        out.push_back(near(t.goal, 0.1));
        const configuration e = near(t.goal, 0.05);
        out.push_back(t.goal + u(rng) * (e - t.goal));
        out.push_back(t.init + u(rng) * (t.goal - t.init));
    }
    return out;
}

} // namespace pcaprm::testing
