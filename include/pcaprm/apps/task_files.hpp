#pragma once
// The shipped tasks: data/tasks/<name>.json (the paper's T-object and yellow-can grasps, ...),
// read by the scene-file reader, so a built-in task and a user's file take one code path.
//
//   auto t = pcaprm::apps::load_task("t-object");
//
// The data folder is $PCAPRM_DATA_DIR when set, else PCAPRM_DATA_DIR as compiled in: the CMake
// targets define it (the source tree's data/ in a build tree or add_subdirectory,
// <prefix>/share/pcaprm for an installed package).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "pcaprm/apps/scene_file.hpp"
#include "pcaprm/error.hpp"
#include "pcaprm/tasks/task.hpp"

namespace pcaprm::apps {

// The folder holding tasks/ (and scene.schema.json). Throws if none is known.
[[nodiscard]] inline std::filesystem::path data_directory() {
    if (const char* env = std::getenv("PCAPRM_DATA_DIR"); env && *env) return env;
#ifdef PCAPRM_DATA_DIR
    return PCAPRM_DATA_DIR;
#else
    throw error(errc::io_error, "no data folder for the shipped tasks: set PCAPRM_DATA_DIR to the "
                                "folder holding tasks/*.json (pcaprm's data/)");
#endif
}

// The names of the shipped tasks (the tasks/*.json file names), sorted; empty if the folder is
// missing.
[[nodiscard]] inline std::vector<std::string> shipped_task_names() {
    std::vector<std::string> names;
    std::error_code ec;
    const auto folder = data_directory() / "tasks";
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
         it.increment(ec))
        if (it->path().extension() == ".json") names.push_back(it->path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

// The file of a shipped task; throws naming the task, the folder looked in and the names there.
[[nodiscard]] inline std::filesystem::path task_file(std::string_view name) {
    const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    });
    const auto folder = data_directory() / "tasks";
    const auto file = folder / (std::string(name) + ".json");
    // Anything of that name: load_scene refuses a FIFO, a device or a directory by name
    // (io/input_file.hpp), without opening it.
    std::error_code ec;
    if (plain && std::filesystem::exists(file, ec)) return file;
    std::string known;
    for (const auto& n : shipped_task_names())
        known += (known.empty() ? "" : ", ") + n;
    throw error(errc::invalid_parameter,
                "unknown task '" + std::string(name) + "': no " + file.string() +
                    (known.empty() ? " (no task files there; set PCAPRM_DATA_DIR)"
                                   : " (shipped: " + known + ")"));
}

// A shipped task's scene file (task, profile, its tunings of the profiles, settings): what
// profile_options(profile, scene, sampler) needs (a shipped task's tuned rows are in its file).
[[nodiscard]] inline scene_file load_task_scene(std::string_view name) {
    return load_scene(task_file(name).string());
}

// A shipped task (the scene without its planner section: for options, use load_task_scene).
[[nodiscard]] inline tasks::task load_task(std::string_view name) {
    return load_task_scene(name).task;
}

} // namespace pcaprm::apps
