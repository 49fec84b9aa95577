#pragma once
// A rotation perturbed in Kuffner's 3-parameter quaternion coordinates (s, u1, u2) in [0,1]^3
// (Kuffner, ICRA 2004; the parameterisation Kautham uses for SE(3)): the orientation part of the
// hand-arm lifts (robots/tx90_sah/regions.hpp) and of any tip-pose lift. See regions.hpp for the
// size of the rotation a perturbation d gives.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pcaprm/random.hpp"

namespace pcaprm::robots {

// ---------------------------------------------------------------------------------------------
// Kuffner's 3-parameter quaternion coordinates

struct kuffner_coordinates {
    double s = 0.0, u1 = 0.0, u2 = 0.0;
};

[[nodiscard]] inline kuffner_coordinates to_kuffner(const Eigen::Quaterniond& q) noexcept {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    const Eigen::Quaterniond n = q.normalized();
    return {std::clamp(n.z() * n.z() + n.w() * n.w(), 0.0, 1.0), std::atan2(n.x(), n.y()) / two_pi,
            std::atan2(n.z(), n.w()) / two_pi};
}

[[nodiscard]] inline Eigen::Quaterniond from_kuffner(const kuffner_coordinates& k) noexcept {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    const double s = std::clamp(k.s, 0.0, 1.0);
    const double s1 = std::sqrt(1.0 - s), s2 = std::sqrt(s);
    const double t1 = two_pi * k.u1, t2 = two_pi * k.u2;
    // Eigen's constructor order is (w, x, y, z).
    return Eigen::Quaterniond(s2 * std::cos(t2), s1 * std::sin(t1), s1 * std::cos(t1),
                              s2 * std::sin(t2));
}

// The rotation r perturbed by U(-d, +d) on each Kuffner coordinate (s clamped to [0, 1]).
template <random_engine Rng>
[[nodiscard]] Eigen::Matrix3d perturb_orientation(const Eigen::Matrix3d& r, double d, Rng& rng) {
    if (d <= 0.0) return r;
    kuffner_coordinates k = to_kuffner(Eigen::Quaterniond(r));
    k.s = std::clamp(k.s + uniform(rng, -d, d), 0.0, 1.0);
    k.u1 += uniform(rng, -d, d);
    k.u2 += uniform(rng, -d, d);
    return from_kuffner(k).normalized().toRotationMatrix();
}

} // namespace pcaprm::robots
