#pragma once
// Planar worlds the planner tests share (test_prm, test_baselines).
#include <Eigen/Core>

namespace pcaprm_test {
// A vertical wall at x in [0.45, 0.55] with a gap y in [0.45, 0.55].
struct wall_with_gap {
    bool is_valid(const Eigen::Vector2d& q) const {
        return !(q.x() >= 0.45 && q.x() <= 0.55 && (q.y() < 0.45 || q.y() > 0.55));
    }
};
} // namespace pcaprm_test
