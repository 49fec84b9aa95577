// Plans the query of a scene file whose robot is a URDF robot (docs/robots.md,
// docs/scene-format.md) with the region PRM and the PCA strategy or a baseline:
//
//   pcaprm_plan --scene data/examples/panda-table-pick.json --seed 1 --smooth 100
//               --out path.json --viewer-out view.json   (one line)
//
// Prints a summary, then as the last line one JSON object with the run's numbers. Every returned
// path is checked on a fresh FCL checker after shortcutting (every waypoint, every self pair,
// every segment certified free as a whole: collision/certified_motion.hpp; with --set
// verification=sampled, at the planning resolution / 10, at most 0.001 rad): "verified" and
// "certified" in the JSON line and the path file. Exit code: 0 solved and verified, 1 not solved
// (or not verified), 2 bad arguments or input.
//
//   pcaprm_plan --scene S --verify PATH_FILE     checks a path (ours, or a plain list of
//                                                configurations: apps/path_file.hpp) and exits
//                                                0 only when it is certified, 1 when not
// The TX90 + SAH scenes ("model": "tx90-sah") are planned by tx90_sah_grasp.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <pcaprm/apps/atomic_file.hpp>
#include <pcaprm/apps/cli.hpp>
#include <pcaprm/apps/grasp_cli.hpp>
#include <pcaprm/apps/path_file.hpp>
#include <pcaprm/apps/robot_planning.hpp>
#include <pcaprm/apps/scene_file.hpp>
#include <pcaprm/apps/settings.hpp>
#include <pcaprm/apps/view_file.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace {

using path_type = std::vector<Eigen::VectorXd>;

nlohmann::json numbers(const Eigen::VectorXd& v) {
    nlohmann::json a = nlohmann::json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i)
        a.push_back(v[i]);
    return a;
}

nlohmann::json path_json(const pcaprm::apps::robot_task& t, const path_type& path,
                         const std::string& sampler, std::uint64_t seed,
                         const pcaprm::path_verification& v, pcaprm::path_check mode,
                         double raw_length) {
    nlohmann::json j;
    j["task"] = t.name;
    j["path_length"] =
        pcaprm::path_length(pcaprm::apps::robot_space(*t.robot), path); // after --smooth
    j["path_length_raw"] = raw_length; // the planner's path, before --smooth
    j["certified"] = v.certified;      // every segment proved free (collision/certified_motion.hpp)
    j["verification"] = pcaprm::to_string(mode);
    j["robot"] = t.robot->name();
    j["sampler"] = sampler;
    j["seed"] = seed;
    j["joints"] = t.robot->coordinate_names();
    j["tip"] = t.robot->tip_name();
    j["units"] = {{"positions", "rad (m for prismatic joints)"}, {"tip", "m"}};
    nlohmann::json wps = nlohmann::json::array();
    for (const auto& c : path) {
        const Eigen::Isometry3d tip = t.robot->tip_pose(c);
        const Eigen::Quaterniond q(tip.linear());
        const Eigen::Vector3d p = tip.translation();
        wps.push_back({{"positions", numbers(c)},
                       {"tip_position", {p.x(), p.y(), p.z()}},
                       {"tip_quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}});
    }
    j["path"] = wps;
    return j;
}

} // namespace

int main(int argc, char** argv) {
    using namespace pcaprm::apps;
    CLI::App app{"Plan the query of a scene file with a URDF robot (the region PRM with the "
                 "adaptive PCA-based sampling of Rosell et al. 2013, or a baseline)."};
    std::string scene_path, sampler_name = "pca", out_file, viewer_file, verify_file;
    std::uint64_t seed = 1;
    std::uint64_t smooth = default_smooth_tries;
    double viewer_step = default_view_step;
    std::vector<std::string> settings; // --set and the shortcut flags (--regions, ...), in order
    app.add_option("--scene", scene_path, "The scene and query file (docs/scene-format.md)");
    app.add_option("--sampler", sampler_name, "Strategy in the V_S slot")
        ->check(CLI::IsMember(
            std::vector<std::string>(std::begin(sampler_kind_names), std::end(sampler_kind_names))))
        ->capture_default_str();
    app.add_option("--seed", seed, "Seed of the std::mt19937_64 used for every draw")
        ->check(count_in(0))
        ->capture_default_str();
    add_setting_flags<robot_plan_options>(app, settings);
    app.add_option("--smooth", smooth, "Random shortcutting tries of the returned path (0: none)")
        ->check(count_in(0, max_smooth_tries))
        ->capture_default_str();
    app.add_option("--out", out_file,
                   "Write the path (joint values, tip poses) as JSON, if verified");
    app.add_option(
        "--viewer-out", viewer_file,
        "Write the browser viewer's file (viewer/, docs/viewer.md); also when not solved");
    app.add_option("--verify", verify_file,
                   "Only check this path file (ours, or one configuration per line) in the "
                   "scene: exit 0 when certified, 1 when not");
    app.add_option("--viewer-step", viewer_step,
                   "Configuration-space distance between frames [rad]")
        ->check(positive_number())
        ->capture_default_str();

    robot_task task;
    robot_plan_options opt;
    std::optional<robot_checker> checker;
    try {
        app.parse(argc, argv);
        if (scene_path.empty()) throw CLI::RequiredError("--scene");
        const auto scene = load_scene(scene_path);
        if (!scene.urdf)
            throw pcaprm::error(pcaprm::errc::invalid_parameter,
                                scene_path +
                                    ": /robot: the TX90 + SAH (model tx90-sah) is planned by "
                                    "tx90_sah_grasp --scene");
        task = load_robot_task(scene);
        std::cout << "robot " << task.robot->name() << ": " << task.robot->dimension()
                  << " joints, tip " << task.robot->tip_name() << ", "
                  << task.robot->collision_bodies().size() << " collision bodies, "
                  << task.robot->self_collision_pairs().size() << " self pairs";
        if (!task.allowed_self_pairs.empty() || !task.allowed_obstacles.empty())
            std::cout << " (the scene allows " << task.allowed_self_pairs.size() << " link pairs, "
                      << task.allowed_obstacles.size() << " link-obstacle pairs)";
        std::cout << "\n";
        if (!task.robot->self_collision_notes().empty())
            std::cout << task.robot->self_collision_notes() << "\n";
        for (const auto& w : task.warnings) // MoveIt's conventions (apps/robot_scene.hpp)
            std::cerr << "pcaprm: warning: " << w << "\n";
        // The scene's settings, then the command line's; the region space first, since the
        // defaults depend on it (robot_plan_options::default_prm).
        std::vector<std::string> all = scene.settings;
        all.insert(all.end(), settings.begin(), settings.end());
        robot_plan_options scratch;
        for (const auto& s : all)
            apply_setting(s, scratch);
        opt = default_robot_options(scratch.region_kind);
        for (const auto& s : all)
            apply_setting(s, opt);
        opt.prm.validate();
        checker.emplace(make_robot_task_checker(task, opt.narrow));
        if (!verify_file.empty()) {
            if (app.count("--out") + app.count("--viewer-out") > 0)
                throw pcaprm::error(pcaprm::errc::invalid_parameter,
                                    "--verify: checks a path only; --out and --viewer-out are "
                                    "for planning");
            const auto path = read_path_file(verify_file, task.robot->dimension(), "positions");
            for (std::size_t i = 0; i < path.size(); ++i)
                for (Eigen::Index k = 0; k < path[i].size(); ++k)
                    if (!(path[i][k] >= task.robot->lower()[k] &&
                          path[i][k] <= task.robot->upper()[k]))
                        throw pcaprm::error(
                            pcaprm::errc::invalid_parameter,
                            verify_file + ": waypoint " + std::to_string(i) + ": joint '" +
                                task.robot->coordinate_names()[static_cast<std::size_t>(k)] +
                                "' = " + std::to_string(path[i][k]) + " is outside its limits [" +
                                std::to_string(task.robot->lower()[k]) + ", " +
                                std::to_string(task.robot->upper()[k]) + "]");
            const double strict = std::min(opt.prm.resolution, 0.01) / 10.0;
            const auto v = check_robot_path(task, path, opt.verification, strict);
            auto j = verify_report(verify_file, path.size(), opt.verification, v);
            j["scene"] = scene_path;
            std::cout << j.dump() << std::endl;
            return v.certified ? 0 : 1;
        }
        for (const auto& [what, q] : {std::pair{"init", task.init}, std::pair{"goal", task.goal}}) {
            if (checker->is_valid(q)) continue;
            const auto c = checker->closest(q);
            throw pcaprm::error(pcaprm::errc::invalid_parameter,
                                scene_path + ": /query/" + what + ": in collision: robot body '" +
                                    std::string(c.robot_shape) + "' with " +
                                    (c.self ? "robot body '" : "obstacle '") +
                                    std::string(c.other_shape) + "'");
        }
        // The viewer file's frames are bounded (max_view_frames): any path is at least as long
        // as the straight line, so a step that is too small for it is refused now.
        if (!viewer_file.empty())
            check_view_frames(std::vector{task.init, task.goal}, viewer_step, "--viewer-step",
                              "even the straight line from init to goal");
        // Outputs: not empty, not one file twice, not an input (docs/errors.md, "Output files").
        std::vector<file_argument> outputs,
            inputs{{"--scene", scene_path}, {"--scene /robot/urdf", scene.urdf->urdf}};
        if (app.count("--out") > 0) outputs.push_back({"--out", out_file});
        if (app.count("--viewer-out") > 0) outputs.push_back({"--viewer-out", viewer_file});
        if (scene.urdf->srdf) inputs.push_back({"--scene /robot/srdf", *scene.urdf->srdf});
        // Every file the scene pulls in: the robot's meshes (as the URDF resolved them) and its
        // package folders count as inputs too.
        for (const auto& m : task.robot->mesh_files())
            inputs.push_back({"--scene /robot mesh", m});
        for (const auto& p : scene.urdf->package_path)
            inputs.push_back({"--scene /robot/package_path", p});
        for (const auto& o : task.obstacles)
            if (o.mesh) {
                const std::filesystem::path m(o.mesh->file);
                inputs.push_back(
                    {"--scene mesh",
                     m.is_absolute() ? m : std::filesystem::path(scene_path).parent_path() / m});
            }
        check_distinct_outputs(outputs, inputs);
        if (!out_file.empty()) check_output_file(out_file);
        if (!viewer_file.empty()) check_output_file(viewer_file);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::Success&) { // --list-settings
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
    pcaprm::plan_result<Eigen::VectorXd> r;
    robot_trace trace;
    try {
        r = plan_robot(*checker, task, kind, rng, opt, viewer_file.empty() ? nullptr : &trace);
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
    std::printf("scene %s, robot %s, sampler %s, regions %s, seed %llu\n", task.name.c_str(),
                task.robot->name().c_str(), sampler_name.c_str(), to_string(opt.region_kind),
                static_cast<unsigned long long>(seed));
    std::printf("status: %s%s%s\n", pcaprm::to_string(r.status), r.message.empty() ? "" : ": ",
                r.message.c_str());
    std::printf("samples %zu checked / %zu attempts (free %zu), roadmap %zu nodes / %zu edges, "
                "|S| %zu, motion checks %zu, collision checks %zu, %.3f s\n",
                r.samples, r.attempts, r.free_samples, r.nodes, r.edges, r.pca_set_size,
                r.motion_checks, r.collision_checks, r.time_s);

    const auto space = robot_space(*task.robot);
    path_type path = r.path;
    const double raw_length = pcaprm::path_length(space, path);
    bool verified = false, certified = false;
    std::size_t verify_queries = 0;
    std::string verify_detail;
    // The strict re-check: a tenth of the planning resolution, and never coarser than 0.001 rad
    // (a tenth of the default 0.01), whatever --set resolution says.
    const double strict =
        std::min(opt.prm.resolution,
                 robot_plan_options::default_prm(region_space::joint).resolution) /
        10.0;
    if (r.solved()) {
        if (smooth > 0) {
            const std::size_t applied =
                shortcut_robot_path(task, path, opt.prm.resolution, smooth, rng);
            std::printf(
                "smoothing: %llu tries, %zu shortcuts, %zu waypoints, length %.4f -> %.4f\n",
                static_cast<unsigned long long>(smooth), applied, path.size(), raw_length,
                pcaprm::path_length(space, path));
        }
        const auto v = check_robot_path(task, path, opt.verification, strict);
        verified = v.valid;
        certified = v.certified;
        verify_queries = v.queries;
        verify_detail = v.detail;
        if (opt.verification == pcaprm::path_check::certified)
            std::printf("certified verification, every self pair: %s (%zu clearance bounds, %zu "
                        "configurations)%s%s\n",
                        v.certified ? "certified free" : "NOT CERTIFIED", v.queries,
                        v.configurations, v.detail.empty() ? "" : ": ", v.detail.c_str());
        else
            std::printf("sampled verification at %.6g rad, every self pair: %s (%zu checks)\n",
                        strict, v.valid ? "collision-free" : "FAILED", v.checks);
        // The viewer file's frames for this path, before any file is written (exit 2: nothing).
        if (!viewer_file.empty()) {
            try {
                check_view_frames(path, viewer_step, "--viewer-step");
            } catch (const std::exception& e) {
                std::cerr << "error: " << e.what() << "\n";
                return 2;
            }
        }
        if (v.valid && !out_file.empty()) {
            try {
                write_file_atomically(out_file, path_json(task, path, sampler_name, seed, v,
                                                          opt.verification, raw_length)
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
        view_run run{
            task.name, sampler_name, "robot-defaults", "all pairs", pcaprm::to_string(r.status),
            seed,      r.solved(),   verified};
        try {
            const auto view = robot_view_json(
                *task.robot, {task.robot->name(), "rad"},
                pcaprm::collision::checked_scene(*task.robot,
                                                 pcaprm::tasks::scene_primitives(task.obstacles)),
                run, task.init, task.goal, r.solved() ? path : path_type{}, &trace, viewer_step);
            write_file_atomically(viewer_file, view.dump() + "\n");
            std::printf("viewer file written to %s (%zu frames)\n", viewer_file.c_str(),
                        view["path"]["frames"].get<std::size_t>());
        } catch (const std::exception& e) {
            std::cerr << "error: " << e.what() << "\n";
            return 2;
        }
    }
    nlohmann::json j;
    j["task"] = task.name;
    j["robot"] = task.robot->name();
    j["sampler"] = sampler_name;
    j["regions"] = to_string(opt.region_kind);
    j["seed"] = seed;
    j["solved"] = r.solved();
    j["verified"] = verified;
    j["certified"] = certified;
    j["verification"] = pcaprm::to_string(opt.verification);
    j["verify_queries"] = verify_queries;
    if (!verify_detail.empty()) j["verify_detail"] = verify_detail;
    j["status"] = pcaprm::to_string(r.status);
    j["samples"] = r.samples;
    j["attempts"] = r.attempts;
    j["nodes"] = r.nodes;
    j["edges"] = r.edges;
    j["collision_checks"] = r.collision_checks;
    j["motion_checks"] = r.motion_checks;
    j["time_s"] = r.time_s;
    j["path_length"] = r.solved() ? pcaprm::path_length(space, path) : 0.0;
    j["path_length_raw"] = r.solved() ? raw_length : 0.0;
    j["path_waypoints"] = path.size();
    std::cout << j.dump() << std::endl;
    return r.solved() && verified ? 0 : 1;
}
