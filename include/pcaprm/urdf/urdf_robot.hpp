#pragma once
// Any robot from URDF (+ optional SRDF) files, as a robots::robot (robots/robot.hpp): the
// kinematics through urdfdom, the XML checked first with tinyxml2 (so every message names the file
// and the line), the collision geometry as geometry::primitive data (no FCL here).
//
//   robots::urdf_robot_options o;
//   o.urdf = "data/robots/panda/panda.urdf";
//   o.srdf = "data/robots/panda/panda.srdf";
//   o.group = "panda_arm";
//   const auto panda = robots::load_urdf_robot(o);
//   panda.dof();                          // 7: the group's active joints, in order
//   panda.tip_position(panda.named_state("ready"));
//   std::puts(panda.self_collision_notes().c_str());
//
// The model (docs/robots.md, "URDF and SRDF reference"):
//  * Links: one frame per URDF link, in depth-first pre-order from the root link, the children of a
//    link in the document order of their joints (link 0 is the root; a link's parent comes before
//    it). link_index(name), link_names().
//  * Joints: revolute, continuous (limits [-pi, pi]), prismatic, fixed. Hard limits from
//    <limit lower upper> (never safety_controller). floating and planar are refused by name.
//    Mimic joints follow their joint: value = multiplier * value(joint) + offset (chains of mimics
//    too); a mimic joint is never a coordinate.
//  * The configuration: the planning group's active joints (movable, not mimic). The group is the
//    SRDF's options.group (<chain>, <joint>, <link>, nested <group>; in the model's link order), or
//    options.joints (in that order), or, both empty, every movable joint (in link order). Joints
//    outside the group are held at options.fixed[name], default 0 clamped into the joint's limits.
//  * The tip (pos(c), tip_position): options.tip, else the tip_link of the group's last <chain>,
//    else the child link of the last active joint followed down while it has exactly one child
//    through a joint without a coordinate (fixed, or held at a value).
//  * Self-collision pairs: every pair of links that both have collision bodies, except
//      - pairs rigidly connected (no active joint between them: their relative pose never changes),
//      - with an SRDF: its <disable_collisions> pairs;
//        without: adjacent links, i.e. links whose rigid groups (links joined by fixed or held
//        joints) are joined by one active joint.
//    self_collision_notes() says which were skipped and why.
//  * Collision bodies: every <collision> of a link (box, cylinder, sphere, mesh; the origin
//  applied),
//    named "link" for the first and "link#1", "link#2", ... for the next. Meshes (OBJ, STL) through
//    geometry::load_mesh, scale 1 or 3 numbers > 0; each distinct file and scale read once.
//    Mesh file names: see resolve_mesh_candidates. <visual> is ignored.
//  * FK (link_frames, tip_pose) allocates nothing once the frames vector has link_count() entries:
//    the joints are flat arrays in link order.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <tinyxml2.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../error.hpp"
#include "../geometry/bounds.hpp"
#include "../geometry/shapes.hpp"
#include "../geometry/triangle_mesh.hpp"
#include "../robots/frame_lanes.hpp"
#include "../robots/motion_bound.hpp"
#include "../robots/robot.hpp"
#include "srdf.hpp"
#include "xml_detail.hpp"

namespace pcaprm::robots {

struct urdf_robot_options {
    std::filesystem::path urdf;
    std::optional<std::filesystem::path> srdf;
    std::string group;               // an SRDF group; or
    std::vector<std::string> joints; // the active joints, in this order; both empty: all movable
    std::string tip;                 // the link pos(c) follows; empty: the default (see above)
    std::map<std::string, double> fixed; // values of movable joints outside the group
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity(); // world pose of the root link
    std::vector<std::filesystem::path> package_path;        // extra roots for mesh files
};

// How far outside a joint limit a given value may lie and still be accepted, clamped onto the
// limit with a warning (rad or m): an SRDF <group_state>, a scene's query (apps/robot_scene.hpp).
// MoveIt writes values that round the limit the other way (-3.14159265 against -3.14159).
inline constexpr double joint_limit_tolerance = 1e-4;

// The most self-collision pairs a robot may check (16 bytes each: 32 MB); a URDF whose links
// give more (a chain of 2,101 links with bodies and no SRDF: 2.2 million) is refused by name.
inline constexpr std::size_t max_self_pairs = 2'000'000;

class urdf_robot;
[[nodiscard]] inline urdf_robot load_urdf_robot(const urdf_robot_options& options);

class urdf_robot {
public:
    using configuration = Eigen::VectorXd;
    using frames_type = std::vector<Eigen::Isometry3d>;
    enum class joint_kind : std::uint8_t { fixed, revolute, prismatic };

    // --- kinematics (link_model) -------------------------------------------------------------
    [[nodiscard]] std::size_t link_count() const noexcept { return link_names_.size(); }
    [[nodiscard]] const std::vector<std::string>& link_names() const noexcept {
        return link_names_;
    }
    [[nodiscard]] std::optional<std::size_t> find_link(std::string_view name) const {
        for (std::size_t i = 0; i < link_names_.size(); ++i)
            if (link_names_[i] == name) return i;
        return std::nullopt;
    }
    [[nodiscard]] std::size_t link_index(std::string_view name) const {
        if (const auto i = find_link(name)) return *i;
        throw error(errc::invalid_parameter,
                    "robot '" + name_ + "': unknown link '" + std::string(name) + "'");
    }
    // The parent link of link i (link 0, the root, has none: returns 0).
    [[nodiscard]] std::size_t parent_link(std::size_t i) const { return i ? parent_[i] : 0; }
    // The URDF joint whose child is link i ("" for the root).
    [[nodiscard]] const std::string& parent_joint_name(std::size_t i) const {
        return joint_names_[i];
    }

    // frames[i] = world pose of link i. Resizes `frames` only if it has not link_count() entries.
    void link_frames(const configuration& c, frames_type& frames) const {
        check(c);
        if (frames.size() != link_names_.size()) frames.resize(link_names_.size());
        frames[0] = base_;
        for (std::size_t i = 1; i < link_names_.size(); ++i)
            frames[i] = frames[parent_[i]] * local(i, c);
    }

    // The same frames for K configurations at once (robots/frame_lanes.hpp), in SIMD over the
    // configurations: out[i] holds link i in the K lanes. Eigen's angle-axis formula, so within
    // rounding of link_frames (tests/test_sphere_batch.cpp). No allocation once `out` is sized.
    template <std::size_t K>
    void link_frames_lanes(const configuration* const* qs,
                           std::vector<robots::frame_lanes<K>>& out) const {
        for (std::size_t l = 0; l < K; ++l)
            check(*qs[l]);
        if (out.size() != link_names_.size()) out.resize(link_names_.size());
        for (std::size_t l = 0; l < K; ++l)
            out[0].set(l, base_);
        alignas(32) double m[9][K];
        alignas(32) double u[3][K];
        for (std::size_t i = 1; i < link_names_.size(); ++i) {
            const Eigen::Matrix3d& o = origin_[i].linear();
            const Eigen::Vector3d& ot = origin_[i].translation();
            for (int a = 0; a < 3; ++a)
                for (std::size_t l = 0; l < K; ++l)
                    u[a][l] = ot(a);
            if (kind_[i] == joint_kind::revolute) {
                const Eigen::Vector3d& x = axis_[i];
                alignas(32) double s[K], c[K];
                for (std::size_t l = 0; l < K; ++l) {
                    const double v = multiplier_[i] * (*qs[l])[source_[i]] + offset_[i];
                    s[l] = std::sin(v);
                    c[l] = std::cos(v);
                }
                // Eigen::AngleAxis::toRotationMatrix, then origin * that.
                alignas(32) double j[9][K];
                for (std::size_t l = 0; l < K; ++l) {
                    const double sx = s[l] * x.x(), sy = s[l] * x.y(), sz = s[l] * x.z();
                    const double cx = (1.0 - c[l]) * x.x(), cy = (1.0 - c[l]) * x.y(),
                                 cz = (1.0 - c[l]) * x.z();
                    j[0][l] = cx * x.x() + c[l];
                    j[4][l] = cy * x.y() + c[l];
                    j[8][l] = cz * x.z() + c[l];
                    j[1][l] = cx * x.y() - sz;
                    j[3][l] = cx * x.y() + sz;
                    j[2][l] = cx * x.z() + sy;
                    j[6][l] = cx * x.z() - sy;
                    j[5][l] = cy * x.z() - sx;
                    j[7][l] = cy * x.z() + sx;
                }
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b)
                        for (std::size_t l = 0; l < K; ++l)
                            m[3 * a + b][l] =
                                o(a, 0) * j[b][l] + o(a, 1) * j[3 + b][l] + o(a, 2) * j[6 + b][l];
            } else {
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b)
                        for (std::size_t l = 0; l < K; ++l)
                            m[3 * a + b][l] = o(a, b);
                if (kind_[i] == joint_kind::prismatic) {
                    const Eigen::Vector3d w = o * axis_[i];
                    for (std::size_t l = 0; l < K; ++l) {
                        const double v = multiplier_[i] * (*qs[l])[source_[i]] + offset_[i];
                        for (int a = 0; a < 3; ++a)
                            u[a][l] += v * w(a);
                    }
                }
            }
            out[parent_[i]].compose(m, u, out[i]);
        }
    }

    // --- the configuration ---------------------------------------------------------------------
    // The number of coordinates (dof(), the protocol's name; dimension(), the spaces' name).
    [[nodiscard]] std::size_t dof() const noexcept { return coordinate_names_.size(); }
    [[nodiscard]] std::size_t dimension() const noexcept { return coordinate_names_.size(); }
    [[nodiscard]] const configuration& lower() const noexcept { return lower_; }
    [[nodiscard]] const configuration& upper() const noexcept { return upper_; }
    [[nodiscard]] const std::vector<std::string>& coordinate_names() const noexcept {
        return coordinate_names_;
    }
    // The link moved by coordinate k (the child of its joint).
    [[nodiscard]] std::size_t coordinate_link(std::size_t k) const { return coordinate_link_[k]; }
    [[nodiscard]] bool in_limits(const configuration& c) const {
        return c.size() == lower_.size() && (c.array() >= lower_.array()).all() &&
               (c.array() <= upper_.array()).all();
    }
    [[nodiscard]] configuration clamp(const configuration& c) const {
        check(c);
        return c.cwiseMax(lower_).cwiseMin(upper_);
    }

    // SRDF <group_state> of the planning group (or of any group that sets every active joint).
    [[nodiscard]] configuration named_state(std::string_view name) const {
        for (const auto& [n, q] : states_)
            if (n == name) return q;
        throw error(errc::invalid_parameter,
                    "robot '" + name_ + "': unknown named state '" + std::string(name) +
                        "' (known: " + urdf_detail::quoted_list(named_states()) + ")");
    }
    [[nodiscard]] std::vector<std::string> named_states() const {
        std::vector<std::string> n;
        for (const auto& s : states_)
            n.push_back(s.first);
        return n;
    }

    // --- collision (robot) ---------------------------------------------------------------------
    [[nodiscard]] const std::vector<geometry::link_shape>& collision_bodies() const noexcept {
        return bodies_;
    }
    [[nodiscard]] const std::vector<geometry::link_pair>& self_collision_pairs() const noexcept {
        return self_pairs_;
    }
    [[nodiscard]] std::vector<fixed_body> fixed_bodies() const { return {}; }
    // One line for a program to print: which pairs are checked, which skipped and why (at most 8
    // pairs named per reason, the rest counted).
    [[nodiscard]] const std::string& self_collision_notes() const noexcept { return notes_; }
    // One line each for a program to print as warnings: SRDF <disable_collisions> entries naming
    // links the URDF lacks (skipped, as MoveIt skips them), <group_state> values clamped onto a
    // limit they missed by at most joint_limit_tolerance, and urdfdom's console lines ("FILE:
    // urdfdom: ..."; they never reach stderr directly).
    [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }
    // The collision mesh files the robot was read from, as the URDF's names resolved (each once):
    // inputs, which no output may overwrite.
    [[nodiscard]] const std::vector<std::filesystem::path>& mesh_files() const noexcept {
        return mesh_files_;
    }

    // --- the tip -------------------------------------------------------------------------------
    [[nodiscard]] std::size_t tip_link() const noexcept { return tip_; }
    [[nodiscard]] const std::string& tip_name() const { return link_names_[tip_]; }
    // World pose of the tip link; no allocation (walks the root-to-tip chain).
    [[nodiscard]] Eigen::Isometry3d tip_pose(const configuration& c) const {
        check(c);
        Eigen::Isometry3d t = base_;
        for (const std::size_t i : tip_path_)
            t = t * local(i, c);
        return t;
    }
    [[nodiscard]] Eigen::Vector3d tip_position(const configuration& c) const {
        return tip_pose(c).translation();
    }
    // The geometric Jacobian of the tip at the frames of link_frames: rows 0-2 linear velocity of
    // the tip origin, rows 3-5 angular velocity, in the world frame; one column per coordinate.
    // `jacobian` must be 6 x dimension().
    template <class Matrix>
    void tip_jacobian(const frames_type& frames, Matrix& jacobian) const {
        jacobian.setZero();
        const Eigen::Vector3d p = frames[tip_].translation();
        for (const std::size_t i : tip_path_) {
            if (source_[i] < 0) continue;
            const auto k = static_cast<Eigen::Index>(source_[i]);
            const Eigen::Vector3d z = frames[i].linear() * axis_[i];
            if (kind_[i] == joint_kind::revolute) {
                jacobian.col(k).template head<3>() +=
                    multiplier_[i] * z.cross(p - frames[i].translation());
                jacobian.col(k).template tail<3>() += multiplier_[i] * z;
            } else {
                jacobian.col(k).template head<3>() += multiplier_[i] * z;
            }
        }
    }

    // The kinematic tree of link_frames, for displacement bounds (robots/motion_bound.hpp): a
    // joint's value is multiplier * q[source] + offset (mimic joints too), so its rate is
    // |multiplier|; joints without a coordinate are folded into their origins (fixed).
    [[nodiscard]] std::vector<tree_link> kinematic_tree() const {
        std::vector<tree_link> t(link_names_.size());
        for (std::size_t i = 0; i < t.size(); ++i) {
            auto& l = t[i];
            if (i == 0) {
                l.origin = base_;
                continue;
            }
            l.parent = parent_[i];
            l.origin = origin_[i];
            l.axis = axis_[i];
            if (kind_[i] == joint_kind::fixed || source_[i] < 0) continue;
            l.motion =
                kind_[i] == joint_kind::revolute ? joint_motion::revolute : joint_motion::prismatic;
            const auto k = static_cast<std::size_t>(source_[i]);
            l.rates = {{k, std::abs(multiplier_[i])}};
            const double a = multiplier_[i] * lower_[source_[i]] + offset_[i];
            const double b = multiplier_[i] * upper_[source_[i]] + offset_[i];
            l.lower = std::min(a, b);
            l.upper = std::max(a, b);
        }
        return t;
    }

    [[nodiscard]] const std::string& name() const noexcept { return name_; }
    [[nodiscard]] const Eigen::Isometry3d& base() const noexcept { return base_; }

private:
    friend urdf_robot load_urdf_robot(const urdf_robot_options& options);
    urdf_robot() = default;

    void check(const configuration& c) const {
        if (c.size() != static_cast<Eigen::Index>(coordinate_names_.size()))
            throw error(errc::dimension_mismatch, "robot '" + name_ +
                                                      "': configuration has dimension " +
                                                      std::to_string(c.size()) + ", expected " +
                                                      std::to_string(coordinate_names_.size()));
    }
    // The transform from link parent_[i] to link i.
    [[nodiscard]] Eigen::Isometry3d local(std::size_t i, const configuration& c) const {
        Eigen::Isometry3d m = origin_[i];
        if (kind_[i] == joint_kind::fixed) return m;
        const double v = multiplier_[i] * c[source_[i]] + offset_[i];
        if (kind_[i] == joint_kind::revolute)
            m.linear() = m.linear() * Eigen::AngleAxisd(v, axis_[i]).toRotationMatrix();
        else
            m.translation() += m.linear() * (v * axis_[i]);
        return m;
    }

    std::string name_;
    // Per link, in link order (entry 0, the root, is unused but for the name).
    std::vector<std::string> link_names_, joint_names_;
    std::vector<std::size_t> parent_;
    std::vector<Eigen::Isometry3d> origin_; // joint origin, with a held joint's motion folded in
    std::vector<joint_kind> kind_;          // fixed also for joints held at a constant
    std::vector<Eigen::Vector3d> axis_;     // unit
    std::vector<Eigen::Index> source_;      // the coordinate moving the joint, -1 if none
    std::vector<double> multiplier_, offset_;
    // The group.
    std::vector<std::string> coordinate_names_;
    std::vector<std::size_t> coordinate_link_;
    configuration lower_, upper_;
    std::vector<std::pair<std::string, configuration>> states_;
    // The tip.
    std::size_t tip_ = 0;
    std::vector<std::size_t> tip_path_; // links from the root's child down to the tip
    Eigen::Isometry3d base_ = Eigen::Isometry3d::Identity();
    // Collision.
    std::vector<geometry::link_shape> bodies_;
    std::vector<geometry::link_pair> self_pairs_;
    std::string notes_;
    std::vector<std::string> warnings_;
    std::vector<std::filesystem::path> mesh_files_;
};

// ---------------------------------------------------------------------------------------------
// Mesh file names

// The paths tried, in order, for a URDF mesh filename (the first that is a file wins):
//   package://NAME/REST   <urdf dir>/REST, <urdf dir>/../REST, <urdf dir>/NAME/REST,
//                         then for each package_path entry P: P/NAME/REST, P/REST
//   relative name         <urdf dir>/name, then P/name for each P
//   absolute name         itself
// A leading file:// is removed first.
[[nodiscard]] inline std::vector<std::filesystem::path>
resolve_mesh_candidates(const std::string& filename, const std::filesystem::path& urdf_dir,
                        const std::vector<std::filesystem::path>& package_path) {
    namespace fs = std::filesystem;
    std::vector<fs::path> out;
    std::string s = filename;
    if (s.starts_with("file://")) s = s.substr(7);
    if (s.starts_with("package://")) {
        const std::string rest0 = s.substr(10);
        const auto slash = rest0.find('/');
        const std::string pkg = slash == std::string::npos ? rest0 : rest0.substr(0, slash);
        const std::string rest = slash == std::string::npos ? "" : rest0.substr(slash + 1);
        out.push_back(urdf_dir / rest);
        out.push_back(urdf_dir / ".." / rest);
        out.push_back(urdf_dir / pkg / rest);
        for (const auto& p : package_path) {
            out.push_back(p / pkg / rest);
            out.push_back(p / rest);
        }
    } else {
        const fs::path p(s);
        if (p.is_absolute()) {
            out.push_back(p);
        } else {
            out.push_back(urdf_dir / p);
            for (const auto& root : package_path)
                out.push_back(root / p);
        }
    }
    for (auto& p : out)
        p = p.lexically_normal();
    return out;
}

// ---------------------------------------------------------------------------------------------
// Loading

namespace urdf_detail {

// While alive, urdfdom's console_bridge lines (warnings and errors: console_bridge's default
// level) go into `lines` instead of stderr, so that a program shows them as its own lines
// (urdf_robot::warnings, or the error of a URDF urdfdom refuses). console_bridge's handler is
// process-wide: load robots from one thread at a time.
// console_bridge's handler is process-wide: one capture at a time (a mutex held for the
// capture's life), so that two threads loading robots never mix their lines.
class console_capture final : public console_bridge::OutputHandler {
public:
    explicit console_capture(std::vector<std::string>& lines) : hold_(mutex()), lines_(lines) {
        console_bridge::useOutputHandler(this);
    }
    ~console_capture() override { console_bridge::restorePreviousOutputHandler(); }
    console_capture(const console_capture&) = delete;
    console_capture& operator=(const console_capture&) = delete;

    void log(const std::string& text, console_bridge::LogLevel, const char*, int) override {
        std::string t = text;
        while (!t.empty() && (t.back() == '\n' || t.back() == ' '))
            t.pop_back();
        if (!t.empty()) lines_.push_back(std::move(t));
    }

private:
    [[nodiscard]] static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    std::lock_guard<std::mutex> hold_;
    std::vector<std::string>& lines_;
};

struct xml_link {
    std::string name;
    tinyxml2::XMLElement* e = nullptr;
    std::vector<int> collision_lines;
};

struct xml_joint {
    std::string name, type, parent, child, mimic;
    tinyxml2::XMLElement* e = nullptr;
};

// The message of a pcaprm::error without its "pcaprm: <code>: " prefix.
[[nodiscard]] inline std::string bare_message(const error& e) {
    const std::string prefix = std::string("pcaprm: ") + to_string(e.code()) + ": ";
    std::string m = e.what();
    return m.starts_with(prefix) ? m.substr(prefix.size()) : m;
}

[[nodiscard]] inline std::string number(double v) {
    std::ostringstream s;
    s.precision(10);
    s << v;
    return s.str();
}

[[nodiscard]] inline Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                     .normalized()
                     .toRotationMatrix();
    t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    return t;
}

// Checks every <collision> of a link as urdfdom will read it (urdfdom drops a <collision> it cannot
// parse, silently but for a log line), and normalises every <mesh scale>: a collision mesh's scale
// must be 1 or 3 finite numbers > 0; one number becomes three (urdfdom reads three only).
inline void check_link_geometry(const std::string& file, tinyxml2::XMLElement* link) {
    const std::string link_name = attribute(link, "name");
    for (auto* part = link->FirstChildElement(); part; part = part->NextSiblingElement()) {
        const std::string tag = part->Name();
        if (tag != "collision" && tag != "visual") continue;
        const bool col = tag == "collision";
        const std::string w =
            where(file, part->GetLineNum()) + ": <link name=\"" + link_name + "\"> <" + tag + ">";
        auto* geometry = part->FirstChildElement("geometry");
        auto* shape = geometry ? geometry->FirstChildElement() : nullptr;
        if (col) {
            if (!shape) fail(w + ": no <geometry> with a box, cylinder, sphere or mesh");
            const std::string kind = shape->Name();
            std::vector<double> v;
            const auto numbers = [&](const char* a, std::size_t count) {
                const char* text = shape->Attribute(a);
                if (!text || !parse_numbers(text, v) || v.size() != count)
                    fail(w + ": <" + kind + "> needs " + a + " = " + std::to_string(count) +
                         (count == 1 ? " number" : " numbers") +
                         (text ? ", got '" + std::string(text) + "'" : std::string()));
            };
            if (kind == "box") {
                numbers("size", 3);
            } else if (kind == "cylinder") {
                numbers("radius", 1);
                numbers("length", 1);
            } else if (kind == "sphere") {
                numbers("radius", 1);
            } else if (kind == "mesh") {
                if (!shape->Attribute("filename") || !*shape->Attribute("filename"))
                    fail(w + ": <mesh> needs a filename");
            } else {
                fail(w + ": unknown geometry <" + kind + "> (box, cylinder, sphere, mesh)");
            }
        }
        auto* mesh = geometry ? geometry->FirstChildElement("mesh") : nullptr;
        if (!mesh || !mesh->Attribute("scale")) continue;
        const std::string text = mesh->Attribute("scale");
        std::vector<double> v;
        const bool ok =
            parse_numbers(text, v) && (v.size() == 1 || v.size() == 3) &&
            std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x) && x > 0.0; });
        if (!ok && col)
            fail(w + " <mesh>: scale must be 1 or 3 finite numbers > 0, got '" + text + "'");
        if (ok && v.size() == 1) {
            const std::string n = number(v[0]);
            mesh->SetAttribute("scale", (n + " " + n + " " + n).c_str());
        }
    }
}

} // namespace urdf_detail

[[nodiscard]] inline urdf_robot load_urdf_robot(const urdf_robot_options& o) {
    using namespace urdf_detail;
    namespace fs = std::filesystem;
    const std::string F = o.urdf.string();
    constexpr std::size_t none = static_cast<std::size_t>(-1);

    // --- 1. the XML, checked with tinyxml2 (lines in messages) ---------------------------------
    const auto doc = load_xml(o.urdf, "URDF");
    std::optional<srdf_model> srdf;
    if (o.srdf) srdf = read_srdf(*o.srdf);
    const std::string S = o.srdf ? o.srdf->string() : std::string();
    if (!o.base.matrix().allFinite()) fail("urdf_robot_options: the base pose is not finite");

    tinyxml2::XMLElement* root_e = doc->RootElement();
    std::vector<xml_link> links;
    std::map<std::string, std::size_t> link_at;
    std::vector<xml_joint> joints;
    std::map<std::string, std::size_t> joint_at;
    for (auto* e = root_e->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string tag = e->Name();
        if (tag == "link") {
            xml_link l{required_attribute(F, e, "name"), e, {}};
            if (link_at.count(l.name)) fail(where(F, e) + ": a second link of this name");
            for (auto* c = e->FirstChildElement("collision"); c;
                 c = c->NextSiblingElement("collision"))
                l.collision_lines.push_back(c->GetLineNum());
            check_link_geometry(F, e);
            link_at[l.name] = links.size();
            links.push_back(std::move(l));
        } else if (tag == "joint") {
            xml_joint j;
            j.e = e;
            j.name = required_attribute(F, e, "name");
            if (joint_at.count(j.name)) fail(where(F, e) + ": a second joint of this name");
            j.type = required_attribute(F, e, "type");
            if (j.type == "floating" || j.type == "planar")
                fail(where(F, e) + ": joint type '" + j.type +
                     "' is not supported (revolute, continuous, prismatic, fixed)");
            if (j.type != "revolute" && j.type != "continuous" && j.type != "prismatic" &&
                j.type != "fixed")
                fail(where(F, e) + ": unknown joint type '" + j.type +
                     "' (revolute, continuous, prismatic, fixed)");
            for (const char* end : {"parent", "child"}) {
                const auto* x = e->FirstChildElement(end);
                const char* l = x ? x->Attribute("link") : nullptr;
                if (!l || !*l) fail(where(F, e) + ": no <" + end + " link=\"...\">");
                (std::string(end) == "parent" ? j.parent : j.child) = l;
            }
            if (j.type == "revolute" || j.type == "prismatic") {
                const auto* lim = e->FirstChildElement("limit");
                if (!lim) fail(where(F, e) + ": a " + j.type + " joint needs <limit lower upper>");
                if (!lim->Attribute("effort") || !lim->Attribute("velocity"))
                    fail(where(F, e) + ": <limit> needs effort and velocity (urdfdom requires "
                                       "them; pcaprm does not use them)");
                double lo = 0.0, hi = 0.0;
                if (lim->QueryDoubleAttribute("lower", &lo) == tinyxml2::XML_WRONG_ATTRIBUTE_TYPE ||
                    lim->QueryDoubleAttribute("upper", &hi) == tinyxml2::XML_WRONG_ATTRIBUTE_TYPE ||
                    !std::isfinite(lo) || !std::isfinite(hi) || lo > hi)
                    fail(where(F, e) + ": <limit lower=\"" + attribute(lim, "lower") +
                         "\" upper=\"" + attribute(lim, "upper") +
                         "\">: the limits must be finite numbers, lower <= upper");
                if (j.type == "prismatic" &&
                    !(geometry::within_geometry_bounds(lo) && geometry::within_geometry_bounds(hi)))
                    fail(where(F, e) + ": <limit lower=\"" + attribute(lim, "lower") +
                         "\" upper=\"" + attribute(lim, "upper") + "\">: " +
                         geometry::geometry_bound_problem(std::max(std::abs(lo), std::abs(hi))));
            }
            if (const auto* m = e->FirstChildElement("mimic"))
                j.mimic = required_attribute(F, m, "joint");
            joint_at[j.name] = joints.size();
            joints.push_back(std::move(j));
        }
    }
    if (links.empty()) fail(F + ": no <link>");

    // --- 2. the tree ---------------------------------------------------------------------------
    std::vector<std::size_t> parent_joint(links.size(), none);
    std::vector<std::vector<std::size_t>> child_joints(links.size());
    for (std::size_t k = 0; k < joints.size(); ++k) {
        const auto& j = joints[k];
        for (const std::string* l : {&j.parent, &j.child})
            if (!link_at.count(*l))
                fail(where(F, j.e) + ": " + (l == &j.parent ? "parent" : "child") + " link '" + *l +
                     "' is not a <link> of the URDF");
        if (!j.mimic.empty() && !joint_at.count(j.mimic))
            fail(where(F, j.e) + ": <mimic joint=\"" + j.mimic + "\">: unknown joint");
        const std::size_t c = link_at[j.child];
        if (parent_joint[c] != none)
            fail(where(F, j.e) + ": link '" + j.child + "' already has the parent joint '" +
                 joints[parent_joint[c]].name + "'");
        parent_joint[c] = k;
        child_joints[link_at[j.parent]].push_back(k);
    }
    for (const auto& j : joints) {
        const xml_joint* t = &j;
        for (std::size_t steps = 0; !t->mimic.empty(); ++steps) {
            if (steps > joints.size()) fail(where(F, j.e) + ": the <mimic> joints form a cycle");
            t = &joints[joint_at.at(t->mimic)];
        }
    }
    std::vector<std::string> roots;
    std::size_t root = none;
    for (std::size_t i = 0; i < links.size(); ++i)
        if (parent_joint[i] == none) {
            roots.push_back(links[i].name);
            root = i;
        }
    if (roots.empty())
        fail(F + ": no root link: every link has a parent joint (the joints form a cycle)");
    if (roots.size() > 1)
        fail(F + ": " + std::to_string(roots.size()) + " root links " + quoted_list(roots) +
             " (links without a parent joint; a URDF has exactly one)");
    // Depth-first pre-order, children in the document order of their joints.
    std::vector<std::size_t> order; // xml link index per model link
    {
        std::vector<std::size_t> stack{root};
        std::vector<bool> seen(links.size(), false);
        while (!stack.empty()) {
            const std::size_t i = stack.back();
            stack.pop_back();
            if (seen[i]) continue;
            seen[i] = true;
            order.push_back(i);
            for (auto it = child_joints[i].rbegin(); it != child_joints[i].rend(); ++it)
                stack.push_back(link_at[joints[*it].child]);
        }
        if (order.size() != links.size()) {
            std::vector<std::string> lost;
            for (std::size_t i = 0; i < links.size(); ++i)
                if (!seen[i]) lost.push_back(links[i].name);
            fail(F + ": the links " + quoted_list(lost) +
                 " are on a cycle of joints (not reachable from the root link '" +
                 links[root].name + "')");
        }
    }

    // --- 3. urdfdom reads the checked (and scale-normalised) XML ------------------------------
    tinyxml2::XMLPrinter printer;
    doc->Print(&printer);
    urdf::ModelInterfaceSharedPtr model;
    std::vector<std::string> said; // urdfdom's console lines, as this loader's own
    {
        const urdf_detail::console_capture capture(said);
        try {
            model = urdf::parseURDF(std::string(printer.CStr()));
        } catch (const std::exception& e) {
            said.push_back(e.what());
            model.reset();
        }
    }
    if (!model) {
        std::string reason;
        for (const auto& line : said)
            reason += (reason.empty() ? "" : "; ") + line;
        fail(F + ": urdfdom cannot read the URDF: malformed XML or URDF structure" +
             (reason.empty() ? std::string() : " (urdfdom: " + reason + ")"));
    }

    urdf_robot r;
    for (const auto& line : said)
        r.warnings_.push_back(F + ": urdfdom: " + line);
    r.name_ = model->getName();
    r.base_ = o.base;
    const std::size_t n = order.size();
    std::vector<std::size_t> model_index(links.size());
    for (std::size_t i = 0; i < n; ++i)
        model_index[order[i]] = i;
    std::map<std::string, std::size_t> joint_link; // joint name -> model index of its child link
    std::vector<urdf::JointConstSharedPtr> ujoint(n);
    std::vector<double> lo(n, 0.0), hi(n, 0.0);
    std::vector<bool> movable(n, false), mimic(n, false);
    r.link_names_.resize(n);
    r.joint_names_.resize(n);
    r.parent_.assign(n, 0);
    r.origin_.assign(n, Eigen::Isometry3d::Identity());
    r.kind_.assign(n, urdf_robot::joint_kind::fixed);
    r.axis_.assign(n, Eigen::Vector3d::UnitZ());
    r.source_.assign(n, -1);
    r.multiplier_.assign(n, 0.0);
    r.offset_.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& xl = links[order[i]];
        r.link_names_[i] = xl.name;
        if (i == 0) continue;
        const auto& xj = joints[parent_joint[order[i]]];
        const urdf::JointConstSharedPtr j = model->getJoint(xj.name);
        if (!j) fail(where(F, xj.e) + ": urdfdom did not read this joint");
        ujoint[i] = j;
        r.joint_names_[i] = xj.name;
        joint_link[xj.name] = i;
        r.parent_[i] = model_index[link_at[xj.parent]];
        r.origin_[i] = to_eigen(j->parent_to_joint_origin_transform);
        if (!r.origin_[i].matrix().allFinite())
            fail(where(F, xj.e) + ": the joint <origin> is not finite");
        if (!geometry::within_geometry_bounds(r.origin_[i].translation()))
            fail(
                where(F, xj.e) + ": the joint <origin xyz>: " +
                geometry::geometry_bound_problem(r.origin_[i].translation().cwiseAbs().maxCoeff()));
        if (j->type == urdf::Joint::FIXED) continue;
        movable[i] = true;
        mimic[i] = j->mimic != nullptr;
        const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
        if (!(axis.norm() > 1e-12) || !axis.allFinite())
            fail(where(F, xj.e) + ": the joint axis is zero or not finite");
        r.axis_[i] = axis.normalized();
        r.kind_[i] = j->type == urdf::Joint::PRISMATIC ? urdf_robot::joint_kind::prismatic
                                                       : urdf_robot::joint_kind::revolute;
        if (j->type == urdf::Joint::CONTINUOUS) {
            lo[i] = -std::numbers::pi;
            hi[i] = std::numbers::pi;
        } else {
            lo[i] = j->limits->lower;
            hi[i] = j->limits->upper;
        }
    }

    // --- 4. the planning group -----------------------------------------------------------------
    if (!o.group.empty() && !o.joints.empty())
        fail("urdf_robot_options: give a group or a joint list, not both");
    std::vector<std::size_t> active; // model link index of each coordinate's joint
    std::string chain_tip;
    if (!o.group.empty()) {
        if (!srdf) fail("urdf_robot_options: group '" + o.group + "' needs an SRDF");
        if (!srdf->find_group(o.group))
            fail(S + ": no <group name=\"" + o.group +
                 "\"> (groups: " + quoted_list(srdf->group_names()) + ")");
        std::set<std::size_t> members;
        std::vector<std::string> visiting;
        std::function<void(const srdf_group&)> collect = [&](const srdf_group& g) {
            const std::string gw = "<group name=\"" + g.name + "\">";
            if (std::find(visiting.begin(), visiting.end(), g.name) != visiting.end())
                fail(where(S, g.line) + ": " + gw + ": contains itself (through " +
                     quoted_list(visiting) + ")");
            visiting.push_back(g.name);
            const auto link_of = [&](const std::string& name, int line) {
                const auto l = r.find_link(name);
                if (!l) fail(where(S, line) + ": " + gw + ": unknown link '" + name + "'");
                return *l;
            };
            for (const auto& c : g.chains) {
                const std::size_t b = link_of(c.base_link, c.line), t = link_of(c.tip_link, c.line);
                std::size_t i = t;
                while (i != b && i != 0) {
                    members.insert(i);
                    i = r.parent_[i];
                }
                if (i != b)
                    fail(where(S, c.line) + ": " + gw + ": <chain>: tip_link '" + c.tip_link +
                         "' is not below base_link '" + c.base_link + "'");
                chain_tip = c.tip_link;
            }
            for (const auto& jn : g.joints) {
                const auto it = joint_link.find(jn.name);
                if (it == joint_link.end())
                    fail(where(S, jn.line) + ": " + gw + ": unknown joint '" + jn.name + "'");
                members.insert(it->second);
            }
            for (const auto& ln : g.links) {
                const std::size_t l = link_of(ln.name, ln.line);
                if (l != 0) members.insert(l);
            }
            for (const auto& pj : g.passive_joints)
                if (!joint_link.count(pj.name))
                    fail(where(S, pj.line) + ": " + gw + ": unknown joint '" + pj.name + "'");
            for (const auto& sg : g.subgroups) {
                const srdf_group* child = srdf->find_group(sg.name);
                if (!child)
                    fail(where(S, sg.line) + ": " + gw + ": unknown group '" + sg.name + "'");
                collect(*child);
            }
            visiting.pop_back();
        };
        collect(*srdf->find_group(o.group));
        for (const std::size_t i : members) // std::set: link order
            if (movable[i] && !mimic[i]) active.push_back(i);
    } else if (!o.joints.empty()) {
        for (const auto& name : o.joints) {
            const auto it = joint_link.find(name);
            if (it == joint_link.end()) fail(F + ": joints: unknown joint '" + name + "'");
            const std::size_t i = it->second;
            if (!movable[i]) fail(F + ": joints: joint '" + name + "' is fixed");
            if (mimic[i])
                fail(F + ": joints: joint '" + name + "' mimics '" + ujoint[i]->mimic->joint_name +
                     "' (plan that one)");
            if (std::find(active.begin(), active.end(), i) != active.end())
                fail(F + ": joints: joint '" + name + "' is listed twice");
            active.push_back(i);
        }
    } else {
        for (std::size_t i = 1; i < n; ++i)
            if (movable[i] && !mimic[i]) active.push_back(i);
    }
    if (active.empty())
        fail(F + ": the planning group" + (o.group.empty() ? "" : " '" + o.group + "'") +
             " has no movable joint");
    const auto d = static_cast<Eigen::Index>(active.size());
    r.lower_.resize(d);
    r.upper_.resize(d);
    for (Eigen::Index k = 0; k < d; ++k) {
        const std::size_t i = active[static_cast<std::size_t>(k)];
        r.coordinate_names_.push_back(r.joint_names_[i]);
        r.coordinate_link_.push_back(i);
        r.lower_[k] = lo[i];
        r.upper_[k] = hi[i];
        r.source_[i] = k;
        r.multiplier_[i] = 1.0;
    }

    // --- 5. held joints, mimic joints ----------------------------------------------------------
    std::vector<double> held(n, 0.0);
    for (std::size_t i = 1; i < n; ++i)
        if (movable[i]) held[i] = std::clamp(0.0, lo[i], hi[i]);
    for (const auto& [name, value] : o.fixed) {
        const auto it = joint_link.find(name);
        if (it == joint_link.end()) fail(F + ": fixed: unknown joint '" + name + "'");
        const std::size_t i = it->second;
        if (!movable[i]) fail(F + ": fixed: joint '" + name + "' is a fixed joint");
        if (mimic[i])
            fail(F + ": fixed: joint '" + name + "' mimics '" + ujoint[i]->mimic->joint_name +
                 "' (fix that one)");
        if (r.source_[i] >= 0) fail(F + ": fixed: joint '" + name + "' is in the planning group");
        if (!(value >= lo[i] && value <= hi[i]))
            fail(F + ": fixed: joint '" + name + "' = " + number(value) +
                 " is outside its limits [" + number(lo[i]) + ", " + number(hi[i]) + "]");
        held[i] = value;
    }
    // value(i) = multiplier * q[source] + offset, source -1: the constant offset.
    for (std::size_t i = 1; i < n; ++i) {
        if (!movable[i] || r.source_[i] >= 0) continue;
        if (!mimic[i]) {
            r.offset_[i] = held[i];
            continue;
        }
        double m = 1.0, off = 0.0;
        std::size_t t = i;
        while (mimic[t]) { // no cycle: checked on the XML
            const auto& jm = *ujoint[t]->mimic;
            off = m * jm.offset + off;
            m *= jm.multiplier;
            t = joint_link.at(jm.joint_name);
        }
        if (movable[t] && r.source_[t] >= 0) {
            r.source_[i] = r.source_[t];
            r.multiplier_[i] = m;
            r.offset_[i] = off;
        } else {
            r.offset_[i] = m * (movable[t] ? held[t] : 0.0) + off;
        }
    }
    // Fold the motion of every joint without a coordinate into its origin.
    for (std::size_t i = 1; i < n; ++i) {
        if (r.kind_[i] == urdf_robot::joint_kind::fixed || r.source_[i] >= 0) continue;
        Eigen::Isometry3d m = r.origin_[i];
        const double v = r.offset_[i];
        if (r.kind_[i] == urdf_robot::joint_kind::revolute)
            m.linear() = m.linear() * Eigen::AngleAxisd(v, r.axis_[i]).toRotationMatrix();
        else
            m.translation() += m.linear() * (v * r.axis_[i]);
        r.origin_[i] = m;
        r.kind_[i] = urdf_robot::joint_kind::fixed;
    }

    // --- 6. the tip ----------------------------------------------------------------------------
    if (!o.tip.empty()) {
        const auto t = r.find_link(o.tip);
        if (!t) fail(F + ": tip: unknown link '" + o.tip + "'");
        r.tip_ = *t;
    } else if (!chain_tip.empty()) {
        r.tip_ = r.link_index(chain_tip);
    } else {
        std::size_t t = active.back();
        for (;;) {
            const auto& cj = child_joints[order[t]];
            if (cj.size() != 1) break;
            const std::size_t child = model_index[link_at[joints[cj[0]].child]];
            if (r.kind_[child] != urdf_robot::joint_kind::fixed) break;
            t = child;
        }
        r.tip_ = t;
    }
    for (std::size_t i = r.tip_; i != 0; i = r.parent_[i])
        r.tip_path_.push_back(i);
    std::reverse(r.tip_path_.begin(), r.tip_path_.end());

    // --- 7. collision bodies -------------------------------------------------------------------
    const fs::path dir = o.urdf.has_parent_path() ? o.urdf.parent_path() : fs::path(".");
    std::map<std::string, std::shared_ptr<const geometry::triangle_mesh>> meshes;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& xl = links[order[i]];
        const urdf::LinkConstSharedPtr ul = model->getLink(xl.name);
        if (!ul || ul->collision_array.size() != xl.collision_lines.size())
            fail(where(F, xl.e) + ": urdfdom read " +
                 std::to_string(ul ? ul->collision_array.size() : 0) + " <collision> of " +
                 std::to_string(xl.collision_lines.size()) + " (its reason is printed on stderr)");
        for (std::size_t k = 0; k < ul->collision_array.size(); ++k) {
            const auto& col = *ul->collision_array[k];
            const std::string w =
                where(F, xl.collision_lines[k]) + ": <link name=\"" + xl.name + "\"> <collision>";
            const std::string shape_name = k == 0 ? xl.name : xl.name + "#" + std::to_string(k);
            const Eigen::Isometry3d pose = to_eigen(col.origin);
            if (!pose.matrix().allFinite()) fail(w + ": the <origin> is not finite");
            const urdf::Geometry* g = col.geometry.get();
            if (!g) fail(w + ": no <geometry>");
            if (!geometry::within_geometry_bounds(pose.translation()))
                fail(w + ": <origin xyz>: " +
                     geometry::geometry_bound_problem(pose.translation().cwiseAbs().maxCoeff()));
            // Sizes and scales: > 0 and within the geometry bound (geometry/bounds.hpp).
            const auto positive = [&](std::initializer_list<double> v, const char* what) {
                for (const double x : v) {
                    if (!(std::isfinite(x) && x > 0.0))
                        fail(w + ": " + what + " must be finite and > 0, got " + number(x));
                    if (!geometry::within_geometry_bounds(x))
                        fail(w + ": " + what + ": " + geometry::geometry_bound_problem(x));
                }
            };
            geometry::primitive p;
            switch (g->type) {
            case urdf::Geometry::BOX: {
                const auto& b = static_cast<const urdf::Box&>(*g);
                positive({b.dim.x, b.dim.y, b.dim.z}, "<box size>");
                p = geometry::primitive::box({b.dim.x, b.dim.y, b.dim.z}, pose, shape_name);
                break;
            }
            case urdf::Geometry::CYLINDER: {
                const auto& c = static_cast<const urdf::Cylinder&>(*g);
                positive({c.radius, c.length}, "<cylinder radius length>");
                p = geometry::primitive::cylinder(c.radius, c.length, pose, shape_name);
                break;
            }
            case urdf::Geometry::SPHERE: {
                const auto& s = static_cast<const urdf::Sphere&>(*g);
                positive({s.radius}, "<sphere radius>");
                p = geometry::primitive::sphere(s.radius, Eigen::Vector3d::Zero(), shape_name);
                p.pose = pose;
                break;
            }
            case urdf::Geometry::MESH: {
                const auto& m = static_cast<const urdf::Mesh&>(*g);
                const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
                positive({scale.x(), scale.y(), scale.z()}, "<mesh scale>");
                const auto tried = resolve_mesh_candidates(m.filename, dir, o.package_path);
                std::optional<fs::path> found;
                for (const auto& c : tried) {
                    std::error_code ec;
                    // The first name that exists: load_mesh refuses a FIFO, a device or a
                    // directory by name (io/input_file.hpp) instead of "not found".
                    if (fs::exists(c, ec)) {
                        found = c;
                        break;
                    }
                }
                if (!found) {
                    std::string list;
                    for (const auto& c : tried)
                        list += (list.empty() ? "" : ", ") + c.string();
                    throw error(errc::io_error,
                                w + ": mesh '" + m.filename + "' not found; tried: " + list);
                }
                std::error_code ec;
                const std::string key = fs::weakly_canonical(*found, ec).string() + " " +
                                        number(scale.x()) + " " + number(scale.y()) + " " +
                                        number(scale.z());
                auto& mesh = meshes[key];
                if (!mesh) {
                    r.mesh_files_.push_back(*found);
                    try {
                        mesh = std::make_shared<const geometry::triangle_mesh>(
                            geometry::load_mesh(*found, scale));
                    } catch (const error& e) {
                        throw error(e.code(),
                                    w + ": mesh '" + m.filename + "': " + bare_message(e));
                    }
                }
                p = geometry::primitive::triangles(mesh, pose, shape_name);
                break;
            }
            }
            r.bodies_.push_back({i, std::move(p)});
        }
    }

    // --- 8. self-collision pairs ---------------------------------------------------------------
    std::vector<bool> has_body(n, false);
    for (const auto& b : r.bodies_)
        has_body[b.link] = true;
    // Rigid groups: links joined by joints without a coordinate share a representative.
    std::vector<std::size_t> rep(n, 0);
    for (std::size_t i = 1; i < n; ++i)
        rep[i] = r.kind_[i] == urdf_robot::joint_kind::fixed ? rep[r.parent_[i]] : i;
    std::set<std::pair<std::size_t, std::size_t>> disabled;
    if (srdf) {
        // An entry naming a link the URDF lacks is skipped (MoveIt does the same): one warning
        // line names the links and the first entry's line.
        std::vector<std::string> unknown;
        std::size_t skipped = 0, first_line = 0;
        for (const auto& dp : srdf->disabled) {
            const auto a = r.find_link(dp.link1), b = r.find_link(dp.link2);
            if (!a || !b) {
                if (skipped++ == 0) first_line = dp.line;
                for (const auto* l : {&dp.link1, &dp.link2})
                    if (!r.find_link(*l) &&
                        std::find(unknown.begin(), unknown.end(), *l) == unknown.end())
                        unknown.push_back(*l);
                continue;
            }
            disabled.insert(std::minmax(*a, *b));
        }
        if (skipped > 0)
            r.warnings_.push_back(
                where(S, first_line) + ": <disable_collisions>: skipped " +
                std::to_string(skipped) + (skipped == 1 ? " entry" : " entries") +
                " naming links the URDF lacks: " + urdf_detail::quoted_list(unknown));
    }
    // Skipped pairs: counted, the first 8 per reason named (a pair's name is built only then:
    // a robot of many links has millions of pairs).
    struct skipped_pairs {
        std::size_t count = 0;
        std::vector<std::string> first;
        void add(const std::string& a, const std::string& b) {
            if (count++ < 8) first.push_back(a + "-" + b);
        }
        [[nodiscard]] std::string named() const {
            std::string s;
            for (const auto& x : first)
                s += (s.empty() ? "" : ", ") + x;
            if (count > first.size()) s += " and " + std::to_string(count - first.size()) + " more";
            return s.empty() ? s : ": " + s;
        }
    };
    skipped_pairs rigid, adjacent;
    std::size_t bodies_links = 0, all_pairs = 0, by_srdf = 0;
    for (std::size_t a = 0; a < n; ++a) {
        if (!has_body[a]) continue;
        ++bodies_links;
        for (std::size_t b = a + 1; b < n; ++b) {
            if (!has_body[b]) continue;
            ++all_pairs;
            if (rep[a] == rep[b]) {
                rigid.add(r.link_names_[a], r.link_names_[b]);
                continue;
            }
            if (srdf) {
                if (disabled.count({a, b})) {
                    ++by_srdf;
                    continue;
                }
            } else {
                const std::size_t ra = rep[a], rb = rep[b];
                if ((ra != 0 && rep[r.parent_[ra]] == rb) ||
                    (rb != 0 && rep[r.parent_[rb]] == ra)) {
                    adjacent.add(r.link_names_[a], r.link_names_[b]);
                    continue;
                }
            }
            if (r.self_pairs_.size() == max_self_pairs)
                fail(S.empty() ? F + ": more than " + std::to_string(max_self_pairs) +
                                     " self-collision pairs to check: give an SRDF that "
                                     "disables the pairs that cannot collide"
                               : S + ": more than " + std::to_string(max_self_pairs) +
                                     " self-collision pairs left to check after "
                                     "<disable_collisions>");
            r.self_pairs_.push_back({a, b});
        }
    }
    r.notes_ = "self-collision: " + std::to_string(r.self_pairs_.size()) + " of " +
               std::to_string(all_pairs) + " pairs of the " + std::to_string(bodies_links) +
               " links with collision bodies checked; skipped " + std::to_string(rigid.count) +
               " rigidly connected (no active joint between them)" + rigid.named();
    if (srdf)
        r.notes_ += "; skipped " + std::to_string(by_srdf) + " more disabled in " + S;
    else
        r.notes_ += "; no SRDF: skipped " + std::to_string(adjacent.count) +
                    " adjacent (one active joint apart)" + adjacent.named();

    // --- 9. named states -----------------------------------------------------------------------
    if (srdf)
        for (const auto& st : srdf->states) {
            const std::string sw = "<group_state name=\"" + st.name + "\">";
            Eigen::VectorXd q = Eigen::VectorXd::Constant(d, std::nan(""));
            for (const auto& [jn, given] : st.values) {
                double value = given;
                const auto it = joint_link.find(jn.name);
                if (it == joint_link.end())
                    fail(where(S, jn.line) + ": " + sw + ": unknown joint '" + jn.name + "'");
                const Eigen::Index k = r.source_[it->second];
                if (k < 0 || r.coordinate_link_[static_cast<std::size_t>(k)] != it->second)
                    continue; // not a coordinate (held, fixed or mimic)
                if (!(value >= lo[it->second] && value <= hi[it->second])) {
                    const double limit = value < lo[it->second] ? lo[it->second] : hi[it->second];
                    const std::string said = where(S, jn.line) + ": " + sw + ": joint '" + jn.name +
                                             "' = " + number(value) + " is outside its limits [" +
                                             number(lo[it->second]) + ", " +
                                             number(hi[it->second]) + "]";
                    if (!(std::abs(value - limit) <= joint_limit_tolerance)) fail(said);
                    r.warnings_.push_back(said + " by at most " + number(joint_limit_tolerance) +
                                          ": clamped onto " + number(limit));
                    value = limit;
                }
                q[k] = value;
            }
            const bool complete = !q.hasNaN();
            if (st.group == o.group && !o.group.empty() && !complete)
                for (Eigen::Index k = 0; k < d; ++k)
                    if (std::isnan(q[k]))
                        fail(where(S, st.line) + ": " + sw + ": no value for joint '" +
                             r.coordinate_names_[static_cast<std::size_t>(k)] + "' of the group");
            if (complete) r.states_.emplace_back(st.name, std::move(q));
        }
    return r;
}

} // namespace pcaprm::robots
