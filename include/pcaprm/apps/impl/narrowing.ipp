#pragma once
// Definitions of apps/narrowing.hpp: narrow_goal for any robot model with an FCL checker, and
// the scene-level narrow_scene / obstacle_clearances (PCAPRM_APPS_INLINE: compiled once with
// PCAPRM_SEPARATE_COMPILATION, in the unit of apps/program.hpp's instances).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "pcaprm/apps/narrowing.hpp"
#include "pcaprm/apps/robot_scene.hpp"
#include "pcaprm/apps/tx90_sah_checker.hpp"
#include "pcaprm/collision/fcl_checker.hpp"

namespace pcaprm::apps {

namespace narrowing_detail {

[[nodiscard]] inline std::string metres(double x) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.6g m", x);
    return buf;
}

// The robot's bodies against `obstacles` only (no self pair, no fixed body of the robot), the
// scene's allowed (link, obstacle) pairs left out, FCL's exact tests.
template <class Model>
[[nodiscard]] collision::fcl_checker<Model>
obstacle_checker(const Model& model, const std::vector<geometry::obstacle_exclusion>& allowed,
                 const std::vector<tasks::obstacle>& obstacles) {
    collision::fcl_checker<Model> c(model, model.collision_bodies(),
                                    tasks::scene_primitives(obstacles), {}, allowed);
    c.set_narrow_phase(collision::narrow_phase::fcl);
    return c;
}

} // namespace narrowing_detail

// The goal's clearance made o.clearance by growing the obstacles near it (the header's
// comment). `file` names the scene in errors; `allowed`: (link, obstacle index) pairs the scene
// does not test.
template <class Model>
[[nodiscard]] narrowing narrow_goal(const std::string& file, const Model& model,
                                    const std::vector<geometry::obstacle_exclusion>& allowed,
                                    const std::vector<tasks::obstacle>& obstacles,
                                    const typename Model::configuration& init,
                                    const typename Model::configuration& goal,
                                    const narrowing_options& o) {
    using narrowing_detail::metres;
    const auto fail = [&](const std::string& what) {
        throw error(errc::invalid_parameter, file + ": " + what);
    };
    if (!(std::isfinite(o.clearance) && o.clearance > 0.0))
        throw error(errc::invalid_parameter,
                    "--clearance: must be a finite number > 0 (metres), not " +
                        std::to_string(o.clearance));
    if (!(std::isfinite(o.near) && o.near > 0.0))
        throw error(errc::invalid_parameter, "--near: must be a finite number > 0 (metres)");
    if (obstacles.empty()) fail("/obstacles: no obstacle near the goal (the scene has none)");

    narrowing n;
    n.near = o.near;
    struct closest {
        double distance;
        std::string obstacle;
    };
    const auto clearance_with = [&](const std::vector<tasks::obstacle>& obs) {
        auto c = narrowing_detail::obstacle_checker(model, allowed, obs);
        const auto x = c.closest(goal);
        return closest{x.distance, std::string(x.other_shape)};
    };
    const auto before = clearance_with(obstacles);
    n.original = before.distance;
    if (!(n.original > 0.0))
        fail("/query/goal: in collision with obstacle '" + before.obstacle + "'");

    // Each obstacle's distance to the robot at the goal: its own checker (the allowed pairs of
    // that obstacle kept, renumbered).
    std::vector<std::size_t> near;
    double nearest_growable = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
        std::vector<geometry::obstacle_exclusion> own;
        for (const auto& a : allowed)
            if (a.obstacle == k) own.push_back({a.link, 0});
        auto c = narrowing_detail::obstacle_checker(model, own, {obstacles[k]});
        const double d = c.clearance(goal);
        if (!(d <= o.near)) continue;
        if (!growable(obstacles[k])) {
            n.kept.push_back(obstacles[k].name);
            continue;
        }
        near.push_back(k);
        n.grown.push_back(obstacles[k].name);
        nearest_growable = std::min(nearest_growable, d);
    }
    if (near.empty())
        fail("no obstacle to grow within --near " + metres(o.near) +
             " of the robot at the goal (its clearance is " + metres(n.original) +
             (n.kept.empty() ? std::string(")")
                             : std::string("; the meshes near it are not grown)")));
    if (o.clearance > n.original)
        throw error(errc::invalid_parameter, "--clearance: " + metres(o.clearance) +
                                                 " is larger than the goal's clearance in " + file +
                                                 " (" + metres(n.original) + ")");

    const auto grow = [&](double d) {
        std::vector<tasks::obstacle> obs = obstacles;
        for (const std::size_t k : near)
            obs[k] = grown_obstacle(obstacles[k], d);
        return obs;
    };
    // Bisection for the largest d whose clearance is still >= c: lo keeps >= c, hi < c (or = c).
    double lo = 0.0, hi = std::max(0.0, nearest_growable - o.clearance);
    double at_lo = n.original;
    if (at_lo - o.clearance > o.tolerance) {
        double at_hi = clearance_with(grow(hi)).distance;
        ++n.evaluations;
        if (at_hi >= o.clearance) { // a goal that is exactly at c after growing by hi
            lo = hi;
            at_lo = at_hi;
        }
        while (at_lo - o.clearance > o.tolerance && hi - lo > 1e-13) {
            const double mid = 0.5 * (lo + hi);
            const double at = clearance_with(grow(mid)).distance;
            ++n.evaluations;
            if (at >= o.clearance) {
                lo = mid;
                at_lo = at;
            } else {
                hi = mid;
            }
        }
    }
    n.growth = lo;
    n.obstacles = grow(lo);
    const auto after = clearance_with(n.obstacles);
    n.clearance = after.distance;
    n.nearest = after.obstacle;
    if (!(n.clearance >= o.clearance && n.clearance - o.clearance <= o.tolerance))
        fail("the goal's clearance cannot be brought to " + metres(o.clearance) +
             " by growing the obstacles near it (reached " + metres(n.clearance) + " at growth " +
             metres(lo) + ")");

    auto start = narrowing_detail::obstacle_checker(model, allowed, n.obstacles);
    const auto s = start.closest(init);
    n.start_clearance = s.distance;
    if (!start.is_valid(init) || !(s.distance > 0.0))
        fail("/query/init: in collision after growing the obstacles near the goal by " +
             metres(lo) + " (to a goal clearance of " + metres(o.clearance) + "): robot body '" +
             std::string(s.robot_shape) + "' with obstacle '" + std::string(s.other_shape) + "'");
    return n;
}

PCAPRM_APPS_INLINE narrowed_scene narrow_scene(const scene_file& s, const narrowing_options& o,
                                               const std::string& source) {
    narrowed_scene out{s, {}};
    if (s.urdf) {
        const robot_task t = load_robot_task(s);
        out.result =
            narrow_goal(s.file, *t.robot, t.allowed_obstacles, t.obstacles, t.init, t.goal, o);
    } else if (s.model == "tx90-sah") {
        const auto model = make_tx90_sah(s.task);
        out.result = narrow_goal(s.file, model, {}, s.task.obstacles, s.task.init, s.task.goal, o);
    } else {
        throw error(errc::invalid_parameter,
                    s.file + ": /robot/model: the robot package '" + s.model +
                        "' cannot be narrowed (tx90-sah and URDF robots can)");
    }
    out.scene.task.obstacles = out.result.obstacles;
    out.scene.narrowing = narrowing_json(out.result, o, source);
    char mm[32];
    std::snprintf(mm, sizeof mm, "-c%gmm", o.clearance * 1000.0);
    out.scene.task.name = s.task.name + mm;
    return out;
}

PCAPRM_APPS_INLINE scene_clearances obstacle_clearances(const scene_file& s) {
    if (s.urdf) {
        const robot_task t = load_robot_task(s);
        auto c = narrowing_detail::obstacle_checker(*t.robot, t.allowed_obstacles, t.obstacles);
        return {c.clearance(t.goal), c.clearance(t.init)};
    }
    if (s.model != "tx90-sah")
        throw error(errc::invalid_parameter,
                    s.file + ": /robot/model: the robot package '" + s.model +
                        "' cannot be narrowed (tx90-sah and URDF robots can)");
    auto c = narrowing_detail::obstacle_checker(make_tx90_sah(s.task), {}, s.task.obstacles);
    return {c.clearance(s.task.goal), c.clearance(s.task.init)};
}

} // namespace pcaprm::apps
