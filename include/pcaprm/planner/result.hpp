#pragma once
// What a planning run returns: success, the path and the counters the paper and the benchmarks
// report.
#include <cstddef>
#include <string>
#include <vector>

namespace pcaprm {

enum class plan_status {
    solved,
    budget_exhausted, // max_samples collision-checked samples without a solution
    sampling_stalled, // the samplers kept producing nothing to check (e.g. IK always failing)
    invalid_start,    // start configuration in collision
    invalid_goal,     // goal configuration in collision
    stopped,          // the caller's stop condition (solve's `stop`) ended the query
};

[[nodiscard]] constexpr const char* to_string(plan_status s) noexcept {
    switch (s) {
    case plan_status::solved:
        return "solved";
    case plan_status::budget_exhausted:
        return "budget exhausted";
    case plan_status::sampling_stalled:
        return "sampling stalled";
    case plan_status::invalid_start:
        return "invalid start";
    case plan_status::invalid_goal:
        return "invalid goal";
    case plan_status::stopped:
        return "stopped";
    }
    return "unknown";
}

template <class Q>
struct plan_result {
    plan_status status = plan_status::budget_exhausted;
    std::vector<Q> path;          // start ... goal, straight segments between waypoints
    std::size_t samples = 0;      // configurations collision-checked by the samplers (caption)
    std::size_t attempts = 0;     // sampler attempts that checked anything (authors' count)
    std::size_t free_samples = 0; // of those, free ones added to the roadmap
    std::size_t nodes = 0;        // roadmap vertices (free samples + start + goal)
    std::size_t edges = 0;
    std::size_t motion_checks = 0;               // segments validated
    std::size_t motion_config_checks = 0;        // configurations checked inside those segments
    std::size_t failed_motions = 0;              // of the segments, those found in collision
    std::size_t failed_motion_config_checks = 0; // the configurations checked on those
    std::size_t lazy_rejected_edges = 0; // lazy edges: edges of candidate paths found in collision
    std::size_t collision_checks = 0; // all single-configuration checks (samples + motions + ends)
    std::size_t pca_set_size = 0;     // |S| at the end (PCA strategy)
    std::size_t rejected_edges = 0;   // edges removed by the final-path verification
    // motion_check certified: the path's edges proved free by the checker (motion_certified),
    // and the clearance bounds and configurations that took.
    std::size_t certified_motions = 0;
    std::size_t certification_queries = 0;
    std::size_t certification_configurations = 0;
    double time_s = 0.0;
    std::string message; // human-readable reason on failure

    [[nodiscard]] bool solved() const noexcept { return status == plan_status::solved; }
};

} // namespace pcaprm
