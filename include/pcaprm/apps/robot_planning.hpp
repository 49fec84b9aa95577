#pragma once
// Planning for a URDF robot (apps/robot_scene.hpp's robot_task): its FCL checker, the region
// family (regions in joint space, or balls of tip positions with the numeric IK lift), the
// region PRM through apps/plan.hpp, the strict re-check and shortcutting.
//
//   auto task = load_robot_task(load_scene("panda-shelf.json"));
//   auto opt = default_robot_options(region_space::joint);       // then apply_setting(...)
//   auto checker = make_robot_task_checker(task);
//   auto r = plan_robot(checker, task, sampler_kind::pca, rng, opt);
//   auto v = verify_robot_path(task, r.path, opt.prm.resolution / 10);
#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "pcaprm/apps/packages/urdf/settings.hpp"
#include "pcaprm/apps/plan.hpp"
#include "pcaprm/apps/robot_scene.hpp"
#include "pcaprm/collision/robot_checker.hpp"
#include "pcaprm/planner/path_tools.hpp"
#include "pcaprm/space/box_space.hpp"
#include "pcaprm/urdf/tip_ik.hpp"

namespace pcaprm::apps {

// The region space (region_space, setting regions): apps/packages/urdf/settings.hpp.

// The options of a URDF robot's planner; the settings registry (apps/settings.hpp) writes them
// by key like grasp_options.
struct robot_plan_options {
    region_prm_parameters prm = default_prm(region_space::joint);
    double half_width_sigmas = 3.0;
    double min_half_width = 1e-3;
    std::size_t pca_window = 0;
    baseline_region baseline = baseline_region::component_ball;
    int bridge_points = 1;
    double joint_gaussian_sigma = 0.05; // rad, every coordinate
    double joint_bridge_sigma = 0.05;
    region_space region_kind = region_space::joint; // setting "regions"
    double lift_perturbation = 0.1; // rad: tip lift's start around the centre configuration
    // The planner's pair tests (setting narrow_phase): analytic tests a mesh's bounding box
    // first and leaves the rest to FCL, so a mesh robot gets FCL's verdicts, sooner.
    collision::narrow_phase narrow = collision::narrow_phase::analytic;
    // How a returned path is checked before it is called verified (setting verification).
    path_check verification = path_check::certified;

    // The defaults of one region space, in one place:
    //  joint: delta_R 1.0 rad, delta_I 0.3 rad (a 7-D ball of 0.3 rad holds the MotionBenchMaker
    //         goal pockets' free configurations, ~0.2 rad around the goal), edges at 0.01 rad;
    //  tip:   delta_R 0.15 m, delta_I 0.05 m (the paper's values for the wrist), edges 0.01 rad.
    [[nodiscard]] static region_prm_parameters default_prm(region_space s) {
        region_prm_parameters p;
        p.resolution = 0.01;
        p.max_samples = 40000;
        // A found path's edges are certified, not re-sampled at 0.001 rad (docs/mbm.md).
        p.motion_check = motion_checking::certified;
        if (s == region_space::joint) {
            p.delta_r = 1.0;
            p.delta_i = 0.3;
        } else {
            p.delta_r = 0.15;
            p.delta_i = 0.05;
        }
        return p;
    }
};

[[nodiscard]] inline robot_plan_options default_robot_options(region_space s) {
    robot_plan_options o;
    o.region_kind = s;
    o.prm = robot_plan_options::default_prm(s);
    return o;
}

using robot_checker = collision::fcl_checker<robots::urdf_robot>;

// The FCL checker of the task's robot in its scene (every self pair of the robot but the
// scene's allowed pairs, every link against every obstacle but the allowed ones), with the given
// narrow phase (verify_robot_path's: FCL's).
[[nodiscard]] inline robot_checker
make_robot_task_checker(const robot_task& t,
                        collision::narrow_phase narrow = collision::narrow_phase::analytic) {
    auto c = collision::make_robot_checker(*t.robot, tasks::scene_primitives(t.obstacles),
                                           checked_self_pairs(t), t.allowed_obstacles);
    c.set_narrow_phase(narrow);
    return c;
}

[[nodiscard]] inline box_space<> robot_space(const robots::urdf_robot& r) {
    return box_space<>(r.lower(), r.upper());
}

using robot_trace = plan_trace<Eigen::Dynamic>;

// `stop`: as plan_query's (a callable () -> bool polled before every draw).
template <class Checker, random_engine Rng, class Stop = never_stop>
requires state_validity_checker<Checker, Eigen::VectorXd>
[[nodiscard]] plan_result<Eigen::VectorXd>
plan_robot(Checker& checker, const robot_task& t, sampler_kind kind, Rng& rng,
           const robot_plan_options& o, robot_trace* trace = nullptr, Stop stop = {}) {
    const auto space = robot_space(*t.robot);
    const auto n = static_cast<Eigen::Index>(t.robot->dimension());
    strategy_options<Eigen::Dynamic> s{o.half_width_sigmas,
                                       o.min_half_width,
                                       o.pca_window,
                                       o.baseline,
                                       Eigen::VectorXd::Constant(n, o.joint_gaussian_sigma),
                                       Eigen::VectorXd::Constant(n, o.joint_bridge_sigma),
                                       o.bridge_points};
    if (o.region_kind == region_space::tip) {
        const auto regions = robots::make_tip_regions(t.robot, o.lift_perturbation);
        return plan_query(space, checker, regions, t.init, t.goal, kind, rng, o.prm, s,
                          space_distance{}, trace, stop);
    }
    const ball_regions<Eigen::VectorXd> regions;
    return plan_query(space, checker, regions, t.init, t.goal, kind, rng, o.prm, s,
                      space_distance{}, trace, stop);
}

// The strict re-check on a fresh checker: every waypoint, every segment at `resolution`.
[[nodiscard]] inline path_verification verify_robot_path(const robot_task& t,
                                                         const std::vector<Eigen::VectorXd>& path,
                                                         double resolution) {
    auto checker = make_robot_task_checker(t, collision::narrow_phase::fcl);
    return verify_path(robot_space(*t.robot), checker, path, resolution);
}

// The path checked on a fresh checker (FCL's exact tests, every self pair): certified, or
// sampled at `resolution`.
[[nodiscard]] inline path_verification check_robot_path(const robot_task& t,
                                                        const std::vector<Eigen::VectorXd>& path,
                                                        path_check mode, double resolution) {
    return collision::check_path(robot_space(*t.robot),
                                 make_robot_task_checker(t, collision::narrow_phase::fcl), path,
                                 mode, resolution);
}

template <random_engine Rng>
std::size_t shortcut_robot_path(const robot_task& t, std::vector<Eigen::VectorXd>& path,
                                double resolution, std::size_t tries, Rng& rng) {
    auto checker = make_robot_task_checker(t);
    return shortcut_path(robot_space(*t.robot), checker, path, resolution, tries, rng);
}

} // namespace pcaprm::apps

// With PCAPRM_SEPARATE_COMPILATION, the planner instances of the project's programs are
// compiled once elsewhere (apps/impl/instances.hpp).
#ifdef PCAPRM_SEPARATE_COMPILATION
#include "pcaprm/apps/impl/instances.hpp"
#include "pcaprm/validity/timed_checker.hpp"
PCAPRM_ROBOT_PROGRAM_INSTANCES(extern template)
#endif
