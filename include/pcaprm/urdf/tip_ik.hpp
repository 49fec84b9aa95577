#pragma once
// Numeric IK for the tip of a urdf_robot, and the region family the planner needs for it.
//
// solve_tip(robot, p, q, seed, rng, options): damped least squares on the tip position (3-D) or,
// with an orientation q, the full pose (6-D: position error in m, rotation error as an angle-axis
// vector in rad, equal weights), with the geometric Jacobian of the frames
// (urdf_robot::tip_jacobian):
//     dx = J^T (J J^T + lambda^2 I)^-1 e,   |dx| <= max_step,   x <- clamp(x + dx, limits)
// from the seed (clamped into the limits), then from `restarts` configurations drawn uniformly in
// the limits from the caller's engine. An attempt ends when the tip is within the tolerances
// (success), after max_iterations, or after `stall_iterations` iterations without a 1% decrease of
// the error. std::nullopt when no attempt converged. Every returned configuration is within the
// limits.
//
// tip_projection (pos(c) = the tip position) and tip_position_lift (IK from the region's centre
// configuration perturbed by U(-perturbation, +perturbation) per joint, no restarts, few
// iterations: it is on the sampling hot path) make
//     urdf_tip_regions = ball_regions<Eigen::VectorXd, tip_projection, tip_position_lift>
// a region_family.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <optional>
#include <utility>

#include "../error.hpp"
#include "../planner/region_family.hpp"
#include "../random.hpp"
#include "urdf_robot.hpp"

namespace pcaprm::robots {

struct ik_options {
    double position_tolerance = 1e-4;    // m
    double orientation_tolerance = 1e-3; // rad
    int max_iterations = 200;            // per attempt
    int restarts = 20;                   // random restarts after the seed's attempt
    double damping = 0.05;               // lambda
    double max_step = 0.5;               // largest |dx| of one iteration (rad or m)
    int stall_iterations = 20;           // give up an attempt without progress for this many

    void validate() const {
        detail::require_positive(position_tolerance, "ik_options::position_tolerance");
        detail::require_positive(orientation_tolerance, "ik_options::orientation_tolerance");
        detail::require_positive(damping, "ik_options::damping");
        detail::require_positive(max_step, "ik_options::max_step");
        detail::require_count_in(max_iterations, 1, 1'000'000, "ik_options::max_iterations");
        detail::require_count_in(restarts, 0, 1'000'000, "ik_options::restarts");
        detail::require_count_in(stall_iterations, 1, 1'000'000, "ik_options::stall_iterations");
    }
};

namespace ik_detail {

// One damped-least-squares descent from x (in place). True when converged.
template <int Rows>
[[nodiscard]] bool
descend(const urdf_robot& r, const Eigen::Vector3d& p, const std::optional<Eigen::Quaterniond>& q,
        Eigen::VectorXd& x, const ik_options& o, urdf_robot::frames_type& frames,
        Eigen::Matrix<double, 6, Eigen::Dynamic>& jacobian, Eigen::VectorXd& dx) {
    const std::size_t tip = r.tip_link();
    const Eigen::Matrix3d target = q ? q->normalized().toRotationMatrix() : Eigen::Matrix3d();
    double best = INFINITY;
    int stalled = 0;
    for (int it = 0;; ++it) {
        r.link_frames(x, frames);
        const Eigen::Isometry3d& t = frames[tip];
        Eigen::Matrix<double, Rows, 1> e;
        e.template head<3>() = p - t.translation();
        double err_p = e.template head<3>().norm(), err_r = 0.0;
        if constexpr (Rows == 6) {
            const Eigen::AngleAxisd aa(target * t.linear().transpose());
            e.template tail<3>() = aa.angle() * aa.axis();
            err_r = std::abs(aa.angle());
        }
        if (err_p <= o.position_tolerance && err_r <= o.orientation_tolerance) return true;
        if (it >= o.max_iterations) return false;
        const double err = e.norm();
        if (err < 0.99 * best) {
            best = err;
            stalled = 0;
        } else if (++stalled >= o.stall_iterations) {
            return false;
        }
        r.tip_jacobian(frames, jacobian);
        const auto a = jacobian.template topRows<Rows>();
        Eigen::Matrix<double, Rows, Rows> m = a * a.transpose();
        m.diagonal().array() += o.damping * o.damping;
        const Eigen::Matrix<double, Rows, 1> y = m.ldlt().solve(e);
        dx.noalias() = a.transpose() * y;
        const double step = dx.norm();
        if (step > o.max_step) dx *= o.max_step / step;
        x = (x + dx).cwiseMax(r.lower()).cwiseMin(r.upper());
    }
}

} // namespace ik_detail

template <random_engine Rng>
[[nodiscard]] std::optional<Eigen::VectorXd>
solve_tip(const urdf_robot& r, const Eigen::Vector3d& p, const std::optional<Eigen::Quaterniond>& q,
          const Eigen::VectorXd& seed, Rng& rng, const ik_options& o = {}) {
    o.validate();
    detail::require_dimension(seed, static_cast<long>(r.dimension()), "IK seed");
    detail::require_finite(seed, "IK seed");
    detail::require_finite(p, "IK target position");
    if (q) detail::require_finite(q->coeffs(), "IK target orientation");
    if (q && !(q->norm() > 1e-12))
        throw error(errc::invalid_parameter, "IK target orientation is a zero quaternion");
    urdf_robot::frames_type frames(r.link_count());
    Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(6, static_cast<Eigen::Index>(r.dimension()));
    Eigen::VectorXd dx(static_cast<Eigen::Index>(r.dimension()));
    Eigen::VectorXd x = seed.cwiseMax(r.lower()).cwiseMin(r.upper());
    for (int attempt = 0; attempt <= o.restarts; ++attempt) {
        if (attempt > 0)
            for (Eigen::Index k = 0; k < x.size(); ++k)
                x[k] = uniform(rng, r.lower()[k], r.upper()[k]);
        const bool ok = q ? ik_detail::descend<6>(r, p, q, x, o, frames, jacobian, dx)
                          : ik_detail::descend<3>(r, p, q, x, o, frames, jacobian, dx);
        if (ok) return x;
    }
    return std::nullopt;
}

// pos(c): the tip position of the robot.
struct tip_projection {
    std::shared_ptr<const urdf_robot> robot;
    [[nodiscard]] Eigen::Vector3d operator()(const Eigen::VectorXd& c) const {
        return robot->tip_position(c);
    }
};

// The lift's IK: a short descent, no restarts (a failed draw is cheap for the planner).
[[nodiscard]] inline ik_options lift_ik_options() {
    ik_options o;
    o.max_iterations = 30;
    o.restarts = 0;
    o.stall_iterations = 8;
    return o;
}

// A configuration whose tip is at p, near `centre`: IK from centre + U(-perturbation,
// +perturbation) per joint (clamped into the limits). std::nullopt when it does not converge.
struct tip_position_lift {
    std::shared_ptr<const urdf_robot> robot;
    double perturbation = 0.1; // rad (or m for a prismatic joint); 0: start at the centre
    ik_options ik = lift_ik_options();

    template <random_engine Rng>
    [[nodiscard]] std::optional<Eigen::VectorXd>
    operator()(const Eigen::Vector3d& p, const Eigen::VectorXd& centre, Rng& rng) const {
        if (!(perturbation >= 0.0) || !std::isfinite(perturbation))
            throw error(errc::invalid_parameter,
                        "tip_position_lift::perturbation must be finite and >= 0");
        Eigen::VectorXd seed = centre;
        if (perturbation > 0.0)
            for (Eigen::Index k = 0; k < seed.size(); ++k)
                seed[k] += uniform(rng, -perturbation, perturbation);
        return solve_tip(*robot, p, std::nullopt, seed, rng, ik);
    }
};

using urdf_tip_regions =
    ball_regions<Eigen::VectorXd, tip_projection, tip_position_lift, tip_position_lift>;

[[nodiscard]] inline urdf_tip_regions make_tip_regions(std::shared_ptr<const urdf_robot> robot,
                                                       double perturbation = 0.1) {
    tip_position_lift lift{robot, perturbation};
    return urdf_tip_regions(tip_projection{std::move(robot)}, lift, lift);
}

static_assert(region_family<urdf_tip_regions, Eigen::VectorXd>);

} // namespace pcaprm::robots
