#pragma once
// The TX90 + SAH in a task's scene: the model placed at the task's base, and its FCL checker
// (collision::make_robot_checker with the self-collision level of robots/tx90_sah/geometry.hpp).
#include <memory>
#include <utility>
#include <vector>

#include "pcaprm/collision/robot_checker.hpp"
#include "pcaprm/robots/tx90_sah/model.hpp"
#include "pcaprm/tasks/task.hpp"

namespace pcaprm::apps {

using tx90_sah_checker = collision::fcl_checker<robots::tx90_sah>;

// The robot placed at the task's base.
[[nodiscard]] inline robots::tx90_sah make_tx90_sah(const tasks::task& t) {
    robots::tx90_sah r;
    r.base = t.base.isometry();
    return r;
}

// World obstacles of a task as checker primitives, plus the fixed TX90 base (the last one).
[[nodiscard]] inline std::vector<geometry::primitive> task_scene(const tasks::task& t) {
    return collision::checked_scene(make_tx90_sah(t), tasks::scene_primitives(t.obstacles));
}

// The collision checker of a task: copy it for each thread.
// The narrow phase is FCL's unless asked (the planners ask for grasp_options::narrow).
[[nodiscard]] inline tx90_sah_checker
make_tx90_sah_checker(const tasks::task& t,
                      robots::self_collision level = robots::self_collision::full,
                      collision::narrow_phase narrow = collision::narrow_phase::fcl) {
    auto c = collision::make_robot_checker(make_tx90_sah(t), tasks::scene_primitives(t.obstacles),
                                           robots::tx90_sah_self_pairs(level));
    c.set_narrow_phase(narrow);
    return c;
}

// A checker of the hand's own pairs only (no scene, no arm pairs): whether a hand posture
// collides with itself, whatever the arm does.
[[nodiscard]] inline tx90_sah_checker
make_tx90_sah_hand_self_checker(const robots::tx90_sah& model) {
    return tx90_sah_checker(model, robots::tx90_sah_shapes(), {},
                            robots::tx90_sah_hand_self_pairs(), {});
}

} // namespace pcaprm::apps
