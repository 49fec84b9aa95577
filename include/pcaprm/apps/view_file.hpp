#pragma once
// The viewer's file, format pcaprm-view/2 (docs/viewer.md): everything viewer/ draws, in world
// coordinates, so that the page needs no kinematics of its own:
//  * robot.shapes and scene.shapes: every collision primitive (the FCL checker's), sizes in m;
//    a mesh shape names an entry of `meshes` by index;
//  * meshes: every distinct triangle mesh once, vertices welded after the rounding (see
//    mesh_table), as flat arrays;
//  * path: the path interpolated every `step` control units, with the world pose of every robot
//    shape at every frame, and the wrist (flange) position;
//  * init and goal: the same poses at the query's ends (the goal is drawn as a ghost);
//  * roadmap: the wrist position of every node, the edges, the goal's component;
//  * pca_box: the final V_S, and its image on the wrist position (see wrist_box).
// Poses are [x, y, z, qx, qy, qz, qw]; positions are rounded to 1e-6 m and quaternions to 1e-7,
// far below the strict check's resolution, to keep the file small.
#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "pcaprm/apps/grasp.hpp"
#include "pcaprm/apps/plan.hpp"
#include "pcaprm/apps/tx90_sah_checker.hpp"
#include "pcaprm/error.hpp"
#include "pcaprm/robots/robot.hpp"
#include "pcaprm/tasks/task.hpp"

namespace pcaprm::apps {

inline constexpr const char* view_format = "pcaprm-view/2";
inline constexpr double default_view_step = 0.01; // control units between frames

// The run a view file shows (its "run" object).
struct view_run {
    std::string task, sampler, profile, self_collision, status;
    std::uint64_t seed = 0;
    bool solved = false, verified = false;
};

// A path sampled every `step` control units: each segment cut into ceil(length / step) equal
// parts, every waypoint kept. s: arc length at each frame; segment: the waypoint a frame's
// segment starts at.
template <class Q>
struct interpolated_path {
    std::vector<Q> frames;
    std::vector<double> s;
    std::vector<std::size_t> segment;
};

// At most this many frames in a view file (--viewer-step); each frame holds the pose of every
// robot shape: t-object's path (seed 1) has 227 frames at the default step, a 0.5 MB file, so
// 100,000 frames are about 200 MB.
inline constexpr std::size_t max_view_frames = 100'000;

// The number of frames interpolate(path, step) makes, computed without making them (a double:
// a tiny step can need more than any std::size_t).
template <class Q>
[[nodiscard]] double view_frame_count(const std::vector<Q>& path, double step) {
    double n = path.empty() ? 0.0 : 1.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        n += std::max(1.0, std::ceil((path[i + 1] - path[i]).norm() / step));
    return n;
}

namespace view_detail {
[[nodiscard]] inline std::string count_text(double n) {
    char buf[32];
    std::snprintf(buf, sizeof buf, n < 1e9 ? "%.0f" : "%.3g", n);
    return buf;
}
} // namespace view_detail

// Throws if a path needs more than max_view_frames frames at `step`, with the number it would
// need: "--viewer-step 1e-09: the path would need 4.2e+09 frames, at most 100000". `what` names
// the path ("the path", "the straight line from init to goal" for the check before planning:
// any path is at least as long).
template <class Q>
void check_view_frames(const std::vector<Q>& path, double step, const std::string& flag,
                       const std::string& what = "the path") {
    if (!(step > 0.0) || !std::isfinite(step))
        throw error(errc::invalid_parameter,
                    flag + ": must be a finite number > 0, got " + std::to_string(step));
    const double n = view_frame_count(path, step);
    if (n <= static_cast<double>(max_view_frames)) return;
    char step_text[32];
    std::snprintf(step_text, sizeof step_text, "%g", step);
    throw error(errc::invalid_parameter, flag + " " + step_text + ": " + what + " would need " +
                                             view_detail::count_text(n) + " frames, at most " +
                                             std::to_string(max_view_frames) +
                                             " (give a larger step)");
}

template <class Q>
[[nodiscard]] interpolated_path<Q> interpolate(const std::vector<Q>& path, double step) {
    if (!(step > 0.0) || !std::isfinite(step))
        throw error(errc::invalid_parameter,
                    "viewer step must be a finite number > 0, got " + std::to_string(step));
    check_view_frames(path, step, "viewer step");
    interpolated_path<Q> out;
    double s = 0.0;
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (i + 1 == path.size()) {
            out.frames.push_back(path[i]);
            out.s.push_back(s);
            out.segment.push_back(i);
            break;
        }
        const double length = (path[i + 1] - path[i]).norm();
        const auto parts = static_cast<std::size_t>(std::max(1.0, std::ceil(length / step)));
        for (std::size_t k = 0; k < parts; ++k) {
            const double t = double(k) / double(parts);
            out.frames.push_back(path[i] + t * (path[i + 1] - path[i]));
            out.s.push_back(s + t * length);
            out.segment.push_back(i);
        }
        s += length;
    }
    return out;
}

// The image of V_S on the wrist position, linearised at its centre: with J = d pos / dc there,
// the box {centre + A u : |u_i| <= h_i} maps to the zonotope with generators J a_i h_i. Returned
// is that zonotope's oriented bounding box along the principal axes of sum_i g_i g_i^T (the
// zonotope's support along each axis gives the half-width), axes sorted by decreasing extent.
struct wrist_box {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); // columns, unit length
    Eigen::Vector3d half_widths = Eigen::Vector3d::Zero();
};

template <robots::robot Robot, int Dim>
[[nodiscard]] wrist_box project_on_wrist(const Robot& model, const pca_box<Dim>& box) {
    using Q = typename Robot::configuration;
    const Q& c = box.centre();
    const Eigen::Index n = c.size();
    const Q lower = model.lower(), upper = model.upper();
    Eigen::Matrix<double, 3, Dim> jacobian(3, n);
    constexpr double h = 1e-6;
    for (Eigen::Index i = 0; i < n; ++i) {
        // One-sided at the bounds (the TX90's arm_joints clamps controls to [0, 1]).
        Q lo = c, hi = c;
        lo(i) = std::max(lower(i), c(i) - h);
        hi(i) = std::min(upper(i), c(i) + h);
        jacobian.col(i) = (model.tip_position(hi) - model.tip_position(lo)) / (hi(i) - lo(i));
    }
    const Eigen::Matrix<double, 3, Dim> g = jacobian * box.axes() * box.half_widths().asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(g * g.transpose());
    wrist_box w;
    w.centre = model.tip_position(c);
    for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d u = eig.eigenvectors().col(2 - k); // decreasing eigenvalue
        w.axes.col(k) = u;
        w.half_widths(k) = (u.transpose() * g).cwiseAbs().sum();
    }
    if (w.axes.determinant() < 0.0) w.axes.col(2) = -w.axes.col(2); // right-handed
    return w;
}

namespace view_detail {

[[nodiscard]] inline double rounded(double x, double scale) {
    return std::round(x * scale) / scale;
}

[[nodiscard]] inline nlohmann::json position(const Eigen::Vector3d& p) {
    return {rounded(p.x(), 1e6), rounded(p.y(), 1e6), rounded(p.z(), 1e6)};
}

[[nodiscard]] inline nlohmann::json pose(const Eigen::Isometry3d& t) {
    Eigen::Quaterniond q(t.linear());
    q.normalize();
    if (q.w() < 0.0) q.coeffs() = -q.coeffs(); // one of the two: w >= 0
    const Eigen::Vector3d p = t.translation();
    return {rounded(p.x(), 1e6), rounded(p.y(), 1e6), rounded(p.z(), 1e6), rounded(q.x(), 1e7),
            rounded(q.y(), 1e7), rounded(q.z(), 1e7), rounded(q.w(), 1e7)};
}

template <class Vector>
[[nodiscard]] nlohmann::json numbers(const Vector& v) {
    nlohmann::json a = nlohmann::json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.push_back(v(i));
    return a;
}

[[nodiscard]] inline const char* shape_name(geometry::shape_kind k) noexcept {
    return name_of(k).data();
}

// A mesh as the view file holds it: the vertices rounded to 1e-6 m (the writer's rounding, as
// integers of micrometres), exact duplicates merged (an STL file or an unwelded OBJ repeats a
// corner in every triangle that has it), the triangles re-indexed onto them; a triangle with two
// corners merged into one vertex (smaller than the rounding) is dropped, and so is a vertex no
// triangle kept uses. Vertices are numbered in the order the kept triangles first use them.
struct welded_mesh {
    std::vector<std::array<std::int64_t, 3>> vertices; // micrometres
    std::vector<std::array<std::uint32_t, 3>> triangles;
    friend bool operator==(const welded_mesh&, const welded_mesh&) = default;
};

[[nodiscard]] inline std::array<std::int64_t, 3> micrometres(const Eigen::Vector3d& p) {
    // |p| is within the geometry bound (geometry/bounds.hpp): far inside int64 range.
    return {std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6)};
}

struct vertex_hash {
    std::size_t operator()(const std::array<std::int64_t, 3>& k) const noexcept {
        std::uint64_t h = 0xcbf29ce484222325ull;
        for (const auto x : k)
            h = (h ^ static_cast<std::uint64_t>(x)) * 0x100000001b3ull;
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

[[nodiscard]] inline welded_mesh weld(const geometry::triangle_mesh& m) {
    welded_mesh w;
    std::unordered_map<std::array<std::int64_t, 3>, std::uint32_t, vertex_hash> index;
    index.reserve(m.triangles.size());
    for (const auto& t : m.triangles) {
        const std::array<std::array<std::int64_t, 3>, 3> k{micrometres(m.vertices[t[0]]),
                                                           micrometres(m.vertices[t[1]]),
                                                           micrometres(m.vertices[t[2]])};
        if (k[0] == k[1] || k[1] == k[2] || k[0] == k[2]) continue; // degenerate after rounding
        std::array<std::uint32_t, 3> out{};
        for (int c = 0; c < 3; ++c) {
            const auto [it, added] =
                index.try_emplace(k[c], static_cast<std::uint32_t>(w.vertices.size()));
            if (added) w.vertices.push_back(k[c]);
            out[c] = it->second;
        }
        w.triangles.push_back(out);
    }
    return w;
}

// The file's `meshes`: each distinct mesh once. A mesh object met again (two shapes of one
// triangle_mesh: the URDF reader shares one per file and scale) is found by its address; another
// object with the same welded geometry (the same file read twice) by content.
class mesh_table {
public:
    // The index in `meshes` of m's geometry, added if new.
    [[nodiscard]] std::size_t index_of(const geometry::triangle_mesh& m) {
        if (const auto it = by_object_.find(&m); it != by_object_.end()) return it->second;
        welded_mesh w = weld(m);
        const std::size_t h = content_hash(w);
        std::size_t i = entries_.size();
        const auto [lo, hi] = by_content_.equal_range(h);
        for (auto it = lo; it != hi; ++it)
            if (entries_[it->second] == w) {
                i = it->second;
                break;
            }
        if (i == entries_.size()) {
            entries_.push_back(std::move(w));
            by_content_.emplace(h, i);
        }
        by_object_.emplace(&m, i);
        return i;
    }

    [[nodiscard]] const std::vector<welded_mesh>& entries() const noexcept { return entries_; }

    // [{"vertices": [x0, y0, z0, x1, ...] (m), "triangles": [i0, j0, k0, i1, ...]}, ...]
    [[nodiscard]] nlohmann::json to_json() const {
        nlohmann::json a = nlohmann::json::array();
        for (const auto& w : entries_) {
            nlohmann::json v = nlohmann::json::array(), t = nlohmann::json::array();
            for (const auto& p : w.vertices)
                for (const auto x : p)
                    v.push_back(static_cast<double>(x) / 1e6); // == rounded(x, 1e6)
            for (const auto& tri : w.triangles)
                for (const auto k : tri)
                    t.push_back(k);
            a.push_back({{"vertices", std::move(v)}, {"triangles", std::move(t)}});
        }
        return a;
    }

private:
    [[nodiscard]] static std::size_t content_hash(const welded_mesh& w) {
        std::size_t h = vertex_hash{}({static_cast<std::int64_t>(w.vertices.size()),
                                       static_cast<std::int64_t>(w.triangles.size()), 0});
        for (const auto& p : w.vertices)
            h = h * 31 + vertex_hash{}(p);
        for (const auto& t : w.triangles)
            h = h * 31 + vertex_hash{}({t[0], t[1], t[2]});
        return h;
    }

    std::unordered_map<const geometry::triangle_mesh*, std::size_t> by_object_;
    std::unordered_multimap<std::size_t, std::size_t> by_content_;
    std::vector<welded_mesh> entries_;
};

// The shape's fields without its pose; a mesh's geometry goes to `meshes`, the shape names it.
[[nodiscard]] inline nlohmann::json shape(const geometry::primitive& p, mesh_table& meshes) {
    nlohmann::json j;
    j["name"] = std::string(p.name);
    j["shape"] = shape_name(p.kind);
    switch (p.kind) {
    case geometry::shape_kind::box:
        j["size"] = position(p.size);
        break;
    case geometry::shape_kind::capsule:
    case geometry::shape_kind::cylinder:
        j["radius"] = rounded(p.size.x(), 1e6);
        j["height"] = rounded(p.size.y(), 1e6); // along local z; a capsule's excludes the caps
        break;
    case geometry::shape_kind::sphere:
        j["radius"] = rounded(p.size.x(), 1e6);
        break;
    case geometry::shape_kind::mesh:
        j["mesh"] = meshes.index_of(*p.mesh);
        break;
    }
    return j;
}

// World poses of every robot shape at c.
template <robots::robot Robot>
[[nodiscard]] nlohmann::json
robot_poses(const Robot& model, const std::vector<geometry::link_shape>& shapes,
            typename Robot::frames_type& frames, const typename Robot::configuration& c) {
    model.link_frames(c, frames);
    nlohmann::json a = nlohmann::json::array();
    for (const auto& s : shapes)
        a.push_back(pose(frames[s.link] * s.shape.pose));
    return a;
}

template <robots::robot Robot>
[[nodiscard]] nlohmann::json
configuration_view(const Robot& model, const std::vector<geometry::link_shape>& shapes,
                   typename Robot::frames_type& frames, const typename Robot::configuration& c) {
    return {{"controls", numbers(c)},
            {"poses", robot_poses(model, shapes, frames, c)},
            {"wrist", position(model.tip_position(c))}};
}

// The part of the robot a link belongs to (the viewer colours by it): the robot's own grouping,
// or the link's name.
template <robots::robot Robot>
[[nodiscard]] std::string link_group(const Robot& model, std::size_t link) {
    if constexpr (requires { model.link_group(link); })
        return model.link_group(link);
    else
        return model.link_names()[link];
}

} // namespace view_detail

// What a view file says of the robot and its units, besides the geometry.
struct view_robot_info {
    std::string model;              // "tx90-sah", or the URDF robot's name
    std::string configuration_unit; // "[0, 1]" (the TX90's controls), "rad"
};

// The whole view file of a run of any robot (robots/robot.hpp) among `scene` (the obstacles as
// the checker sees them). `path` may be empty (not solved): then the path is the start alone.
// `trace` may be null: then there is no roadmap and no pca_box.
template <robots::robot Robot, int Dim>
[[nodiscard]] nlohmann::json
robot_view_json(const Robot& model, const view_robot_info& info,
                const std::vector<geometry::primitive>& scene_shapes, const view_run& run,
                const typename Robot::configuration& init,
                const typename Robot::configuration& goal,
                const std::vector<typename Robot::configuration>& path,
                const plan_trace<Dim>* trace, double step = default_view_step) {
    using namespace view_detail;
    using Q = typename Robot::configuration;
    const auto shapes = model.collision_bodies();
    typename Robot::frames_type frames{};
    if constexpr (requires { frames.resize(std::size_t{}); })
        frames.resize(robots::link_count_of(model));
    nlohmann::json j;
    j["format"] = view_format;
    j["run"] = {{"task", run.task},         {"sampler", run.sampler},
                {"profile", run.profile},   {"seed", run.seed},
                {"status", run.status},     {"solved", run.solved},
                {"verified", run.verified}, {"self_collision", run.self_collision}};
    j["units"] = {{"length", "m"},
                  {"pose", "[x, y, z, qx, qy, qz, qw]"},
                  {"controls", info.configuration_unit}};

    mesh_table meshes;
    nlohmann::json robot = nlohmann::json::array();
    for (const auto& s : shapes) {
        auto o = shape(s.shape, meshes);
        o["link"] = s.link;
        o["group"] = link_group(model, s.link);
        robot.push_back(std::move(o));
    }
    j["robot"] = {{"model", info.model}, {"shapes", std::move(robot)}};

    nlohmann::json scene = nlohmann::json::array();
    for (const auto& p : scene_shapes) {
        auto o = shape(p, meshes);
        o["pose"] = pose(p.pose);
        scene.push_back(std::move(o));
    }
    j["scene"] = {{"shapes", std::move(scene)}};
    j["meshes"] = meshes.to_json();

    const std::vector<Q> shown = path.empty() ? std::vector<Q>{init} : path;
    const auto ip = interpolate(shown, step);
    nlohmann::json controls = nlohmann::json::array(), poses = nlohmann::json::array(),
                   wrist = nlohmann::json::array(), s = nlohmann::json::array();
    for (std::size_t f = 0; f < ip.frames.size(); ++f) {
        controls.push_back(numbers(ip.frames[f]));
        poses.push_back(robot_poses(model, shapes, frames, ip.frames[f]));
        wrist.push_back(position(model.tip_position(ip.frames[f])));
        s.push_back(rounded(ip.s[f], 1e9));
    }
    nlohmann::json waypoints = nlohmann::json::array();
    for (const auto& c : shown)
        waypoints.push_back(numbers(c));
    j["path"] = {{"step", step},
                 {"frames", ip.frames.size()},
                 {"s", std::move(s)},
                 {"segment", ip.segment},
                 {"controls", std::move(controls)},
                 {"poses", std::move(poses)},
                 {"wrist", std::move(wrist)},
                 {"waypoints", std::move(waypoints)}};
    j["init"] = configuration_view(model, shapes, frames, init);
    j["goal"] = configuration_view(model, shapes, frames, goal);

    if (trace) {
        nlohmann::json nodes = nlohmann::json::array();
        for (const auto& q : trace->nodes)
            nodes.push_back(position(model.tip_position(q)));
        nlohmann::json edges = nlohmann::json::array();
        for (const auto& [a, b] : trace->edges)
            edges.push_back({a, b});
        j["roadmap"] = {{"wrist", std::move(nodes)},
                        {"edges", std::move(edges)},
                        {"goal_component", trace->goal_component}};
        if (trace->final_pca_box) {
            const auto& box = *trace->final_pca_box;
            const wrist_box w = project_on_wrist(model, box);
            nlohmann::json axes = nlohmann::json::array();
            for (int k = 0; k < 3; ++k)
                axes.push_back({rounded(w.axes(0, k), 1e9), rounded(w.axes(1, k), 1e9),
                                rounded(w.axes(2, k), 1e9)});
            j["pca_box"] = {
                {"set_size", trace->pca_set_size},
                {"centre", position(w.centre)},
                {"axes", std::move(axes)},
                {"half_widths", position(w.half_widths)},
                {"controls",
                 {{"centre", numbers(box.centre())}, {"half_widths", numbers(box.half_widths())}}}};
        } else {
            j["pca_box"] = nullptr;
        }
    } else {
        j["roadmap"] = nullptr;
        j["pca_box"] = nullptr;
    }
    return j;
}

// The view file of a TX90 + SAH run of task t.
[[nodiscard]] inline nlohmann::json view_json(const tasks::task& t, const view_run& run,
                                              const std::vector<configuration>& path,
                                              const grasp_trace* trace,
                                              double step = default_view_step) {
    return robot_view_json(make_tx90_sah(t), {"tx90-sah", "[0, 1]"}, task_scene(t), run, t.init,
                           t.goal, path, trace, step);
}

} // namespace pcaprm::apps
