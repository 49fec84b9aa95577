#pragma once
// A scene file whose robot is a URDF robot ("robot": {"urdf": ...}, docs/scene-format.md):
// the robot loaded (pcaprm::urdf), the obstacles, and the query resolved against the robot's
// joints. Every error names the scene file and the JSON pointer, or the URDF / SRDF file and
// element:
//
//   pcaprm: invalid parameter: shelf.json: /query/goal/joints/panda_joint4: -3.2 is outside the
//   limits [-3.0718, -0.0698]
//
// A value at most robots::joint_limit_tolerance (1e-4 rad or m) outside a limit is clamped onto
// it with a warning line in robot_task::warnings (MoveIt writes limits rounded: a MotionBenchMaker
// value -3.14159265 against a limit written -3.14159; MoveIt itself fixes a start state up to
// 0.05 rad out of bounds, FixStartStateBounds' start_state_max_bounds_error).
//
// "allowed_collisions" pairs: each name a link of the robot or an obstacle of the scene (a name
// that is neither, or both, and two obstacles are refused by pointer); a link pair the robot does
// not check anyway changes nothing.
//
// The query's forms, init and goal alike:
//   {"positions": [x1, ..., xn]}        the group's coordinates in order (rad, m)
//   {"joints": {"name": x, ...}}        every coordinate by joint name
//   {"state": "ready"}                  an SRDF group_state of the group
// and the goal also
//   {"tip": {"position": [3], "rotation": {...}}}   solved by the numeric IK (seeded from init,
//                                       then random restarts from a fixed seed), refused when no
//                                       solution lies within the limits.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "pcaprm/apps/impl/config.hpp"
#include "pcaprm/apps/scene_file.hpp"
#include "pcaprm/error.hpp"
#include "pcaprm/geometry/shapes.hpp"
#include "pcaprm/tasks/task.hpp"
#include "pcaprm/urdf/tip_ik.hpp"
#include "pcaprm/urdf/urdf_robot.hpp"

namespace pcaprm::apps {

// A URDF robot's planning problem.
struct robot_task {
    std::string name;
    std::string file; // the scene file
    std::shared_ptr<const robots::urdf_robot> robot;
    std::vector<tasks::obstacle> obstacles;
    Eigen::VectorXd init, goal;
    // The scene's "allowed_collisions": the robot's self pairs not tested, and the (link,
    // obstacle index) pairs not tested (checked_self_pairs, make_robot_task_checker).
    std::vector<geometry::link_pair> allowed_self_pairs;
    std::vector<geometry::obstacle_exclusion> allowed_obstacles;
    // One line each, for the program to print: the robot's (robots::urdf_robot::warnings) and
    // the query's (a joint value within robots::joint_limit_tolerance outside a limit, clamped).
    std::vector<std::string> warnings;
};

// The self pairs the task's checker tests: the robot's, in its order, but the allowed ones.
[[nodiscard]] inline std::vector<geometry::link_pair> checked_self_pairs(const robot_task& t) {
    std::set<std::pair<std::size_t, std::size_t>> allowed;
    for (const auto& a : t.allowed_self_pairs)
        allowed.insert(std::minmax(a.a, a.b));
    std::vector<geometry::link_pair> out;
    for (const auto& p : t.robot->self_collision_pairs())
        if (!allowed.count(std::minmax(p.a, p.b))) out.push_back(p);
    return out;
}

// The robot options of a scene file whose robot is a URDF robot.
[[nodiscard]] PCAPRM_APPS_INLINE robots::urdf_robot_options robot_options(const scene_file& s);

// Two option sets that load the same robot (the same files, group, joints, tip, fixed values,
// base and package path): what lets many scenes of one robot share one loaded robot.
[[nodiscard]] PCAPRM_APPS_INLINE bool same_robot(const robots::urdf_robot_options& a,
                                                 const robots::urdf_robot_options& b);

// Loads the robot of a scene file whose robot is a URDF robot and resolves its query. `robot`:
// the robot already loaded from robot_options(s) (checked with same_robot by the caller, e.g.
// bench_mbm's 700 scenes of one Panda), or null to load it here.
[[nodiscard]] PCAPRM_APPS_INLINE robot_task
load_robot_task(const scene_file& s, std::shared_ptr<const robots::urdf_robot> robot = nullptr);

} // namespace pcaprm::apps

#ifndef PCAPRM_SEPARATE_COMPILATION
#include "pcaprm/apps/impl/robot_scene.ipp"
#endif
