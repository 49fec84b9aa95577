#pragma once
// The narrowness knob (issue 29): a scene's goal pocket made narrower to an exact clearance.
// The obstacles near the goal (within `near` of the robot at the goal configuration) are grown
// by one distance d, found by bisection on the exact clearance of the goal (FCL's distance
// between the robot's collision bodies and the scene's obstacles; self pairs do not count), so
// that the goal's clearance is the target c (within `tolerance` above it):
//
//   auto n = narrow_goal(file, model, allowed, obstacles, init, goal, {.clearance = 0.002});
//   // n.obstacles: the scene's, near ones grown; n.clearance: measured, in [c, c + tolerance]
//
// Growing contains the obstacle's Minkowski sum with a ball of radius d, so a robot point at
// distance x from it is at most x - d away after (the clearance falls at least as fast as d
// grows, and never rises: the bisection's bracket [0, g - c] holds, g the nearest grown
// obstacle's distance):
//   box        every side + 2 d
//   sphere     radius + d
//   capsule    radius + d (the capsule's Minkowski sum with the ball, exactly)
//   cylinder   radius + d and height + 2 d (the "radius + d" alone would not move the
//              caps: a goal nearest to a cap would keep its clearance)
//   mesh       not grown (a mesh near the goal keeps its distance; it is named in `kept`)
// The start must stay free of the grown obstacles, else the level is refused by name.
//
// Errors (pcaprm::error, invalid_parameter; docs/errors.md w1-w6) name the file and what is
// wrong: a target that is not a finite number > 0, a target above the goal's clearance, no
// growable obstacle near the goal, a start that collides after growing.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "pcaprm/apps/robot_scene.hpp"
#include "pcaprm/apps/scene_file.hpp"
#include "pcaprm/apps/tx90_sah_checker.hpp"
#include "pcaprm/collision/fcl_checker.hpp"
#include "pcaprm/error.hpp"
#include "pcaprm/geometry/shapes.hpp"
#include "pcaprm/tasks/task.hpp"

namespace pcaprm::apps {

struct narrowing_options {
    double clearance = 0.0;  // the target c (m): finite, > 0, at most the goal's clearance
    double near = 0.05;      // obstacles within this distance of the robot at the goal grow (m)
    double tolerance = 1e-6; // the measured clearance ends in [c, c + tolerance] (m)
};

struct narrowing {
    std::vector<tasks::obstacle> obstacles; // the scene's, the near ones grown
    double original = 0.0;                  // the goal's clearance before (m)
    double clearance = 0.0;                 // after, measured on the exact geometry (m)
    double growth = 0.0;                    // d (m)
    double near = 0.0;                      // the options' near
    double start_clearance = 0.0;           // the start's clearance after (m; > 0: free)
    std::vector<std::string> grown;         // the obstacles grown, in scene order
    std::vector<std::string> kept;          // near the goal but not grown (meshes)
    std::string nearest;                    // the obstacle nearest to the goal after
    std::size_t evaluations = 0;            // exact clearances computed by the bisection
};

// o grown by d >= 0 (the table above).
[[nodiscard]] inline tasks::obstacle grown_obstacle(const tasks::obstacle& o, double d) {
    tasks::obstacle g = o;
    switch (o.kind) {
    case geometry::shape_kind::box:
        g.dims += Eigen::Vector3d::Constant(2.0 * d);
        break;
    case geometry::shape_kind::sphere:
    case geometry::shape_kind::capsule:
        g.dims.x() += d;
        break;
    case geometry::shape_kind::cylinder:
        g.dims.x() += d;
        g.dims.z() += 2.0 * d;
        break;
    case geometry::shape_kind::mesh:
        break;
    }
    return g;
}

[[nodiscard]] inline bool growable(const tasks::obstacle& o) {
    return o.kind != geometry::shape_kind::mesh;
}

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

// The scene file's "narrowing" record of n (scene_file::narrowing; docs/scene-format.md).
[[nodiscard]] inline nlohmann::json narrowing_json(const narrowing& n, const narrowing_options& o,
                                                   const std::string& source) {
    return {{"source", source},         {"target", o.clearance},
            {"clearance", n.clearance}, {"original", n.original},
            {"growth", n.growth},       {"near", n.near},
            {"grown", n.grown},         {"kept", n.kept},
            {"nearest", n.nearest},     {"start_clearance", n.start_clearance}};
}

// The relative file names of a scene (a URDF robot's urdf, srdf and package_path, mesh
// obstacles' files) rewritten for a file in `to` instead of `from` (absolute names kept).
inline void relocate_scene_paths(scene_file& s, const std::filesystem::path& from,
                                 const std::filesystem::path& to) {
    namespace fs = std::filesystem;
    const fs::path a = fs::absolute(from).lexically_normal(),
                   b = fs::absolute(to).lexically_normal();
    if (a == b) return;
    const auto moved = [&](const std::string& name) {
        const fs::path p(name);
        if (p.is_absolute()) return name;
        return (a / p).lexically_normal().lexically_relative(b).generic_string();
    };
    if (s.urdf) {
        auto& w = s.urdf->written;
        for (const char* key : {"urdf", "srdf"})
            if (w.contains(key) && w[key].is_string()) w[key] = moved(w[key].get<std::string>());
        if (w.contains("package_path") && w["package_path"].is_array())
            for (auto& f : w["package_path"])
                if (f.is_string()) f = moved(f.get<std::string>());
    }
    for (auto& o : s.task.obstacles)
        if (o.kind == geometry::shape_kind::mesh && o.mesh) {
            auto m = std::make_shared<geometry::triangle_mesh>(*o.mesh);
            m->file = moved(m->file);
            o.mesh = std::move(m);
        }
}

// A scene file (a URDF robot's or the TX90 + SAH's) narrowed: its goal's clearance made
// o.clearance (narrow_goal), the obstacles replaced, the record in `narrowing`, the name
// "<name>-c<target in mm>mm". `source` is the name the record gives the original file. Another
// robot package's scene is refused by name.
struct narrowed_scene {
    scene_file scene;
    narrowing result;
};

[[nodiscard]] inline narrowed_scene narrow_scene(const scene_file& s, const narrowing_options& o,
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

} // namespace pcaprm::apps
