#pragma once
// Planar worlds and a path check the planner tests share (test_prm, test_baselines,
// test_lazy_edges).
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <pcaprm/validity/motion_validator.hpp>

namespace pcaprm_test {
// A vertical wall at x in [0.45, 0.55] with a gap y in [0.45, 0.55].
struct wall_with_gap {
    bool is_valid(const Eigen::Vector2d& q) const {
        return !(q.x() >= 0.45 && q.x() <= 0.55 && (q.y() < 0.45 || q.y() > 0.55));
    }
};

// Every waypoint of a path free, and every segment at `resolution` (the planner tests use 10x
// finer than planning).
template <class Space, class Checker>
bool path_free(const Space& space, Checker& checker,
               const std::vector<typename Space::configuration>& path, double resolution) {
    if (path.empty()) return false;
    for (const auto& q : path)
        if (!checker.is_valid(q)) return false;
    pcaprm::discrete_motion_validator mv(space, checker, resolution);
    for (std::size_t i = 1; i < path.size(); ++i)
        if (!mv.is_valid(path[i - 1], path[i])) return false;
    return true;
}
} // namespace pcaprm_test
