#pragma once
// Stäubli TX90 6-axis arm: modified-DH forward kinematics and closed-form inverse kinematics
// (spherical wrist, up to 8 solutions). Metres and radians throughout.
//
// Source of every number below: Kautham TX90_RHand.dh (iocroblab/kautham, branch KauthamPublic,
// commit 1b621d8a), joints Shoulder..Tcp; speeds from the ROS-Industrial TX90 description
// (staubli_experimental / staubli_tx90_support, citing the Stäubli TX90 instruction manual).

#include "modified_dh.hpp"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>

namespace pcaprm::robots::tx90 {

using vector6 = Eigen::Matrix<double, 6, 1>;

inline constexpr std::size_t joint_count = 6;
inline constexpr double deg = std::numbers::pi / 180.0;

// Craig modified DH: link_i = link_{i-1} * RotX(alpha) * TransX(a) * RotZ(theta_offset + q) *
// TransZ(d).
struct dh_row {
    double alpha;        // alpha_{i-1} [rad]
    double a;            // a_{i-1} [m]
    double theta_offset; // added to the joint value [rad]
    double d;            // d_i [m]
};

// Kautham TX90_RHand.dh (mm -> m, deg -> rad).
inline constexpr std::array<dh_row, joint_count> dh{{
    {0.0, 0.0, 0.0, 0.478},                   // 1 Shoulder
    {-90.0 * deg, 0.050, -90.0 * deg, 0.050}, // 2 ForeArm (d = 50: shoulder lateral offset)
    {0.0, 0.425, 90.0 * deg, 0.0},            // 3 Elbow
    {90.0 * deg, 0.0, 0.0, 0.425},            // 4 Arm
    {-90.0 * deg, 0.0, 0.0, 0.0},             // 5 Wrist
    {90.0 * deg, 0.0, 0.0, 0.100},            // 6 Tcp (flange)
}};

// Joint limits, Kautham TX90_RHand.dh.
inline constexpr std::array<double, joint_count> lower{-180.0 * deg, -130.0 * deg, -145.0 * deg,
                                                       -270.0 * deg, -115.0 * deg, -270.0 * deg};
inline constexpr std::array<double, joint_count> upper{180.0 * deg, 147.5 * deg, 145.0 * deg,
                                                       270.0 * deg, 140.0 * deg, 270.0 * deg};
// Maximum joint speeds [rad/s], ROS-Industrial staubli_tx90_support (TX90 instruction manual).
inline constexpr std::array<double, joint_count> max_speed{400.0 * deg, 400.0 * deg, 430.0 * deg,
                                                           540.0 * deg, 475.0 * deg, 760.0 * deg};

// OPW parameters of the same geometry [m], derived from the table above (b = shoulder lateral
// offset d2, a2 = 0: no forearm offset, c2 = c3: equal upper arm and forearm).
namespace opw {
inline constexpr double a1 = 0.050, a2 = 0.0, b = 0.050;
inline constexpr double c1 = 0.478, c2 = 0.425, c3 = 0.425, c4 = 0.100;
} // namespace opw

[[nodiscard]] inline bool within_limits(const vector6& q) noexcept {
    for (std::size_t i = 0; i < joint_count; ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        if (!(q(k) >= lower[i] && q(k) <= upper[i])) return false;
    }
    return true;
}

namespace tx90_detail {

using robots::modified_dh; // robots/modified_dh.hpp

// Angle wrapped to (-pi, pi].
[[nodiscard]] inline double wrap(double x) noexcept {
    x = std::remainder(x, 2.0 * std::numbers::pi);
    return x <= -std::numbers::pi ? x + 2.0 * std::numbers::pi : x;
}

} // namespace tx90_detail

// Frames after joints 1..6 in world coordinates; frames[5] is the flange.
inline void forward_kinematics(const vector6& q, const Eigen::Isometry3d& base,
                               std::array<Eigen::Isometry3d, joint_count>& frames) noexcept {
    // The rows' twists' cosines and sines, computed once (the same bits as modified_dh's).
    static const std::array<dh_link, joint_count> links = [] {
        std::array<dh_link, joint_count> out;
        for (std::size_t i = 0; i < joint_count; ++i)
            out[i] = dh_link(dh[i].alpha, dh[i].a, dh[i].d);
        return out;
    }();
    Eigen::Isometry3d t = base;
    for (std::size_t i = 0; i < joint_count; ++i) {
        t = t * links[i].transform(dh[i].theta_offset + q(static_cast<Eigen::Index>(i)));
        frames[i] = t;
    }
}

[[nodiscard]] inline Eigen::Isometry3d flange_pose(const vector6& q,
                                                   const Eigen::Isometry3d& base) noexcept {
    std::array<Eigen::Isometry3d, joint_count> frames;
    forward_kinematics(q, base, frames);
    return frames[5];
}

// ---------------------------------------------------------------------------------------------
// Inverse kinematics.
//
// With the table above, in the frame of joint 1 (base rotated by q1) the wrist centre (origin of
// frames 4 and 5, 100 mm behind the flange along its z axis) is
//   (a1 + c2 sin q2 + c3 sin(q2+q3),  b,  c1 + c2 cos q2 + c3 cos(q2+q3)),
// and the wrist rotation is R36 = RotX(90) RotZ(q4) RotY(q5) RotZ(q6), a ZYZ Euler triple.
// Hence the three binary choices below, each a sign:
//   shoulder: the wrist centre lies behind the joint-1 axis in the arm plane (x' < 0);
//   elbow:    q3 < 0;
//   wrist:    q5 < 0 (the wrist flip: q4 + pi, -q5, q6 + pi).
struct branch {
    bool shoulder = false;
    bool elbow = false;
    bool wrist = false;

    [[nodiscard]] constexpr int index() const noexcept {
        return (shoulder ? 4 : 0) + (elbow ? 2 : 0) + (wrist ? 1 : 0);
    }
    [[nodiscard]] static constexpr branch from_index(int i) noexcept {
        return {(i & 4) != 0, (i & 2) != 0, (i & 1) != 0};
    }
    friend constexpr bool operator==(const branch&, const branch&) noexcept = default;
};

inline constexpr int branch_count = 8;

// The branch a configuration belongs to (ties at singular configurations go to `false`).
[[nodiscard]] inline branch branch_of(const vector6& q) noexcept {
    const double x = opw::a1 + opw::c2 * std::sin(q(1)) + opw::c3 * std::sin(q(1) + q(2));
    return {x < 0.0, q(2) < 0.0, q(4) < 0.0};
}

enum class ik_status { ok, unreachable, all_out_of_limits };
enum class solution_status { ok, out_of_limits, unreachable };

struct ik_result {
    ik_status status = ik_status::unreachable;
    std::array<vector6, branch_count> q{}; // indexed by branch::index()
    // A single branch can be unreachable while others are not: with the 50 mm offset a1 of
    // joint 2 the wrist centre is nearer the shoulder on the front (shoulder = false) branches.
    std::array<solution_status, branch_count> solution{};

    [[nodiscard]] bool valid(branch b) const noexcept {
        return solution[static_cast<std::size_t>(b.index())] == solution_status::ok;
    }
    [[nodiscard]] const vector6& operator[](branch b) const noexcept {
        return q[static_cast<std::size_t>(b.index())];
    }
};

namespace tx90_detail {

// Slack for solutions that sit on a joint limit or a reachability boundary up to rounding.
inline constexpr double limit_slack = 1e-12;
inline constexpr double reach_slack = 1e-12;
// Below this sin(q5) the wrist is treated as singular (q4, q6 not separable).
inline constexpr double wrist_singular = 1e-12;

// The closed form below uses these two properties of the TX90.
static_assert(opw::a2 == 0.0 && opw::c2 == opw::c3);

// Solves one branch for a flange pose given in the robot base frame. q4 at a wrist singularity
// is `q4_singular`. Angles are wrapped to (-pi, pi]. Returns false if the pose is out of reach.
[[nodiscard]] inline bool solve_local(const Eigen::Isometry3d& flange, branch br,
                                      double q4_singular, vector6& q) noexcept {
    using std::numbers::pi;
    const Eigen::Matrix3d r = flange.linear();
    const Eigen::Vector3d wc = flange.translation() - opw::c4 * r.col(2);

    // Joint 1: the wrist centre must sit at lateral offset b in the rotated frame.
    const double rxy2 = wc.x() * wc.x() + wc.y() * wc.y();
    double rho2 = rxy2 - opw::b * opw::b;
    if (rho2 < -reach_slack) return false;
    rho2 = std::max(rho2, 0.0);
    const double rho = std::sqrt(rho2);
    const double xp = br.shoulder ? -rho : rho;
    // Solve [c -s; s c]^T (x,y) = (xp, b) for q1: (x,y) = Rz(q1) (xp, b).
    const double q1 = std::atan2(wc.y() * xp - wc.x() * opw::b, wc.x() * xp + wc.y() * opw::b);

    // Joints 2, 3: planar two-link arm with equal links c2 = c3 (angles measured from vertical).
    const double u = xp - opw::a1, v = wc.z() - opw::c1;
    const double dist = std::hypot(u, v);
    const double two_l = opw::c2 + opw::c3;
    double half_cos = dist / two_l; // cos(q3 / 2)
    if (half_cos > 1.0 + reach_slack) return false;
    half_cos = std::min(half_cos, 1.0);
    const double half = std::acos(half_cos); // |q3| / 2 in [0, pi/2]
    const double q3 = br.elbow ? -2.0 * half : 2.0 * half;
    const double q2 = wrap(std::atan2(u, v) - 0.5 * q3);

    // Wrist: M = RotX(-90) R03^T R = RotZ(q4) RotY(q5) RotZ(q6), R03 = Rz(q1) RotX(-90) Rz(q2+q3).
    const double c1 = std::cos(q1), s1 = std::sin(q1);
    const double c23 = std::cos(q2 + q3), s23 = std::sin(q2 + q3);
    Eigen::Matrix3d r03;
    r03 << c1 * c23, -c1 * s23, -s1, //
        s1 * c23, -s1 * s23, c1,     //
        -s23, -c23, 0.0;
    Eigen::Matrix3d rx_m90;
    rx_m90 << 1.0, 0.0, 0.0, //
        0.0, 0.0, 1.0,       //
        0.0, -1.0, 0.0;
    const Eigen::Matrix3d m = rx_m90 * r03.transpose() * r;

    const double s5 = std::hypot(m(0, 2), m(1, 2));
    double q4, q5, q6;
    if (s5 < wrist_singular) {
        // Only q4 + q6 (or q4 - q6) is determined: keep q4 where the caller wants it.
        q4 = q4_singular;
        if (m(2, 2) > 0.0) {
            q5 = 0.0;
            q6 = std::atan2(m(1, 0), m(0, 0)) - q4;
        } else {
            q5 = pi;
            q6 = q4 - std::atan2(-m(1, 0), -m(0, 0));
        }
    } else {
        q4 = std::atan2(m(1, 2), m(0, 2));
        q5 = std::atan2(s5, m(2, 2));
        q6 = std::atan2(m(2, 1), -m(2, 0));
        if (br.wrist) {
            q4 += pi;
            q5 = -q5;
            q6 += pi;
        }
    }
    q << wrap(q1), q2, q3, wrap(q4), q5, wrap(q6);
    return true;
}

// Clamps values within `limit_slack` of a limit onto it; false if some joint is out of limits.
[[nodiscard]] inline bool clamp_to_limits(vector6& q) noexcept {
    for (std::size_t i = 0; i < joint_count; ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        if (q(k) < lower[i] - limit_slack || q(k) > upper[i] + limit_slack) return false;
        q(k) = std::clamp(q(k), lower[i], upper[i]);
    }
    return true;
}

// The representative x + 2 pi k within joint i's limits nearest to ref (x if none is).
[[nodiscard]] inline double nearest_representative(double x, double ref, std::size_t i) noexcept {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    double best = x;
    double best_dist = std::numeric_limits<double>::infinity();
    for (int k = -2; k <= 2; ++k) {
        const double c = x + k * two_pi;
        if (c < lower[i] - limit_slack || c > upper[i] + limit_slack) continue;
        if (std::abs(c - ref) < best_dist) {
            best_dist = std::abs(c - ref);
            best = c;
        }
    }
    return best;
}

} // namespace tx90_detail

// All 8 candidate solutions for a flange pose in world (base = world pose of the robot base).
// Joint 4 and 6 values are wrapped to (-pi, pi] (always within their +-270 deg range); at a wrist
// singularity q4 = 0.
[[nodiscard]] inline ik_result inverse_kinematics(const Eigen::Isometry3d& pose_in_world,
                                                  const Eigen::Isometry3d& base) noexcept {
    ik_result res;
    const Eigen::Isometry3d local = base.inverse(Eigen::Isometry) * pose_in_world;
    bool any_reachable = false, any_ok = false;
    for (int i = 0; i < branch_count; ++i) {
        const auto k = static_cast<std::size_t>(i);
        vector6& q = res.q[k];
        if (!tx90_detail::solve_local(local, branch::from_index(i), 0.0, q)) {
            q.setZero();
            res.solution[k] = solution_status::unreachable;
            continue;
        }
        any_reachable = true;
        const bool ok = tx90_detail::clamp_to_limits(q);
        any_ok = any_ok || ok;
        res.solution[k] = ok ? solution_status::ok : solution_status::out_of_limits;
    }
    res.status = !any_reachable ? ik_status::unreachable
                 : any_ok       ? ik_status::ok
                                : ik_status::all_out_of_limits;
    return res;
}

// The solution of one branch, with joints 4 and 6 shifted by multiples of 2 pi to the
// representative nearest q_reference within limits (q4 = q_reference(3) at a wrist singularity).
// nullopt if the pose is unreachable or the branch's solution violates a joint limit.
[[nodiscard]] inline std::optional<vector6> solve_branch(const Eigen::Isometry3d& pose_in_world,
                                                         const Eigen::Isometry3d& base, branch br,
                                                         const vector6& q_reference) noexcept {
    const Eigen::Isometry3d local = base.inverse(Eigen::Isometry) * pose_in_world;
    vector6 q;
    if (!tx90_detail::solve_local(local, br, q_reference(3), q)) return std::nullopt;
    q(3) = tx90_detail::nearest_representative(q(3), q_reference(3), 3);
    q(5) = tx90_detail::nearest_representative(q(5), q_reference(5), 5);
    if (!tx90_detail::clamp_to_limits(q)) return std::nullopt;
    return q;
}

} // namespace pcaprm::robots::tx90
