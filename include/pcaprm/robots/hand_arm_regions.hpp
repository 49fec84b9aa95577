#pragma once
// The hand-arm regions of Section 4.2 of Rosell et al. (Autonomous Robots 2013) for the TX90 + SAH
// model, as a pcaprm::region_family, and the planner setup shared by the tx90_sah_grasp demo and
// the tests (plan_grasp, verify_path).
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
// draw without a check.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

#include "pcaprm/planner/goal_sampling.hpp"
#include "pcaprm/planner/parameters.hpp"
#include "pcaprm/planner/region_family.hpp"
#include "pcaprm/planner/region_prm.hpp"
#include "pcaprm/planner/result.hpp"
#include "pcaprm/random.hpp"
#include "pcaprm/region/projected_ball.hpp"
#include "pcaprm/robots/tx90_sah.hpp"
#include "pcaprm/robots/tx90_sah_geometry.hpp"
#include "pcaprm/space/box_space.hpp"
#include "pcaprm/tasks/task.hpp"
#include "pcaprm/validity/motion_validator.hpp"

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

// Wrist position -> configuration, on a fixed IK branch (the goal's). Const, allocation-free.
struct hand_arm_lift {
    tx90_sah model;
    tx90::branch branch{};
    double orientation_perturbation = 0.02; // d on each Kuffner coordinate
    hand_sampling hand = hand_sampling::around_centre;
    double hand_half_range = 0.5; // h, for around_centre
    // The authors' code redraws a self-colliding hand posture up to this many times before the
    // configuration is returned (and counted); 0: never (pcaprm's default). Needs hand_self.
    int self_collision_redraws = 0;
    std::shared_ptr<tx90_sah_checker> hand_self{}; // shared by the copies of one query's lifts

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
            if (redraw >= self_collision_redraws || !hand_self || hand_self->is_valid(reference))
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

using hand_arm_regions =
    ball_regions<tx90_sah::configuration, flange_projection, hand_arm_lift, hand_arm_lift>;

// The regions for a query: both lifts solve IK on the goal's branch.
[[nodiscard]] inline hand_arm_regions make_hand_arm_regions(const tx90_sah& model,
                                                            const tx90_sah::configuration& goal,
                                                            const hand_arm_region_options& o = {}) {
    const tx90::branch br = model.branch_of(goal);
    std::shared_ptr<tx90_sah_checker> self;
    if (o.self_collision_redraws > 0)
        self = std::make_shared<tx90_sah_checker>(make_tx90_sah_hand_self_checker(model));
    hand_arm_lift initial{model,
                          br,
                          o.initial_orientation_perturbation,
                          hand_sampling::around_centre,
                          o.initial_hand_half_range,
                          o.self_collision_redraws,
                          self};
    hand_arm_lift growth{
        model,
        br,
        o.growth_orientation_perturbation,
        o.growth_hand_half_range > 0.0 ? hand_sampling::around_centre : hand_sampling::uniform,
        o.growth_hand_half_range > 0.0 ? o.growth_hand_half_range : o.initial_hand_half_range,
        o.self_collision_redraws,
        self};
    return hand_arm_regions(flange_projection{model}, initial, growth);
}

static_assert(region_family<hand_arm_regions, tx90_sah::configuration>);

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

// ---------------------------------------------------------------------------------------------
// Planner setup shared by the demo and the tests

enum class sampler_kind { pca, gaussian, bridge, uniform };

[[nodiscard]] constexpr const char* to_string(sampler_kind k) noexcept {
    switch (k) {
    case sampler_kind::pca:
        return "pca";
    case sampler_kind::gaussian:
        return "gaussian";
    case sampler_kind::bridge:
        return "bridge";
    case sampler_kind::uniform:
        return "uniform";
    }
    return "unknown";
}

[[nodiscard]] inline std::optional<sampler_kind> sampler_kind_from_name(std::string_view n) {
    if (n == "pca") return sampler_kind::pca;
    if (n == "gaussian") return sampler_kind::gaussian;
    if (n == "bridge") return sampler_kind::bridge;
    if (n == "uniform") return sampler_kind::uniform;
    return std::nullopt;
}

[[nodiscard]] constexpr const char* to_string(self_collision l) noexcept {
    switch (l) {
    case self_collision::full:
        return "full";
    case self_collision::arm_only:
        return "arm_only";
    case self_collision::none:
        return "none";
    }
    return "unknown";
}

[[nodiscard]] inline std::optional<self_collision> self_collision_from_name(std::string_view n) {
    if (n == "full") return self_collision::full;
    if (n == "arm_only") return self_collision::arm_only;
    if (n == "none") return self_collision::none;
    return std::nullopt;
}

// The distance an edge is cut into checked points by (region_prm's EdgeMetric):
//  * controls:      Euclidean distance in the 11-D control space (pcaprm's planner);
//  * joint_radians: Euclidean distance over the 23 joint values in radians (6 arm + 17 hand,
//                   Med and Dist counted separately), as Kautham's linear local planner measures
//                   it (libplanner/linearlocplan.cpp, 2013).
// A runtime choice with one branch per edge (not per check): edges cost tens of checks.
enum class edge_metric { controls, joint_radians };

[[nodiscard]] constexpr const char* to_string(edge_metric m) noexcept {
    return m == edge_metric::controls ? "controls" : "joint_radians";
}

// Joint-space distance of two configurations [rad].
[[nodiscard]] inline double joint_distance(const tx90_sah::configuration& a,
                                           const tx90_sah::configuration& b) noexcept {
    const double arm = (tx90_sah::arm_joints(a) - tx90_sah::arm_joints(b)).squaredNorm();
    const double hand = (tx90_sah::hand_joints(a) - tx90_sah::hand_joints(b)).squaredNorm();
    return std::sqrt(arm + hand);
}

struct tx90_sah_edge_metric {
    edge_metric kind = edge_metric::controls;
    template <class Space>
    [[nodiscard]] double operator()(const Space& s, const tx90_sah::configuration& a,
                                    const tx90_sah::configuration& b) const {
        return kind == edge_metric::controls ? s.distance(a, b) : joint_distance(a, b);
    }
};

// The strict re-check every reported path gets, whatever the profile: every waypoint and every
// segment at 0.0005 control units, full self-collision, on a fresh checker.
inline constexpr double strict_verification_resolution = 0.0005;

struct grasp_options {
    region_prm_parameters prm = default_prm();
    double half_width_sigmas = 3.0; // PCA box half-width (authors' code: 3)
    double min_half_width = 1e-3;
    std::size_t pca_window = 0; // forgetting S (incremental_covariance); 0: the paper's S
    // Self-collision level. Default `full` (every pair of tx90_sah_self_pairs), as the authors'
    // Kautham planner does (Robot::collisionCheck calls autocollision() on every check).
    // Measured on t-object, PCA sampler, seeds 1..30, 40,000 samples: full 29/30 solved,
    // arm_only 19/30, none 19/30 (every path re-verified at resolution / 10).
    self_collision level = self_collision::full;
    hand_arm_region_options regions{};
    edge_metric metric = edge_metric::controls;
    baseline_region baseline = baseline_region::component_ball; // eq. 7
    tx90_sah::configuration gaussian_sigma = default_baseline_sigma();
    tx90_sah::configuration bridge_sigma = default_baseline_sigma();
    int bridge_points = 1;

    // The paper's Table 1 values, motion resolution 0.005 control units.
    [[nodiscard]] static region_prm_parameters default_prm() {
        region_prm_parameters p;
        p.resolution = 0.005;
        return p;
    }
};

// The paper's parameters of a task (Table 1) as grasp_options.
[[nodiscard]] inline grasp_options grasp_options_for(const tasks::task& t) {
    grasp_options o;
    o.prm.delta_r = t.paper.delta_r;
    o.prm.delta_i = t.paper.delta_i;
    o.prm.k_vs = t.paper.k_vs;
    o.prm.k_ms = t.paper.k_ms;
    o.prm.max_samples = static_cast<std::size_t>(t.paper.max_samples);
    o.prm.roadmap.neighbors = static_cast<std::size_t>(t.paper.neighbours);
    o.half_width_sigmas = t.paper.lambda_sigma;
    return o;
}

// Plans the task's query with the given sampler in the V_S slot, checking with `checker` (a
// tx90_sah checker of the task, or a wrapper around one: a timer, a counter) and drawing from
// rng only.
template <class Checker, random_engine Rng>
[[nodiscard]] plan_result<tx90_sah::configuration>
plan_grasp_with(Checker& checker, const tasks::task& t, sampler_kind kind, Rng& rng,
                const grasp_options& o) {
    const auto space = box_space<tx90_sah::dimension>::unit_cube();
    auto regions = make_hand_arm_regions(make_tx90_sah(t), t.goal, o.regions);
    const tx90_sah_edge_metric metric{o.metric};
    const auto run = [&](auto strategy) {
        region_prm<box_space<tx90_sah::dimension>, Checker, hand_arm_regions, decltype(strategy),
                   nanoflann_index<tx90_sah::configuration>, tx90_sah_edge_metric>
            prm(space, checker, regions, std::move(strategy), o.prm, metric);
        return prm.solve(t.init, t.goal, rng);
    };
    switch (kind) {
    case sampler_kind::gaussian:
        return run(gaussian_sampling<tx90_sah::dimension>{o.gaussian_sigma, o.baseline});
    case sampler_kind::bridge:
        return run(
            bridge_sampling<tx90_sah::dimension>{o.bridge_sigma, o.bridge_points, o.baseline});
    case sampler_kind::uniform:
        return run(uniform_sampling{});
    case sampler_kind::pca:
        break;
    }
    return run(pca_sampling<tx90_sah::dimension>{
        pca_box_options{o.half_width_sigmas, o.min_half_width}, 0, o.pca_window});
}

// Plans the task's query with the given sampler in the V_S slot, drawing from rng only.
template <random_engine Rng>
[[nodiscard]] plan_result<tx90_sah::configuration>
plan_grasp(const tasks::task& t, sampler_kind kind, Rng& rng, const grasp_options& o) {
    auto checker = make_tx90_sah_checker(t, o.level);
    return plan_grasp_with(checker, t, kind, rng, o);
}

// Same, with a std::mt19937_64 seeded with `seed`.
[[nodiscard]] inline plan_result<tx90_sah::configuration>
plan_grasp(const tasks::task& t, sampler_kind kind, std::uint64_t seed, const grasp_options& o) {
    std::mt19937_64 rng(seed);
    return plan_grasp(t, kind, rng, o);
}

struct path_verification {
    bool valid = true;
    std::size_t checks = 0;        // configurations checked
    std::size_t first_invalid = 0; // waypoint index, or segment i (waypoints i, i+1)
    bool invalid_waypoint = false; // the failure is a waypoint (else a segment interior)
};

// Re-checks a path on a fresh checker of the task: every waypoint, and every segment at
// `resolution` (control units).
[[nodiscard]] inline path_verification verify_path(const tasks::task& t, self_collision level,
                                                   const std::vector<tx90_sah::configuration>& path,
                                                   double resolution) {
    const auto space = box_space<tx90_sah::dimension>::unit_cube();
    auto checker = make_tx90_sah_checker(t, level);
    discrete_motion_validator motion(space, checker, resolution);
    path_verification v;
    for (std::size_t i = 0; i < path.size(); ++i) {
        ++v.checks;
        if (!checker.is_valid(path[i])) {
            v = {false, v.checks, i, true};
            return v;
        }
    }
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const bool ok = motion.is_valid(path[i], path[i + 1]);
        if (!ok) {
            v = {false, v.checks + motion.checks(), i, false};
            return v;
        }
    }
    v.checks += motion.checks();
    return v;
}

// Path length in control space.
[[nodiscard]] inline double path_length(const std::vector<tx90_sah::configuration>& path) noexcept {
    double l = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        l += (path[i + 1] - path[i]).norm();
    return l;
}

} // namespace pcaprm::robots
