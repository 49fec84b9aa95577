#pragma once
// The narrowness knob (issue 29): a scene's goal pocket made narrower to an exact clearance.
// The obstacles near the goal (within `near` of the robot at the goal configuration) are grown
// by one distance d, found by bisection on the exact clearance of the goal (FCL's distance
// between the robot's collision bodies and the scene's obstacles; self pairs do not count), so
// that the goal's clearance is the target c (within `tolerance` above it):
//
//   auto n = narrow_scene(scene, {.clearance = 0.002}, "cage-0001.json");
//   // n.scene: the scene, near obstacles grown; n.result.clearance: measured, in [c, c + 1 um]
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
// The template narrow_goal (any robot model with an FCL checker) and narrow_scene are defined in
// impl/narrowing.ipp (with PCAPRM_SEPARATE_COMPILATION compiled once, in the apps' program unit).
// Errors (pcaprm::error, invalid_parameter; docs/errors.md w1-w7) name the file and what is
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

#include "pcaprm/apps/impl/config.hpp"
#include "pcaprm/apps/scene_file.hpp"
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

// The scene narrowed (the URDF robot's loaded, or the TX90 + SAH placed at its base).
[[nodiscard]] PCAPRM_APPS_INLINE narrowed_scene narrow_scene(const scene_file& s,
                                                             const narrowing_options& o,
                                                             const std::string& source);

// The goal's and the start's clearance to the scene's obstacles, as narrow_goal measures them
// (robot-obstacle pairs only, FCL's exact tests; the scene's allowed pairs left out): what a
// narrowed file's numbers give back (tests, goal_pocket).
struct scene_clearances {
    double goal = 0.0, init = 0.0;
};
[[nodiscard]] PCAPRM_APPS_INLINE scene_clearances obstacle_clearances(const scene_file& s);

} // namespace pcaprm::apps

#ifndef PCAPRM_SEPARATE_COMPILATION
#include "pcaprm/apps/impl/narrowing.ipp"
#endif
