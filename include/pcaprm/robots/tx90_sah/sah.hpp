#pragma once
// Schunk Anthropomorphic Hand (SAH), right hand: 17 joints driven by 5 hand controls (thumb
// rotation + 4 principal motion directions), and the finger-chain forward kinematics.
// Metres and radians throughout.
//
// Source of every number below: Kautham TX90_RHand.dh (chain, limits, finger placements) and
// TX90_6dof_RHand_thumb4PMD.cntr (control mapping), iocroblab/kautham, branch KauthamPublic,
// commit 1b621d8a. The PMDs are those of Rosell et al., Autonomous Robots 2011.

#include "modified_dh.hpp"
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace pcaprm::robots::sah {

inline constexpr std::size_t joint_count = 17;
inline constexpr std::size_t control_count = 5;
inline constexpr std::size_t finger_count = 4;
inline constexpr double deg = std::numbers::pi / 180.0;

using joints = Eigen::Matrix<double, 17, 1>;
using controls = Eigen::Matrix<double, 5, 1>;

// Joint order of the model: the thumb module's palm rotation, then Base (abduction), Prox, Med,
// Dist (flexion) for Thumb, Index, Mid, Ring.
enum finger : std::size_t { thumb_finger = 0, index_finger = 1, mid_finger = 2, ring_finger = 3 };
enum phalanx : std::size_t { base_joint = 0, prox_joint = 1, med_joint = 2, dist_joint = 3 };
inline constexpr std::size_t thumb_rotation = 0;
[[nodiscard]] constexpr std::size_t joint_of(finger f, phalanx p) noexcept {
    return 1 + 4 * f + p;
}

// Limits, Kautham TX90_RHand.dh.
namespace sah_detail {
inline constexpr double base_lo = -15.0 * deg, base_hi = 15.0 * deg;
inline constexpr double prox_lo = -75.0 * deg, prox_hi = 4.0 * deg;
inline constexpr double med_lo = -75.0 * deg, med_hi = -4.0 * deg; // Med and Dist alike
} // namespace sah_detail

inline constexpr std::array<double, joint_count> lower{
    -90.0 * deg, // Thumb (palm rotation)
    sah_detail::base_lo, sah_detail::prox_lo, sah_detail::med_lo, sah_detail::med_lo,  // Thumb
    sah_detail::base_lo, sah_detail::prox_lo, sah_detail::med_lo, sah_detail::med_lo,  // Index
    sah_detail::base_lo, sah_detail::prox_lo, sah_detail::med_lo, sah_detail::med_lo,  // Mid
    sah_detail::base_lo, sah_detail::prox_lo, sah_detail::med_lo, sah_detail::med_lo}; // Ring
inline constexpr std::array<double, joint_count> upper{0.0, // Thumb (palm rotation)
                                                       sah_detail::base_hi,
                                                       sah_detail::prox_hi,
                                                       sah_detail::med_hi,
                                                       sah_detail::med_hi, // Thumb
                                                       sah_detail::base_hi,
                                                       sah_detail::prox_hi,
                                                       sah_detail::med_hi,
                                                       sah_detail::med_hi, // Index
                                                       sah_detail::base_hi,
                                                       sah_detail::prox_hi,
                                                       sah_detail::med_hi,
                                                       sah_detail::med_hi, // Mid
                                                       sah_detail::base_hi,
                                                       sah_detail::prox_hi,
                                                       sah_detail::med_hi,
                                                       sah_detail::med_hi}; // Ring

// ---------------------------------------------------------------------------------------------
// Control mapping, Kautham TX90_6dof_RHand_thumb4PMD.cntr:
//   p_j = offset_j + sum_k eig_k v_jk (h_k - 0.5), clamped to [0, 1];
//   q_j = lower_j + p_j (upper_j - lower_j).
// h0 drives the thumb rotation alone; h1..h4 are the PMDs C1..C4. Med and Dist rows are equal.
inline constexpr std::array<double, control_count> eigenvalue{1.0, 1.6550, 1.4355, 0.8851, 0.7174};
inline constexpr std::array<double, joint_count> offset{
    0.3055,                          // Thumb
    0.3055, 0.6308, 0.5143, 0.5143,  // Thumb-Base, Prox, Med, Dist
    0.5544, 0.5400, 0.5075, 0.5075,  // Index
    0.5,    0.5579, 0.4118, 0.4118,  // Mid
    0.4909, 0.5407, 0.4806, 0.4806}; // Ring
// v_jk: row j = joint, column k = control (thumb, C1, C2, C3, C4).
inline constexpr std::array<std::array<double, control_count>, joint_count> direction{{
    {1.0, 0.0, 0.0, 0.0, 0.0},                 // Thumb
    {0.0, -0.0683, -0.0144, 0.6638, -0.2879},  // Thumb-Base
    {0.0, 0.2222, -0.1323, 0.6816, 0.2207},    // Thumb-Prox
    {0.0, 0.3194, -0.2335, -0.0597, 0.5468},   // Thumb-Med
    {0.0, 0.3194, -0.2335, -0.0597, 0.5468},   // Thumb-Dist
    {0.0, 0.2409, 0.2090, 0.0137, -0.4425},    // Index-Base
    {0.0, -0.4246, -0.2023, 0.1785, 0.0076},   // Index-Prox
    {0.0, 0.2125, -0.5050, -0.1633, 0.0258},   // Index-Med
    {0.0, 0.2125, -0.5050, -0.1633, 0.0258},   // Index-Dist
    {0.0, 0.0, 0.0, 0.0, 0.0},                 // Mid-Base
    {0.0, -0.4884, -0.2759, 0.0215, 0.0387},   // Mid-Prox
    {0.0, 0.2399, -0.4695, -0.0470, -0.3149},  // Mid-Med
    {0.0, 0.2399, -0.4695, -0.0470, -0.3149},  // Mid-Dist
    {0.0, -0.1741, -0.1258, 0.1078, 0.4037},   // Ring-Base
    {0.0, -0.4451, -0.2616, -0.1351, -0.1768}, // Ring-Prox
    {0.0, 0.1897, -0.4554, 0.0030, -0.2791},   // Ring-Med
    {0.0, 0.1897, -0.4554, 0.0030, -0.2791},   // Ring-Dist
}};

// Normalised joint values p in [0, 1]^17 of hand controls h.
[[nodiscard]] inline joints normalized_joints(const controls& h) noexcept {
    joints p;
    for (std::size_t j = 0; j < joint_count; ++j) {
        double s = offset[j];
        for (std::size_t k = 0; k < control_count; ++k)
            s += eigenvalue[k] * direction[j][k] * (h(static_cast<Eigen::Index>(k)) - 0.5);
        p(static_cast<Eigen::Index>(j)) = std::clamp(s, 0.0, 1.0);
    }
    return p;
}

// Joint values [rad] of hand controls h in [0, 1]^5.
[[nodiscard]] inline joints hand_joints(const controls& h) noexcept {
    joints q = normalized_joints(h);
    for (std::size_t j = 0; j < joint_count; ++j) {
        const auto k = static_cast<Eigen::Index>(j);
        q(k) = std::lerp(lower[j], upper[j], q(k)); // exact and bounded at p = 0, 1
    }
    return q;
}

// ---------------------------------------------------------------------------------------------
// Finger chains, Kautham TX90_RHand.dh. Each mount ("PreTrans") is a translation followed by an
// axis-angle rotation (axes as in the file, normalised at use), then the modified DH of the
// finger: Base (0, 0, 0, 0) -> Prox (alpha -90) -> Med (a 67.8) -> Dist (a 30, theta -90).
struct mount {
    std::array<double, 3> translation; // [m]
    std::array<double, 3> axis;        // not normalised (file values)
    double angle;                      // [rad]
};

// The thumb module, a child of the palm, rotating about the palm z axis by the Thumb joint.
inline constexpr mount thumb_module{{-0.003, 0.0271, 0.0}, {0.0, 0.0, 1.0}, 0.0};
// Finger bases: the thumb's relative to the thumb module, the others relative to the palm.
inline constexpr std::array<mount, finger_count> finger_mount{{
    {{-0.006, 0.0869, 0.097}, {0.419, -0.419, 0.805}, 102.31 * deg},          // Thumb
    {{-0.0043, 0.040165, 0.14543}, {0.707, 0.0125, 0.707}, 178.5623 * deg},   // Index
    {{-0.0043, 0.0, 0.150143}, {0.707, 0.0, 0.707}, 180.0 * deg},             // Mid
    {{-0.0043, -0.040165, 0.14543}, {0.707, -0.0121, 0.707}, 181.3898 * deg}, // Ring
}};

inline constexpr double prox_alpha = -90.0 * deg;
inline constexpr double med_a = 0.0678; // proximal phalanx length
inline constexpr double dist_a = 0.030; // middle phalanx length
inline constexpr double dist_theta_offset = -90.0 * deg;

namespace sah_detail {

[[nodiscard]] inline Eigen::Isometry3d mount_transform(const mount& m) noexcept {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() << m.translation[0], m.translation[1], m.translation[2];
    const Eigen::Vector3d axis(m.axis[0], m.axis[1], m.axis[2]);
    t.linear() = Eigen::AngleAxisd(m.angle, axis.normalized()).toRotationMatrix();
    return t;
}

using robots::modified_dh; // robots/modified_dh.hpp

} // namespace sah_detail

// Link frames in world given the palm frame in world: frames[0] = thumb module (after the Thumb
// joint), then Base, Prox, Med, Dist of Thumb (1..4), Index (5..8), Mid (9..12), Ring (13..16).
// Each frame is its joint's link frame, i.e. after the joint's rotation; its origin is the
// joint's origin.
inline void hand_frames(const Eigen::Isometry3d& palm, const joints& q,
                        std::array<Eigen::Isometry3d, joint_count>& frames) noexcept {
    // The fixed transforms, computed once: the mounts, and the twists of the Prox rows.
    struct constants {
        Eigen::Isometry3d thumb_mount;
        std::array<Eigen::Isometry3d, finger_count> finger_mount;
        dh_link base, prox, med, dist;
    };
    static const constants k = [] {
        constants c;
        c.thumb_mount = sah_detail::mount_transform(thumb_module);
        for (std::size_t f = 0; f < finger_count; ++f)
            c.finger_mount[f] = sah_detail::mount_transform(sah::finger_mount[f]);
        c.base = dh_link(0.0, 0.0, 0.0);
        c.prox = dh_link(prox_alpha, 0.0, 0.0);
        c.med = dh_link(0.0, med_a, 0.0);
        c.dist = dh_link(0.0, dist_a, 0.0);
        return c;
    }();
    frames[0] = palm * k.thumb_mount * k.base.transform(q(0));
    for (std::size_t f = 0; f < finger_count; ++f) {
        const std::size_t j = 1 + 4 * f;
        const auto i = static_cast<Eigen::Index>(j);
        const Eigen::Isometry3d& parent = f == thumb_finger ? frames[0] : palm;
        frames[j] = parent * k.finger_mount[f] * k.base.transform(q(i));
        frames[j + 1] = frames[j] * k.prox.transform(q(i + 1));
        frames[j + 2] = frames[j + 1] * k.med.transform(q(i + 2));
        frames[j + 3] = frames[j + 2] * k.dist.transform(dist_theta_offset + q(i + 3));
    }
}

} // namespace pcaprm::robots::sah
