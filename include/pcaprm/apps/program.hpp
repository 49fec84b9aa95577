#pragma once
// The one planning program, for every robot package (apps/package.hpp): pcaprm_plan and the
// flagship demo tx90_sah_grasp are both
//
//   int main(int argc, char** argv) {
//       return pcaprm::apps::plan_program<PCAPRM_ROBOT_PACKAGES>(argc, argv, {...});
//   }
//
// and differ in their defaults only (tx90_sah_grasp plans --task t-object when given no scene).
// The scene file (--scene, or a shipped task --task) picks the package; everything else is the
// same for every robot:
//   * the settings: the package's profile, then the scene file's planner section, then --set
//     and the shortcut flags (every flag of every package's settings; a key that does not apply
//     to the scene's robot is refused by name);
//   * a colliding start or goal is named with what it collides with, outputs are checked against
//     every input (the scene, its meshes, the robot's files) before planning;
//   * the returned path is shortcut (--smooth, apps::default_smooth_tries), then checked on a
//     fresh FCL checker (certified, or sampled with verification=sampled): "verified" and
//     "certified" in the JSON line and the path file;
//   * the last line is one JSON object with the run's numbers.
// Exit code: 0 solved and verified, 1 not solved (or not verified), 2 bad arguments or input.
// --verify PATH_FILE only checks a path: exit 0 when certified, 1 when not.
// Needs CLI11 and nlohmann-json.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "pcaprm/apps/atomic_file.hpp"
#include "pcaprm/apps/cli.hpp"
#include "pcaprm/apps/grasp_cli.hpp"
#include "pcaprm/apps/package.hpp"
#include "pcaprm/apps/path_file.hpp"
#include "pcaprm/apps/scene_file.hpp"
#include "pcaprm/apps/settings.hpp"
#include "pcaprm/apps/task_files.hpp"
#include "pcaprm/apps/view_file.hpp"

namespace pcaprm::apps {

// What one program of the stack defaults to and says.
struct program_info {
    std::string description;
    std::string default_task; // planned without --scene or --task (empty: one is required)
};

namespace program_detail {

// The command line of the one program, parsed.
struct command_line {
    std::string task_name, scene_path, sampler_name = "pca", out_file, viewer_file, verify_file;
    std::uint64_t seed = 1;
    std::uint64_t smooth = default_smooth_tries;
    double viewer_step = default_view_step;
    std::vector<std::string> settings; // --set and the shortcut flags, in order
    program_flags flags;
    bool out = false, viewer_out = false; // given (even empty: refused by name)
};

// --set, --list-settings (every package's keys) and the shortcut flags of every package's
// settings, each flag once.
template <robot_package... Ps>
void add_settings(CLI::App& app, std::vector<std::string>& settings) {
    cli_detail::add_set_option(app, settings);
    app.add_flag_callback(
        "--list-settings",
        [] {
            ((std::fputs(("# robot package " + std::string(Ps::name) + "\n").c_str(), stdout),
              std::fputs(settings_listing<typename Ps::options>().c_str(), stdout)),
             ...);
            throw CLI::Success();
        },
        "Print every --set key of each robot package with its type, range, unit and shortcut, "
        "and exit");
    std::set<std::string> seen;
    const auto add = [&]<class Options>() {
        for_each_setting<Options>([&](const auto& e) {
            if (!e.info.flag.empty() && seen.insert(std::string(e.info.flag)).second)
                cli_detail::add_shortcut_flag(app, settings, e.info);
        });
    };
    (add.template operator()<typename Ps::options>(), ...);
}

[[nodiscard]] inline int fail(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
}

// Everything after the scene is read, for the package that reads it.
template <robot_package P>
int run(const command_line& cl, const scene_file& scene) {
    using configuration = typename P::configuration;
    using path_type = std::vector<configuration>;
    const auto kind = *sampler_kind_from_name(cl.sampler_name);
    const std::string where = cl.scene_path.empty() ? "task " + scene.task.name : cl.scene_path;
    problem<P> p;
    std::optional<typename P::checker> checker; // built once: the start/goal check, then planning
    try {
        p = P::load(scene, cl.flags, kind, cl.settings);
        std::cout << package_describe(p);
        for (const auto& w : package_warnings(p))
            std::cerr << "pcaprm: warning: " << w << "\n";
        checker.emplace(make_checker(p));
        if (!cl.verify_file.empty()) {
            if (cl.out || cl.viewer_out)
                throw error(errc::invalid_parameter,
                            "--verify: checks a path only; --out and --viewer-out are for "
                            "planning");
            const path_type path = P::read_path(cl.verify_file, p);
            const auto v = check_path(p, path);
            auto j = verify_report(cl.verify_file, path.size(), p.options.verification, v);
            j["task"] = p.task.name;
            if (!cl.scene_path.empty()) j["scene"] = cl.scene_path;
            std::cout << j.dump() << std::endl;
            return v.certified ? 0 : 1;
        }
        for (const auto& [what, q] :
             {std::pair{"init", p.task.init}, std::pair{"goal", p.task.goal}}) {
            if (checker->is_valid(q)) continue;
            const auto c = checker->closest(q);
            throw error(
                errc::invalid_parameter,
                where + ": /query/" + what + ": in collision: " + std::string(P::body_word) + " '" +
                    std::string(c.robot_shape) + "' with " +
                    (c.self ? std::string(P::body_word) + " '" : std::string("obstacle '")) +
                    std::string(c.other_shape) + "'");
        }
        // The viewer file's frames are bounded (max_view_frames): any path is at least as long
        // as the straight line, so a step that is too small for it is refused now.
        if (!cl.viewer_file.empty() && !viewable_package<P>)
            throw error(errc::invalid_parameter, "--viewer-out: the robot package " +
                                                     std::string(P::name) + " has no view file");
        if (!cl.viewer_file.empty())
            check_view_frames(std::vector{p.task.init, p.task.goal}, cl.viewer_step,
                              "--viewer-step", "even the straight line from init to goal");
        // Outputs: not empty, not one file twice, not an input (docs/errors.md, "Output files"):
        // the scene, every file its robot pulls in, its obstacles' meshes.
        std::vector<file_argument> outputs,
            inputs{{cl.scene_path.empty() ? "--task" : "--scene", scene.file}};
        if (cl.out) outputs.push_back({"--out", cl.out_file});
        if (cl.viewer_out) outputs.push_back({"--viewer-out", cl.viewer_file});
        for (auto& i : package_inputs(scene, p))
            inputs.push_back(std::move(i));
        for (const auto& o : p.task.obstacles)
            if (o.mesh) {
                const std::filesystem::path m(o.mesh->file);
                inputs.push_back(
                    {"--scene mesh",
                     (m.is_absolute() ? m : std::filesystem::path(scene.file).parent_path() / m)
                         .string()});
            }
        check_distinct_outputs(outputs, inputs);
        // A missing or unwritable folder is found now, not after planning.
        if (!cl.out_file.empty()) check_output_file(cl.out_file);
        if (!cl.viewer_file.empty()) check_output_file(cl.viewer_file);
    } catch (const std::exception& e) {
        return fail(e);
    }

    std::mt19937_64 rng(cl.seed);
    plan_result<configuration> r;
    typename P::trace trace; // recorded for --viewer-out only; it draws nothing
    try {
        r = plan(*checker, p, kind, rng, cl.viewer_file.empty() ? nullptr : &trace);
    } catch (const std::exception& e) {
        return fail(e);
    }
    run_info info{cl.sampler_name, cl.seed, false};
    std::printf("%s\n", P::run_line(p, info).c_str());
    std::printf("status: %s%s%s\n", to_string(r.status), r.message.empty() ? "" : ": ",
                r.message.c_str());
    std::printf("samples %zu checked / %zu attempts (free %zu), roadmap %zu nodes / %zu edges, "
                "|S| %zu, motion checks %zu, collision checks %zu, %.3f s\n",
                r.samples, r.attempts, r.free_samples, r.nodes, r.edges, r.pca_set_size,
                r.motion_checks, r.collision_checks, r.time_s);

    path_type path = r.path;
    const double raw_length = P::length(p, path);
    path_verification v;
    v.valid = false;
    if (r.solved()) {
        std::printf("path: %zu waypoints, length %.4f\n", path.size(), raw_length);
        if (cl.smooth > 0) {
            const std::size_t applied = shortcut(p, path, static_cast<std::size_t>(cl.smooth), rng);
            std::printf(
                "smoothing: %llu tries, %zu shortcuts, %zu waypoints, length %.4f -> %.4f\n",
                static_cast<unsigned long long>(cl.smooth), applied, path.size(), raw_length,
                P::length(p, path));
        }
        // The check of the returned path, whatever the profile and flags.
        v = check_path(p, path);
        const std::string words = P::check_words(p);
        if (p.options.verification == path_check::certified)
            std::printf("certified verification, %s: %s (%zu clearance bounds, %zu "
                        "configurations)%s%s\n",
                        words.c_str(),
                        v.certified ? "certified free"
                                    : "NOT CERTIFIED (solved, not verified; no --out file written)",
                        v.queries, v.configurations, v.detail.empty() ? "" : ": ",
                        v.detail.c_str());
        else if (v.valid)
            std::printf("sampled verification %s: collision-free (%zu checks)\n", words.c_str(),
                        v.checks);
        else
            std::printf("sampled verification %s: FAILED at %s %zu (solved, not verified; no "
                        "--out file written)\n",
                        words.c_str(), v.invalid_waypoint ? "waypoint" : "segment",
                        v.first_invalid);
        info.verified = v.valid;
        // The viewer file's frames for this path, before any file is written (exit 2: nothing).
        if (!cl.viewer_file.empty()) {
            try {
                check_view_frames(path, cl.viewer_step, "--viewer-step");
            } catch (const std::exception& e) {
                return fail(e);
            }
        }
        if (v.valid && !cl.out_file.empty()) {
            try {
                write_file_atomically(cl.out_file,
                                      P::path_file(p, path, info, v, raw_length).dump(1) + "\n");
            } catch (const std::exception& e) {
                return fail(e);
            }
            std::printf("path written to %s\n", cl.out_file.c_str());
        }
    }
    if constexpr (viewable_package<P>)
        if (!cl.viewer_file.empty()) {
            std::size_t frames = 0;
            try {
                const auto view =
                    P::view(p, info, r, r.solved() ? path : path_type{}, &trace, cl.viewer_step);
                frames = view["path"]["frames"].template get<std::size_t>();
                write_file_atomically(cl.viewer_file, view.dump() + "\n");
            } catch (const std::exception& e) {
                return fail(e);
            }
            std::printf("viewer file written to %s (%zu frames)\n", cl.viewer_file.c_str(), frames);
        }

    const bool verified = r.solved() && v.valid;
    nlohmann::json j;
    j["task"] = p.task.name;
    j["robot"] = package_robot_name(p);
    j["sampler"] = cl.sampler_name;
    j["profile"] = p.profile;
    j["seed"] = cl.seed;
    j["solved"] = r.solved();
    j["verified"] = verified; // the check of the returned path
    j["certified"] = r.solved() && v.certified;
    j["verification"] = to_string(p.options.verification);
    j["verify_queries"] = r.solved() ? v.queries : 0;
    if (r.solved() && !v.detail.empty()) j["verify_detail"] = v.detail;
    j["status"] = to_string(r.status);
    j["samples"] = r.samples;   // configurations checked by the samplers (the caption)
    j["attempts"] = r.attempts; // sampler attempts (the authors' count)
    j["free_samples"] = r.free_samples;
    j["nodes"] = r.nodes;
    j["edges"] = r.edges;
    j["collision_checks"] = r.collision_checks;
    j["motion_checks"] = r.motion_checks;
    j["time_s"] = r.time_s;
    j["path_length"] = r.solved() ? P::length(p, path) : 0.0; // after --smooth
    j["path_length_raw"] = r.solved() ? raw_length : 0.0;     // before it
    j["path_waypoints"] = path.size();
    package_json_fields(p, j);
    std::cout << j.dump() << std::endl;
    return verified ? 0 : 1;
}

} // namespace program_detail

// The program: parses the command line, reads the scene (--scene FILE, or --task NAME: a shipped
// task, data/tasks/NAME.json), and plans it with the first of Ps that reads it.
template <robot_package... Ps>
int plan_program(int argc, char** argv, const program_info& info) {
    program_detail::command_line cl;
    CLI::App app{info.description};
    const auto names = [](const auto& list) {
        return std::vector<std::string>(std::begin(list), std::end(list));
    };
    auto* task_option = app.add_option(
        "--task", cl.task_name,
        "A shipped task: data/tasks/NAME.json (t-object, yellow-can, ...)" +
            (info.default_task.empty() ? std::string() : " [default: " + info.default_task + "]"));
    app.add_option("--scene", cl.scene_path,
                   "The scene and query file (docs/scene-format.md): a TX90 + SAH or a URDF "
                   "robot; its planner section applies before the flags")
        ->excludes(task_option);
    app.add_option("--sampler", cl.sampler_name, "Strategy in the V_S slot")
        ->check(CLI::IsMember(names(sampler_kind_names)))
        ->capture_default_str();
    std::string profile, level;
    auto* profile_option = app.add_option(
        "--profile", profile,
        "Parameter profile: the TX90 + SAH's strict (default: ours, best measured), paper (the "
        "text's values), kautham-2013 (the authors' files and local planner); a URDF robot's "
        "defaults; flags override it");
    auto* level_option = app.add_option("--self-collision", level,
                                        "TX90 + SAH: self-collision pairs tested while planning "
                                        "(full, arm_only, none) [default: full]");
    app.add_option("--seed", cl.seed, "Seed of the std::mt19937_64 used for every draw")
        ->check(count_in(0))
        ->capture_default_str();
    program_detail::add_settings<Ps...>(app, cl.settings);
    app.add_option("--smooth", cl.smooth,
                   "Random shortcutting tries of the returned path (0: none)")
        ->check(count_in(0, max_smooth_tries))
        ->capture_default_str();
    auto* out_option =
        app.add_option("--out", cl.out_file,
                       "Write the path (configurations, tip or flange poses) as JSON, if "
                       "verified");
    app.add_option("--verify", cl.verify_file,
                   "Only check this path file (ours, or one configuration per line) in the "
                   "scene: exit 0 when certified, 1 when not");
    auto* viewer_option = app.add_option(
        "--viewer-out", cl.viewer_file,
        "Write the browser viewer's file (viewer/, docs/viewer.md): world poses of every shape "
        "along the path, the roadmap, V_S; also when not solved");
    app.add_option("--viewer-step", cl.viewer_step,
                   "Configuration-space distance between the viewer file's frames (control "
                   "units for the TX90 + SAH, rad for a URDF robot)")
        ->check(positive_number())
        ->capture_default_str();
    scene_file scene;
    try {
        app.parse(argc, argv);
        if (profile_option->count() > 0) cl.flags.profile = profile;
        if (level_option->count() > 0) cl.flags.self_collision = level;
        cl.out = out_option->count() > 0;
        cl.viewer_out = viewer_option->count() > 0;
        if (cl.scene_path.empty() && cl.task_name.empty()) {
            if (info.default_task.empty()) throw CLI::RequiredError("--scene or --task");
            cl.task_name = info.default_task;
        }
        scene = cl.scene_path.empty() ? load_task_scene(cl.task_name)
                                      : load_scene(cl.scene_path, package_models<Ps...>());
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::Success&) { // --list-settings
        return 0;
    } catch (const CLI::ParseError& e) {
        (void)app.exit(e);
        return 2;
    } catch (const std::exception& e) {
        return program_detail::fail(e);
    }
    try {
        return with_package<Ps...>(scene,
                                   [&]<class P>() { return program_detail::run<P>(cl, scene); });
    } catch (const std::exception& e) { // no package reads the scene
        return program_detail::fail(e);
    }
}

} // namespace pcaprm::apps

// The program over the shipped packages and its run for each of them. EXTERN: `extern template`
// (declarations) or `template` (the definitions): with PCAPRM_SEPARATE_COMPILATION they are
// compiled once (CMakeLists.txt's instance units, pcaprm_apps_compiled_urdf), pcaprm_plan and
// tx90_sah_grasp compile their main only, and a program with a third package (tests/robot3)
// compiles only that package's run.
#define PCAPRM_PROGRAM_INSTANCE(EXTERN)                                                            \
    EXTERN int ::pcaprm::apps::plan_program<PCAPRM_ROBOT_PACKAGES>(                                \
        int, char**, const ::pcaprm::apps::program_info&);                                         \
    EXTERN int ::pcaprm::apps::program_detail::run<::pcaprm::apps::urdf_package>(                  \
        const ::pcaprm::apps::program_detail::command_line&, const ::pcaprm::apps::scene_file&);   \
    EXTERN int ::pcaprm::apps::program_detail::run<::pcaprm::apps::tx90_sah_package>(              \
        const ::pcaprm::apps::program_detail::command_line&, const ::pcaprm::apps::scene_file&);
#ifdef PCAPRM_SEPARATE_COMPILATION
#include "pcaprm/apps/packages.hpp"
PCAPRM_PROGRAM_INSTANCE(extern template)
#endif
