#pragma once
// The hand-arm regions of Section 4.2 of Rosell et al. (Autonomous Robots 2013) for the TX90 + SAH
// model, as a pcaprm::region_family: the projection pos(c), the lifts, the baselines' sigmas.
// Kinematics only (no FCL): the planning setup over a collision checker is the application layer,
// pcaprm/apps/grasp.hpp.
//
// pos(c) is the flange ("wrist") position in metres. Every region is a projected ball of wrist
// positions; a sampled wrist position p is mapped back to a configuration by a lift:
//  * initial lift (I_S, and the baselines' fixed_goal_ball, which is not the paper's G_S):
//      - position: p;
//      - orientation: the centre configuration's flange orientation, perturbed in Kuffner's
//        3-parameter quaternion coordinates (s, u1, u2) in [0,1]^3 (Kuffner, ICRA 2004; the
//        parameterisation Kautham uses for SE(3)):
//            q = (x, y, z, w) = (sqrt(1-s) sin 2pi u1, sqrt(1-s) cos 2pi u1,
//                                sqrt(s) sin 2pi u2,   sqrt(s) cos 2pi u2).
//        We invert it for the centre's quaternion (s = z^2 + w^2, u1 = atan2(x, y) / 2pi,
//        u2 = atan2(z, w) / 2pi; q and -q give the same rotation after perturbation), add
//        U(-d, +d) to each of s, u1, u2 (d = 0.02), clamp s to [0, 1] (u1, u2 are periodic) and map
//        back. Size of the rotation: a change du of u1 (or u2) rotates by about
//        2 * 2pi du * sqrt(1-s) (resp. sqrt(s)) rad, i.e. up to ~14 deg for du = 0.02 and ~36 deg
//        for 0.05, and the s direction is stretched near s = 0 and s = 1 (d sqrt(s) / ds);
//        it is "small" in parameter units, as in the authors' code, not a bounded geodesic angle;
//      - arm: analytic IK (tx90_sah::with_flange_pose) on the goal's branch, stored in the lift;
//        joints 4, 6 nearest the centre's;
//      - hand: the centre's hand controls + U(-h, +h) each (h = 0.5, the authors' value), clamped
//        to [0, 1].
//  * growth lift (M_S, and G_S of eq. 7 for the Gaussian / bridge baselines): the same with
//    d = 0.05 and hand controls uniform in [0, 1].
// An unreachable pose (IK failure or joint limits) gives std::nullopt; the planner counts it as a
// draw without a check. The authors' hand self-collision redraws take a predicate of the caller's
// (apps/grasp.hpp passes an FCL hand checker), so this header needs no collision library.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <utility>

#include "pcaprm/error.hpp"
#include "pcaprm/planner/region_family.hpp"
#include "pcaprm/random.hpp"
#include "pcaprm/region/projected_ball.hpp"
#include "pcaprm/robots/orientation_perturbation.hpp"
#include "pcaprm/robots/tx90_sah/model.hpp"
#include "pcaprm/validity/state_validity_checker.hpp"

namespace pcaprm::robots {

// ---------------------------------------------------------------------------------------------
// Projection and lifts

// pos(c): the flange position in the world, metres.
struct flange_projection {
    tx90_sah model;
    [[nodiscard]] Eigen::Vector3d operator()(const tx90_sah::configuration& c) const noexcept {
        return model.flange_position(c);
    }
};

enum class hand_sampling {
    around_centre, // centre's hand controls + U(-h, +h), clamped to [0, 1]
    uniform,       // U(0, 1)
};

// The lifts' hand self-collision predicate when there are no redraws (pcaprm's default).
struct no_hand_self_check {
    [[nodiscard]] constexpr bool operator()(const tx90_sah::configuration&) const noexcept {
        return true;
    }
};

// Wrist position -> configuration, on a fixed IK branch (the goal's). Const, allocation-free.
// HandSelfCheck: a validity_predicate on configurations (a checker with is_valid, or a callable),
// called only for the authors' self-collision redraws.
template <class HandSelfCheck = no_hand_self_check>
requires validity_predicate<HandSelfCheck, tx90_sah::configuration>
struct hand_arm_lift {
    tx90_sah model;
    tx90::branch branch{};
    double orientation_perturbation = 0.02; // d on each Kuffner coordinate
    hand_sampling hand = hand_sampling::around_centre;
    double hand_half_range = 0.5; // h, for around_centre
    // The authors' code redraws a self-colliding hand posture up to this many times before the
    // configuration is returned (and counted); 0: never (pcaprm's default). Needs hand_self.
    int self_collision_redraws = 0;
    std::shared_ptr<HandSelfCheck> hand_self{}; // shared by the copies of one query's lifts

    template <random_engine Rng>
    [[nodiscard]] std::optional<tx90_sah::configuration>
    operator()(const Eigen::Vector3d& p, const tx90_sah::configuration& centre, Rng& rng) const {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() =
            perturb_orientation(model.flange_pose(centre).linear(), orientation_perturbation, rng);
        pose.translation() = p;
        tx90_sah::configuration reference = centre;
        for (int redraw = 0;; ++redraw) {
            for (Eigen::Index i = tx90_sah::arm_dimension; i < tx90_sah::dimension; ++i) {
                reference(i) =
                    hand == hand_sampling::uniform
                        ? uniform01(rng)
                        : std::clamp(centre(i) + uniform(rng, -hand_half_range, hand_half_range),
                                     0.0, 1.0);
            }
            if (redraw >= self_collision_redraws || !hand_self ||
                check_validity(*hand_self, reference))
                break;
        }
        return model.with_flange_pose(pose, branch, reference);
    }
};

struct hand_arm_region_options {
    double initial_orientation_perturbation = 0.02; // I_S, G_S (authors: 0.02)
    double growth_orientation_perturbation = 0.05;  // M_S (authors: 0.05)
    // M_S hand: 0 (the paper's and the authors': uniform over [0, 1]), or the centre's hand
    // controls +- this, clamped (keeps M_S postures connectable to a narrow goal pocket).
    double growth_hand_half_range = 0.0;
    double initial_hand_half_range = 0.5; // I_S, G_S hand: centre +- this (authors: 0.5)
    int self_collision_redraws = 0; // authors' code: 10 (hand_arm_lift::self_collision_redraws)
};

template <class HandSelfCheck = no_hand_self_check>
using hand_arm_regions = ball_regions<tx90_sah::configuration, flange_projection,
                                      hand_arm_lift<HandSelfCheck>, hand_arm_lift<HandSelfCheck>>;

// The regions for a query: both lifts solve IK on the goal's branch. `hand_self` is used for the
// redraws of o.self_collision_redraws > 0 (and required then).
template <class HandSelfCheck = no_hand_self_check>
[[nodiscard]] hand_arm_regions<HandSelfCheck>
make_hand_arm_regions(const tx90_sah& model, const tx90_sah::configuration& goal,
                      const hand_arm_region_options& o = {},
                      std::shared_ptr<HandSelfCheck> hand_self = {}) {
    if (o.self_collision_redraws < 0)
        throw error(errc::invalid_parameter, "self_collision_redraws must be >= 0");
    if (o.self_collision_redraws > 0 && !hand_self)
        throw error(errc::invalid_parameter,
                    "self_collision_redraws > 0 needs a hand self-collision predicate");
    const tx90::branch br = model.branch_of(goal);
    hand_arm_lift<HandSelfCheck> initial{model,
                                         br,
                                         o.initial_orientation_perturbation,
                                         hand_sampling::around_centre,
                                         o.initial_hand_half_range,
                                         o.self_collision_redraws,
                                         hand_self};
    hand_arm_lift<HandSelfCheck> growth{
        model,
        br,
        o.growth_orientation_perturbation,
        o.growth_hand_half_range > 0.0 ? hand_sampling::around_centre : hand_sampling::uniform,
        o.growth_hand_half_range > 0.0 ? o.growth_hand_half_range : o.initial_hand_half_range,
        o.self_collision_redraws,
        hand_self};
    return hand_arm_regions<HandSelfCheck>(flange_projection{model}, initial, growth);
}

static_assert(region_family<hand_arm_regions<>, tx90_sah::configuration>);

// A per-coordinate sigma: `arm` on the 6 arm controls, `hand` on the 5 hand controls.
[[nodiscard]] inline tx90_sah::configuration baseline_sigma(double arm, double hand) {
    tx90_sah::configuration s;
    s.head<tx90_sah::arm_dimension>().setConstant(arm);
    s.tail<tx90_sah::hand_dimension>().setConstant(hand);
    return s;
}

// Gaussian sigma of the authors (prmPCAhandarmplanner.cpp, 2013): 0.005 on the arm controls,
// 0.1 on the hand controls.
[[nodiscard]] inline tx90_sah::configuration default_baseline_sigma() {
    return baseline_sigma(0.005, 0.1);
}

} // namespace pcaprm::robots
