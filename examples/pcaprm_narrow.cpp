// The narrowness knob (issue 29, apps/narrowing.hpp): writes a scene whose goal pocket has the
// given clearance, by growing the obstacles near the goal until the goal's exact clearance (FCL's
// distance from the robot's collision bodies to the obstacles) is the target:
//
//   pcaprm_narrow --scene data/mbm/panda/cage-0001.json --clearance 0.002 --out cage-2mm.json
//   pcaprm_narrow --task t-object --clearance 0.001 --out t-object-1mm.json
//
// The file written is the scene with the near obstacles grown and a "narrowing" record (target,
// measured clearance, growth, the obstacles grown, the source); its relative file names are
// rewritten for the output's folder. Exit 0 written, 2 bad arguments or input (one line naming
// the file and the field, nothing written: docs/errors.md w1-w7).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <pcaprm/apps/atomic_file.hpp>
#include <pcaprm/apps/cli.hpp>
#include <pcaprm/apps/narrowing.hpp>
#include <pcaprm/apps/scene_file.hpp>
#include <pcaprm/apps/task_files.hpp>

int main(int argc, char** argv) {
    namespace apps = pcaprm::apps;
    CLI::App app{"Write a scene whose goal has the given clearance: the obstacles near the goal "
                 "grown until the goal's exact clearance is the target (issue 29)."};
    std::string scene_path, task_name, out;
    apps::narrowing_options o;
    auto* scene_option = app.add_option("--scene", scene_path,
                                        "The scene file (a URDF robot's or the TX90 + SAH's)");
    app.add_option("--task", task_name, "A shipped TX90 + SAH task (data/tasks)")
        ->excludes(scene_option);
    app.add_option("--clearance", o.clearance,
                   "The goal's clearance to reach (m): > 0, at most the goal's clearance now")
        ->required();
    app.add_option("--near", o.near,
                   "Obstacles within this distance of the robot at the goal are grown (m)")
        ->capture_default_str();
    app.add_option("--out", out, "The scene file to write")->required();
    try {
        app.parse(argc, argv);
        if (scene_path.empty() && task_name.empty()) throw CLI::RequiredError("--scene or --task");
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    try {
        const std::string in =
            scene_path.empty() ? apps::task_file(task_name).string() : scene_path;
        apps::check_output_file(out);
        const apps::scene_file s = apps::load_scene(in);
        // The output must not name an input: the scene (or the shipped task file), the robot's
        // URDF and SRDF, a mesh obstacle's file.
        std::vector<apps::file_argument> inputs{{scene_path.empty() ? "--task" : "--scene", in}};
        if (s.urdf) {
            inputs.push_back({"--scene /robot/urdf", s.urdf->urdf.string()});
            if (s.urdf->srdf) inputs.push_back({"--scene /robot/srdf", s.urdf->srdf->string()});
        }
        for (const auto& o : s.task.obstacles)
            if (o.mesh)
                inputs.push_back(
                    {"--scene /obstacles " + o.name,
                     (std::filesystem::path(in).parent_path() / o.mesh->file).string()});
        apps::check_distinct_outputs({{"--out", out}}, inputs);
        auto n = apps::narrow_scene(s, o, scene_path.empty() ? "task " + task_name : scene_path);
        const auto folder = [](const std::string& f) {
            const auto p = std::filesystem::path(f).parent_path();
            return p.empty() ? std::filesystem::path(".") : p;
        };
        apps::relocate_scene_paths(n.scene, folder(in), folder(out));
        apps::write_file_atomically(out, apps::scene_text(n.scene));
        const auto& r = n.result;
        std::string grown;
        for (const auto& g : r.grown)
            grown += (grown.empty() ? "" : ", ") + g;
        std::printf("%s: goal clearance %.6g m -> %.9g m (target %.6g m): %zu obstacles grown by "
                    "%.9g m (%s), nearest '%s', start clearance %.6g m, %zu evaluations; wrote "
                    "%s\n",
                    in.c_str(), r.original, r.clearance, o.clearance, r.grown.size(), r.growth,
                    grown.c_str(), r.nearest.c_str(), r.start_clearance, r.evaluations,
                    out.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
}
