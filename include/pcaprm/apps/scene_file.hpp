#pragma once
// Scene and query files of the hand-arm planner (docs/scene-format.md, data/scene.schema.json):
// the robot base, the obstacles, the query and planner settings as JSON, read into a
// tasks::task. Every error names the file, the JSON pointer of the field and what is wrong:
//
//   pcaprm: invalid parameter: shelf.json: /obstacles/3/size/1: must be a finite number > 0
//
// Needs nlohmann-json (not part of pcaprm::core). Definitions: impl/scene_file.ipp.
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "pcaprm/apps/impl/config.hpp"
#include "pcaprm/apps/profile_names.hpp"
#include "pcaprm/apps/settings.hpp"
#include "pcaprm/error.hpp"
#include "pcaprm/geometry/bounds.hpp"
#include "pcaprm/geometry/triangle_mesh.hpp"
#include "pcaprm/io/input_file.hpp"
#include "pcaprm/robots/tx90_sah/model.hpp"
#include "pcaprm/robots/tx90_sah/tx90.hpp"
#include "pcaprm/tasks/task.hpp"

namespace pcaprm::apps {

inline constexpr const char* scene_format = "pcaprm-scene/1";

// What a scene file describes: the task (base, obstacles, query) and its planner section: the
// profile, the file's tuning of each profile (rows applied after the profile's: planner.profiles)
// and settings (registry keys, docs/settings.md, applied after both).
// A robot read from URDF (+ SRDF) files, as a scene file's "robot" describes it (paths are
// resolved against the scene file's folder). apps/robot_scene.hpp loads it (pcaprm::urdf).
struct urdf_robot_description {
    std::filesystem::path urdf;
    std::optional<std::filesystem::path> srdf;
    std::string group;               // SRDF group, or
    std::vector<std::string> joints; // an explicit joint list (both empty: every movable joint)
    std::string tip;                 // pos(c): the origin of this link (empty: the group's tip)
    std::vector<std::pair<std::string, double>> fixed; // joints outside the group
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    std::vector<std::filesystem::path> package_path;
    // "allowed_collisions": pairs of names never tested against each other (MoveIt's allowed
    // collision matrix): a link with a link (that self pair dropped) or a link with an obstacle
    // of the scene. Resolved against the robot once it is loaded (apps/robot_scene.hpp).
    std::vector<std::array<std::string, 2>> allowed;
    // The "robot" object as written: the writer (to_scene_json) gives it back field by field,
    // so that write -> read -> write is the same text.
    nlohmann::json written;
    // The query as written: its form depends on the robot's joints, so it is read once the
    // robot is loaded (apps/robot_scene.hpp), with these pointers in its messages.
    nlohmann::json init, goal;
};

struct scene_file {
    std::string file; // as given to load_scene or parse_scene (its messages name it)
    // The TX90 + SAH task ("model": "tx90-sah"); for a URDF robot, its name and obstacles only.
    tasks::task task;
    std::optional<urdf_robot_description> urdf; // "robot": {"urdf": ...}
    // The robot's model: "tx90-sah", "urdf" (a URDF robot), or another robot package's name
    // (apps/package.hpp), whose "robot" object and query ({"init", "goal"}) are kept as written
    // for the package to read; the name and obstacles are read here for every robot.
    std::string model = "tx90-sah";
    nlohmann::json robot, query;
    // "narrowing": what made the file from another by growing the obstacles near its goal
    // (apps/narrowing.hpp, pcaprm_narrow): the target and measured goal clearance, the growth,
    // the obstacles grown, the source file. Not used for planning; null when absent.
    nlohmann::json narrowing;
    bool has_reference = false; // the file has a "reference" section
    std::optional<std::string> profile;
    std::vector<std::string> settings; // "key=value"
    tuned_profiles profiles;           // planner.profiles.<name>.{settings, pca, baseline}
};

// Reads a parsed scene file; `file` names it in errors. `models`: the names of the robot
// packages beside tx90-sah and urdf whose "model" the reader accepts and keeps as written
// (apps/package.hpp; the programs pass their packages'); any other model is refused.
[[nodiscard]] PCAPRM_APPS_INLINE scene_file
parse_scene(const nlohmann::json& j, const std::string& file,
            std::span<const std::string_view> models = {});

// Reads a scene file from disk: a regular file of at most io::scene_input.max_bytes (64 MB;
// a FIFO, a device or a directory is refused by name without being opened: io/input_file.hpp),
// strict JSON with no key twice in an object.
[[nodiscard]] PCAPRM_APPS_INLINE scene_file
load_scene(const std::string& path, std::span<const std::string_view> models = {});

// The "reference" section of a task (empty fields left out).
[[nodiscard]] PCAPRM_APPS_INLINE nlohmann::ordered_json reference_json(const tasks::task& t);

// A task as a scene file (the writer of data/tasks/; parse_scene(to_scene_json(t)) == t), fields
// in the documented order, numbers in round-trip precision.
[[nodiscard]] PCAPRM_APPS_INLINE nlohmann::ordered_json to_scene_json(const tasks::task& t);

// A setting row as the JSON value of its registry type: 0.25, 40, true, "goal_region".
[[nodiscard]] PCAPRM_APPS_INLINE nlohmann::ordered_json setting_json(std::string_view row);

// The planner section of a scene (an empty object if it has none), in reading order:
// profile, profiles (settings, pca, baseline rows of each), settings.
[[nodiscard]] PCAPRM_APPS_INLINE nlohmann::ordered_json planner_json(const scene_file& s);

// A scene as a scene file: to_scene_json(task) with its planner section before "reference";
// a URDF robot's scene with its "robot" object and query as written (fields in the documented
// order) and "reference" only when it has one. Write -> read -> write is the same text.
[[nodiscard]] PCAPRM_APPS_INLINE nlohmann::ordered_json to_scene_json(const scene_file& s);

// The text of a scene file: one line per top-level field, per obstacle, per configuration and
// per planner field (per profile in planner.profiles).
[[nodiscard]] PCAPRM_APPS_INLINE std::string scene_text(const scene_file& s);

// The text of a task's scene file (no planner section).
[[nodiscard]] PCAPRM_APPS_INLINE std::string scene_text(const tasks::task& t);

} // namespace pcaprm::apps

#ifndef PCAPRM_SEPARATE_COMPILATION
#include "pcaprm/apps/impl/scene_file.ipp"
#endif
