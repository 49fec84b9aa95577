// The long checker-level differential test of the analytic narrow phase (issue 18, item 1):
//
//   narrow_phase_diff [PER_KIND [SEED]]
//
// For every shipped task, 5 x PER_KIND (default 50,000: 250,000 per task, 10^6 in all)
// planner-like configurations (tests/narrow_phase_diff.hpp: uniform, near the goal, on edges),
// each checked by the task's FCL checker with narrow_phase::fcl and with narrow_phase::analytic.
// Prints one line per task and the totals; exit code 1 if a disagreement is not within 1e-6 m
// of touching by FCL's clearance, 2 on bad arguments. docs/benchmarks.md has the numbers.
#include "../narrow_phase_diff.hpp"

#include <pcaprm/apps/task_files.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

namespace {
// A whole number in [lo, hi], or -1.
long long count_argument(const char* s, long long lo, long long hi) {
    try {
        std::size_t used = 0;
        const long long v = std::stoll(s, &used);
        return used == std::string(s).size() && v >= lo && v <= hi ? v : -1;
    } catch (const std::exception&) {
        return -1;
    }
}
} // namespace

int main(int argc, char** argv) {
    long long per_kind = 50000, seed = 1;
    if (argc > 3 || (argc > 1 && (per_kind = count_argument(argv[1], 1, 10000000)) < 0) ||
        (argc > 2 && (seed = count_argument(argv[2], 0, 1LL << 62)) < 0)) {
        std::fprintf(stderr, "usage: narrow_phase_diff [PER_KIND in [1, 10^7] [SEED >= 0]]\n");
        return 2;
    }
    using namespace pcaprm;
    testing::narrow_phase_counts total;
    for (const auto& name : apps::shipped_task_names()) {
        const auto t = apps::load_task(name);
        testing::checker_pair checkers(t);
        const auto cs = testing::planner_like_configurations(t, static_cast<std::size_t>(per_kind),
                                                             static_cast<std::uint64_t>(seed));
        testing::narrow_phase_counts n;
        const auto t0 = std::chrono::steady_clock::now();
        for (const auto& c : cs)
            checkers.compare(c, n);
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("%s: %zu configurations (%zu free, %zu colliding), %zu disagreements (%zu "
                    "outside the 1e-6 m band, largest |clearance| %.3g m), pair tests reaching "
                    "FCL: %zu (fcl) / %zu (analytic), %.1f s\n",
                    name.c_str(), n.configurations, n.free, n.colliding, n.disagree,
                    n.disagree_outside_band, n.largest_disagreeing_gap, n.fcl_calls_fcl,
                    n.fcl_calls_analytic, s);
        total += n;
    }
    std::printf("total: %zu configurations, %zu disagreements, %zu outside the band\n",
                total.configurations, total.disagree, total.disagree_outside_band);
    return total.disagree_outside_band == 0 ? 0 : 1;
}
