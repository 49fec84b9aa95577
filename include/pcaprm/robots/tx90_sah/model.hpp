#pragma once
// The TX90 arm carrying the SAH hand, in the 11-D control space of the paper (Rosell et al.,
// Autonomous Robots 2013): 6 arm controls + 5 hand controls, each in [0, 1].
// Control mapping: Kautham TX90_6dof_RHand_thumb4PMD.cntr (iocroblab/kautham, KauthamPublic
// 1b621d8a); for the arm it is offset 0.5, eigenvalue 1, identity directions, so
// q_i = lower_i + c_i (upper_i - lower_i). The palm frame coincides with the flange frame
// (Kautham TX90_RHand.dh: joint Palm, DH all zero, parent Tcp). Metres and radians.

#include "pcaprm/robots/motion_bound.hpp"
#include "pcaprm/robots/robot.hpp"
#include "pcaprm/robots/tx90_sah/geometry.hpp"
#include "pcaprm/robots/tx90_sah/sah.hpp"
#include "pcaprm/robots/tx90_sah/tx90.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace pcaprm::robots {

struct tx90_sah {
    static constexpr int dimension = 11;
    static constexpr int arm_dimension = 6;
    static constexpr int hand_dimension = 5;
    using configuration = Eigen::Matrix<double, 11, 1>;
    // out[0..5]: TX90 frames after joints 1..6 (out[5] = flange = palm); out[6..22]: the 17 SAH
    // frames in sah::hand_frames order.
    static constexpr std::size_t link_count = 23;
    static constexpr std::size_t hand_link_offset = 6;
    using frames_type = std::array<Eigen::Isometry3d, link_count>;

    // World pose of the robot base.
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();

    // --- the robot protocol (robots/robot.hpp) ---------------------------------------------
    [[nodiscard]] static constexpr std::size_t dof() noexcept { return dimension; }
    [[nodiscard]] static configuration lower() { return configuration::Zero(); }
    [[nodiscard]] static configuration upper() { return configuration::Ones(); }
    // The 11 controls: the 6 arm joints (as [0, 1] of their range), then the SAH's thumb
    // rotation and its 4 principal motion directions (sah.hpp).
    [[nodiscard]] static std::vector<std::string> coordinate_names() {
        return {"a1", "a2", "a3", "a4", "a5", "a6", "thumb", "pmd1", "pmd2", "pmd3", "pmd4"};
    }
    [[nodiscard]] static std::vector<geometry::link_shape> collision_bodies() {
        return tx90_sah_shapes();
    }
    // Every pair of tx90_sah_self_pairs(self_collision::full); fewer with that function's levels.
    [[nodiscard]] static std::vector<geometry::link_pair> self_collision_pairs() {
        return tx90_sah_self_pairs(self_collision::full);
    }
    // The TX90's base is not a link: a world body the shoulder turns on (excluded).
    [[nodiscard]] std::vector<fixed_body> fixed_bodies() const {
        return {{geometry_detail::base_obstacle(base), {tx90_sah_links::shoulder}}};
    }
    // The kinematic tree of link_frames, for displacement bounds (robots/motion_bound.hpp): the
    // arm's rows RotX(alpha) TransX(a) RotZ(theta) TransZ(d) = [RotX TransX TransZ](d) RotZ(theta)
    // (TransZ and RotZ commute), the hand's mounts and rows; every joint turns about its link's z.
    // Rates: an arm joint is lower + c (upper - lower); a hand joint is lower + p (upper - lower)
    // with p the clamped sum_k eigenvalue_k v_jk (h_k - 0.5), Lipschitz in each h_k with
    // (upper - lower) eigenvalue_k |v_jk| (clamping never increases a change).
    [[nodiscard]] std::vector<tree_link> kinematic_tree() const {
        using namespace tx90_sah_links;
        std::vector<tree_link> t(link_count);
        for (std::size_t i = 0; i < tx90::joint_count; ++i) {
            auto& l = t[i];
            l.parent = i == 0 ? no_parent : i - 1;
            l.origin = modified_dh(tx90::dh[i].alpha, tx90::dh[i].a, 0.0, tx90::dh[i].d);
            if (i == 0) l.origin = base * l.origin;
            l.motion = joint_motion::revolute;
            l.rates = {{i, tx90::upper[i] - tx90::lower[i]}};
        }
        for (std::size_t j = 0; j < sah::joint_count; ++j) {
            auto& l = t[hand_link_offset + j];
            l.motion = joint_motion::revolute;
            if (j == sah::thumb_rotation) {
                l.parent = palm;
                l.origin = sah::sah_detail::mount_transform(sah::thumb_module);
            } else {
                const std::size_t f = (j - 1) / 4, p = (j - 1) % 4;
                if (p == sah::base_joint) {
                    l.parent = f == sah::thumb_finger ? thumb_module : palm;
                    l.origin = sah::sah_detail::mount_transform(sah::finger_mount[f]);
                } else {
                    l.parent = hand_link_offset + j - 1;
                    l.origin = p == sah::prox_joint  ? modified_dh(sah::prox_alpha, 0.0, 0.0, 0.0)
                               : p == sah::med_joint ? modified_dh(0.0, sah::med_a, 0.0, 0.0)
                                                     : modified_dh(0.0, sah::dist_a, 0.0, 0.0);
                }
            }
            for (std::size_t k = 0; k < sah::control_count; ++k) {
                const double r = (sah::upper[j] - sah::lower[j]) * sah::eigenvalue[k] *
                                 std::abs(sah::direction[j][k]);
                if (r > 0.0) l.rates.push_back({arm_dimension + k, r});
            }
        }
        return t;
    }

    // Which part of the robot a link belongs to (the viewer colours by it).
    [[nodiscard]] static std::string link_group(std::size_t link) {
        using namespace tx90_sah_links;
        if (link < palm) return "arm";
        if (link == palm) return "palm";
        if (link == thumb_module) return "thumb";
        constexpr const char* fingers[] = {"thumb", "index", "mid", "ring"};
        return fingers[((link - finger_link(0, 0)) / 4) % 4];
    }
    [[nodiscard]] Eigen::Vector3d tip_position(const configuration& c) const noexcept {
        return flange_position(c);
    }

    // The placement used by both tasks of the paper: base at (x, y, 0), rotated 180 deg about z.
    [[nodiscard]] static tx90_sah placed_at(double x, double y) noexcept {
        tx90_sah r;
        r.base.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).matrix();
        r.base.translation() << x, y, 0.0;
        return r;
    }

    [[nodiscard]] static tx90::vector6 arm_joints(const configuration& c) noexcept {
        tx90::vector6 q;
        for (std::size_t i = 0; i < tx90::joint_count; ++i) {
            const auto k = static_cast<Eigen::Index>(i);
            q(k) = std::lerp(tx90::lower[i], tx90::upper[i], std::clamp(c(k), 0.0, 1.0));
        }
        return q;
    }

    // Inverse of arm_joints for joint values within limits.
    [[nodiscard]] static tx90::vector6 arm_controls(const tx90::vector6& q) noexcept {
        tx90::vector6 c;
        for (std::size_t i = 0; i < tx90::joint_count; ++i) {
            const auto k = static_cast<Eigen::Index>(i);
            c(k) = (q(k) - tx90::lower[i]) / (tx90::upper[i] - tx90::lower[i]);
        }
        return c;
    }

    [[nodiscard]] static sah::joints hand_joints(const configuration& c) noexcept {
        return sah::hand_joints(c.tail<hand_dimension>());
    }

    void link_frames(const configuration& c, frames_type& out) const noexcept {
        std::array<Eigen::Isometry3d, tx90::joint_count> arm;
        tx90::forward_kinematics(arm_joints(c), base, arm);
        std::copy(arm.begin(), arm.end(), out.begin());
        std::array<Eigen::Isometry3d, sah::joint_count> hand;
        sah::hand_frames(arm[5], hand_joints(c), hand);
        std::copy(hand.begin(), hand.end(), out.begin() + hand_link_offset);
    }

    [[nodiscard]] Eigen::Isometry3d flange_pose(const configuration& c) const noexcept {
        return tx90::flange_pose(arm_joints(c), base);
    }

    // pos(c) of the paper: the origin of the frame after joint 6 (the flange, "wrist position").
    [[nodiscard]] Eigen::Vector3d flange_position(const configuration& c) const noexcept {
        return flange_pose(c).translation();
    }

    [[nodiscard]] tx90::branch branch_of(const configuration& c) const noexcept {
        return tx90::branch_of(arm_joints(c));
    }

    // The configuration with the flange at `flange_in_world`, on IK branch `br`, with the hand
    // controls of `reference` and joints 4, 6 nearest to those of `reference`; nullopt if the
    // pose is unreachable or out of limits on that branch.
    [[nodiscard]] std::optional<configuration>
    with_flange_pose(const Eigen::Isometry3d& flange_in_world, tx90::branch br,
                     const configuration& reference) const noexcept {
        const auto q = tx90::solve_branch(flange_in_world, base, br, arm_joints(reference));
        if (!q) return std::nullopt;
        configuration c = reference;
        c.head<arm_dimension>() = arm_controls(*q);
        return c;
    }
};

static_assert(robot<tx90_sah>);

} // namespace pcaprm::robots
