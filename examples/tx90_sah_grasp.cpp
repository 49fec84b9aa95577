// The flagship demo: plan a grasping motion for the TX90 arm + SAH hand in one of the paper's
// scenes (Rosell et al., Autonomous Robots 2013) with the adaptive PCA-based PRM or a baseline.
//
//   tx90_sah_grasp --task t-object --sampler pca --seed 1 --smooth 200 --out path.json
//
// Prints a summary, then as the last line one JSON object with the run's numbers (path_length and
// path_waypoints of the final path, after --smooth; path_length_raw before it). Every returned
// path is checked on a fresh FCL checker, whatever the profile (every waypoint, full
// self-collision, every segment certified free as a whole: collision/certified_motion.hpp; with
// --set verification=sampled, at 0.0005 control units): "verified" and "certified" in the JSON
// line and the path file. Exit code: 0 solved and verified, 1 not solved (or solved but not
// verified), 2 bad arguments.
//
//   tx90_sah_grasp --task t-object --verify PATH_FILE   checks a path (ours: "controls", or a
//                                                       plain list of 11 controls per line:
//                                                       apps/path_file.hpp); exit 0 only when
//                                                       it is certified, 1 when not
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <pcaprm/apps/atomic_file.hpp>
#include <pcaprm/apps/cli.hpp>
#include <pcaprm/apps/grasp_cli.hpp>
#include <pcaprm/apps/path_file.hpp>
#include <pcaprm/apps/scene_file.hpp>
#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/apps/view_file.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {

using pcaprm::robots::tx90_sah;
using configuration = tx90_sah::configuration;
using path_type = std::vector<configuration>;

nlohmann::json vec_json(const auto& v, double scale = 1.0) {
    nlohmann::json a = nlohmann::json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.push_back(v(i) * scale);
    return a;
}

nlohmann::json path_json(const pcaprm::tasks::task& t, const path_type& path,
                         const std::string& sampler, std::uint64_t seed, const char* level,
                         bool certified, pcaprm::path_check mode, double raw_length) {
    constexpr double rad2deg = 180.0 / 3.14159265358979323846;
    const tx90_sah model = pcaprm::apps::make_tx90_sah(t);
    nlohmann::json j;
    j["task"] = std::string(t.name);
    j["certified"] = certified; // every segment proved free (collision/certified_motion.hpp)
    j["verification"] = pcaprm::to_string(mode);
    j["sampler"] = sampler;
    j["seed"] = seed;
    j["self_collision"] = level;
    j["path_length"] = pcaprm::apps::path_length(path); // control space, after --smooth
    j["path_length_raw"] = raw_length;                  // the planner's path, before it
    j["units"] = {{"controls", "[0,1]"}, {"joints", "deg"}, {"flange", "m"}, {"scene", "m, rad"}};
    j["base"] = {{"position", vec_json(t.base.position)}, {"yaw", t.base.yaw}};
    nlohmann::json obs = nlohmann::json::array();
    for (const auto& o : t.obstacles) {
        obs.push_back({{"name", o.name},
                       {"kind", pcaprm::tasks::to_string(o.kind)},
                       {"dims", vec_json(o.dims)},
                       {"centre", vec_json(o.centre)},
                       {"axis", vec_json(o.axis)},
                       {"angle", o.angle}});
    }
    j["scene"] = {{"obstacles", obs}};
    nlohmann::json wps = nlohmann::json::array();
    for (const auto& c : path) {
        nlohmann::json joints = vec_json(tx90_sah::arm_joints(c), rad2deg);
        for (const auto& x : vec_json(tx90_sah::hand_joints(c), rad2deg))
            joints.push_back(x);
        // The flange pose: what a scene file's "wrist" goal takes (docs/scene-format.md, Goal).
        const Eigen::Quaterniond q(model.flange_pose(c).linear());
        wps.push_back({{"controls", vec_json(c)},
                       {"joints_deg", joints},
                       {"flange_position", vec_json(model.flange_position(c))},
                       {"flange_quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}},
                       {"branch", model.branch_of(c).index()}});
    }
    j["path"] = wps;
    return j;
}

} // namespace

int main(int argc, char** argv) {
    using namespace pcaprm::robots;
    using namespace pcaprm::apps;
    CLI::App app{"Plan a grasp for the TX90 + SAH hand with the adaptive PCA-based PRM "
                 "(Rosell et al. 2013) or a baseline sampler."};
    std::string task_name = "t-object", sampler_name = "pca", level_name = "full", out_file,
                profile_name = "strict", scene_path;
    std::uint64_t seed = 1;
    std::uint64_t smooth = pcaprm::apps::default_smooth_tries;
    std::string verify_file;
    std::vector<std::string> settings; // --set and the named planner flags, in order
    const auto names = [](const auto& list) {
        return std::vector<std::string>(std::begin(list), std::end(list));
    };
    auto* task_option =
        app.add_option("--task", task_name,
                       "A shipped task: data/tasks/NAME.json (t-object, yellow-can, ...)")
            ->capture_default_str();
    app.add_option("--scene", scene_path,
                   "Plan the scene and query of this file (docs/scene-format.md) instead of a "
                   "built-in task; its planner section applies before the flags")
        ->excludes(task_option);
    app.add_option("--sampler", sampler_name, "Sampler in the V_S slot")
        ->check(CLI::IsMember(names(sampler_kind_names)))
        ->capture_default_str();
    auto* profile_option =
        app.add_option(
               "--profile", profile_name,
               "Parameter profile: strict (ours, best measured), paper (the text's values), "
               "kautham-2013 (the authors' files and local planner); flags override it")
            ->check(CLI::IsMember(names(grasp_profile_names)))
            ->capture_default_str();
    using pcaprm::apps::count_in;
    app.add_option("--seed", seed, "Seed of the std::mt19937_64 used for every draw")
        ->check(count_in(0))
        ->capture_default_str();
    pcaprm::apps::add_setting_flags(app, settings);
    app.add_option("--self-collision", level_name, "Self-collision pairs tested while planning")
        ->check(CLI::IsMember({"full", "arm_only", "none"}))
        ->capture_default_str();
    app.add_option("--smooth", smooth, "Random shortcutting tries of the returned path (0: none)")
        ->check(count_in(0, max_smooth_tries))
        ->capture_default_str();
    app.add_option("--out", out_file,
                   "Write the path (controls, joints, flange) and scene as JSON, if verified");
    app.add_option("--verify", verify_file,
                   "Only check this path file (ours, or 11 controls per line) in the task's "
                   "scene, full self-collision: exit 0 when certified, 1 when not");
    std::string viewer_file;
    double viewer_step = pcaprm::apps::default_view_step;
    app.add_option(
        "--viewer-out", viewer_file,
        "Write the browser viewer's file (viewer/, docs/viewer.md): world poses of every "
        "shape along the path, the roadmap, V_S; also when not solved");
    app.add_option("--viewer-step", viewer_step,
                   "Control-space distance between the viewer file's frames")
        ->check(pcaprm::apps::positive_number())
        ->capture_default_str();
    pcaprm::tasks::task task;
    grasp_options opt;
    std::optional<tx90_sah_checker> checker; // built once: the start/goal check, then planning
    try {
        app.parse(argc, argv);
        // A shipped task is a scene file too: one code path. The options: the profile's rows,
        // the file's rows for that profile (planner.profiles), its planner.settings, then --set
        // and the shortcut flags.
        auto scene = scene_path.empty() ? pcaprm::apps::load_task_scene(task_name)
                                        : pcaprm::apps::load_scene(scene_path);
        if (scene.urdf)
            throw pcaprm::error(pcaprm::errc::invalid_parameter,
                                scene.file +
                                    ": /robot: a URDF robot is planned by pcaprm_plan --scene");
        if (scene.profile && profile_option->count() == 0) profile_name = *scene.profile;
        opt = pcaprm::apps::options_with_settings(*grasp_profile_from_name(profile_name), scene,
                                                  *sampler_kind_from_name(sampler_name), settings);
        task = std::move(scene.task);
        task_name = task.name;
        opt.level = *self_collision_from_name(level_name);
        // A colliding start or goal is named now, with what it collides with.
        checker.emplace(make_tx90_sah_checker(task, opt.level, opt.narrow));
        if (!verify_file.empty()) {
            if (app.count("--out") + app.count("--viewer-out") > 0)
                throw pcaprm::error(pcaprm::errc::invalid_parameter,
                                    "--verify: checks a path only; --out and --viewer-out are "
                                    "for planning");
            const auto rows = pcaprm::apps::read_path_file(verify_file, 11, "controls");
            path_type path;
            for (std::size_t i = 0; i < rows.size(); ++i) {
                if (!((rows[i].array() >= 0.0).all() && (rows[i].array() <= 1.0).all()))
                    throw pcaprm::error(pcaprm::errc::invalid_parameter,
                                        verify_file + ": waypoint " + std::to_string(i) +
                                            ": controls must be in [0, 1]");
                path.push_back(rows[i]);
            }
            const auto v = check_path(task, self_collision::full, path, opt.verification);
            auto j = pcaprm::apps::verify_report(verify_file, path.size(), opt.verification, v);
            j["task"] = task.name;
            std::cout << j.dump() << std::endl;
            return v.certified ? 0 : 1;
        }
        for (const auto& [what, q] : {std::pair{"init", task.init}, std::pair{"goal", task.goal}}) {
            if (checker->is_valid(q)) continue;
            const auto c = checker->closest(q);
            throw pcaprm::error(
                pcaprm::errc::invalid_parameter,
                (scene_path.empty() ? "task " + task_name : scene_path) + ": /query/" + what +
                    ": in collision: robot shape '" + std::string(c.robot_shape) + "' with " +
                    (c.self ? "robot shape '" : "obstacle '") + std::string(c.other_shape) + "'");
        }
        // The viewer file's frames are bounded (max_view_frames): any path is at least as long
        // as the straight line, so a step that is too small for it is refused now.
        if (!viewer_file.empty())
            pcaprm::apps::check_view_frames(std::vector{task.init, task.goal}, viewer_step,
                                            "--viewer-step",
                                            "even the straight line from init to goal");
        // Outputs: not empty, not one file twice, not an input (docs/errors.md, "Output files").
        std::vector<pcaprm::apps::file_argument> outputs,
            inputs{{scene_path.empty() ? "--task" : "--scene", scene.file}};
        if (app.count("--out") > 0) outputs.push_back({"--out", out_file});
        if (app.count("--viewer-out") > 0) outputs.push_back({"--viewer-out", viewer_file});
        for (const auto& o : task.obstacles)
            if (o.mesh) {
                const std::filesystem::path m(o.mesh->file);
                inputs.push_back(
                    {"--scene mesh",
                     m.is_absolute() ? m : std::filesystem::path(scene.file).parent_path() / m});
            }
        pcaprm::apps::check_distinct_outputs(outputs, inputs);
        // A missing or unwritable folder is found now, not after planning.
        if (!out_file.empty()) pcaprm::apps::check_output_file(out_file);
        if (!viewer_file.empty()) pcaprm::apps::check_output_file(viewer_file);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::Success&) { // --list-settings (CallForHelp is a Success too)
        return 0;
    } catch (const CLI::ParseError& e) {
        (void)app.exit(e);
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }

    const auto kind = *sampler_kind_from_name(sampler_name);
    std::mt19937_64 rng(seed);
    pcaprm::plan_result<configuration> r;
    grasp_trace trace; // recorded for --viewer-out only; it draws nothing
    try {
        r = plan_grasp(*checker, task, kind, rng, opt, viewer_file.empty() ? nullptr : &trace);
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }

    std::printf("task %s, sampler %s, profile %s, seed %llu, self-collision %s\n",
                task_name.c_str(), sampler_name.c_str(), profile_name.c_str(),
                static_cast<unsigned long long>(seed), level_name.c_str());
    std::printf("status: %s%s%s\n", pcaprm::to_string(r.status), r.message.empty() ? "" : ": ",
                r.message.c_str());
    std::printf("samples %zu checked / %zu attempts (free %zu), roadmap %zu nodes / %zu edges, "
                "|S| %zu, motion checks %zu, %.3f s\n",
                r.samples, r.attempts, r.free_samples, r.nodes, r.edges, r.pca_set_size,
                r.motion_checks, r.time_s);

    path_type path = r.path;
    const double raw_length = path_length(path);
    bool verified = false, certified = false;
    std::size_t verify_queries = 0;
    std::string verify_detail;
    if (r.solved()) {
        const double raw = raw_length;
        std::printf("path: %zu waypoints, length %.4f (control space)\n", path.size(), raw);
        if (smooth > 0) {
            // Shortcuts are checked in control space, at the planning step or 0.005, the finer.
            const double step =
                opt.metric == edge_metric::controls ? std::min(opt.prm.resolution, 0.005) : 0.005;
            const std::size_t applied = pcaprm::apps::shortcut(
                path, task, opt.level, step, static_cast<std::size_t>(smooth), rng);
            std::printf(
                "smoothing: %llu tries, %zu shortcuts, %zu waypoints, length %.4f -> %.4f\n",
                static_cast<unsigned long long>(smooth), applied, path.size(), raw,
                path_length(path));
        }
        // The check of the returned path, whatever the profile and flags: full self-collision,
        // every waypoint, every segment certified (or sampled at strict_verification_resolution
        // control units with verification=sampled).
        const auto v = check_path(task, self_collision::full, path, opt.verification);
        verified = v.valid;
        certified = v.certified;
        verify_queries = v.queries;
        verify_detail = v.detail;
        if (opt.verification == pcaprm::path_check::certified)
            std::printf("certified verification, full self-collision: %s (%zu clearance bounds, "
                        "%zu configurations)%s%s\n",
                        v.certified ? "certified free"
                                    : "NOT CERTIFIED (solved, not verified; no --out file written)",
                        v.queries, v.configurations, v.detail.empty() ? "" : ": ",
                        v.detail.c_str());
        else if (v.valid)
            std::printf("sampled verification at %.6g control units, full self-collision: "
                        "collision-free (%zu checks)\n",
                        strict_verification_resolution, v.checks);
        else
            std::printf("sampled verification at %.6g control units, full self-collision: "
                        "FAILED at %s %zu (solved, not verified; no --out file written)\n",
                        strict_verification_resolution, v.invalid_waypoint ? "waypoint" : "segment",
                        v.first_invalid);
        // The viewer file's frames for this path, before any file is written (exit 2: nothing).
        if (!viewer_file.empty()) {
            try {
                pcaprm::apps::check_view_frames(path, viewer_step, "--viewer-step");
            } catch (const std::exception& e) {
                std::cerr << "error: " << e.what() << "\n";
                return 2;
            }
        }
        if (v.valid && !out_file.empty()) {
            try {
                pcaprm::apps::write_file_atomically(
                    out_file, path_json(task, path, sampler_name, seed, to_string(opt.level),
                                        v.certified, opt.verification, raw_length)
                                      .dump(1) +
                                  "\n");
            } catch (const std::exception& e) {
                std::cerr << "error: " << e.what() << "\n";
                return 2;
            }
            std::printf("path written to %s\n", out_file.c_str());
        }
    }

    if (!viewer_file.empty()) {
        view_run run{task_name, sampler_name, profile_name, level_name, pcaprm::to_string(r.status),
                     seed,      r.solved(),   verified};
        std::size_t frames = 0;
        try {
            const auto view =
                view_json(task, run, r.solved() ? path : path_type{}, &trace, viewer_step);
            frames = view["path"]["frames"].get<std::size_t>();
            pcaprm::apps::write_file_atomically(viewer_file, view.dump() + "\n");
        } catch (const std::exception& e) {
            std::cerr << "error: " << e.what() << "\n";
            return 2;
        }
        std::printf("viewer file written to %s (%zu frames)\n", viewer_file.c_str(), frames);
    }

    nlohmann::json j;
    j["task"] = task_name;
    j["sampler"] = sampler_name;
    j["profile"] = profile_name;
    j["seed"] = seed;
    j["solved"] = r.solved();
    j["verified"] = verified; // the check of the returned path
    j["certified"] = certified;
    j["verification"] = pcaprm::to_string(opt.verification);
    j["verify_queries"] = verify_queries;
    if (!verify_detail.empty()) j["verify_detail"] = verify_detail;
    j["status"] = pcaprm::to_string(r.status);
    j["samples"] = r.samples;   // configurations checked by the samplers (the caption)
    j["attempts"] = r.attempts; // sampler attempts (the authors' count)
    j["free_samples"] = r.free_samples;
    j["nodes"] = r.nodes;
    j["edges"] = r.edges;
    j["collision_checks"] = r.collision_checks;
    j["time_s"] = r.time_s;
    j["path_length"] = r.solved() ? path_length(path) : 0.0;
    j["path_waypoints"] = path.size();
    j["path_length_raw"] = r.solved() ? raw_length : 0.0; // before --smooth
    j["self_collision"] = level_name;
    std::cout << j.dump() << std::endl;
    return r.solved() && verified ? 0 : 1;
}
