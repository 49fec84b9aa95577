#pragma once
// The URDF package (apps/package.hpp): any robot of a URDF (+ SRDF) file as the one planning
// stack sees it. A scene file with "robot": {"urdf": ...} is its (apps/robot_scene.hpp loads
// the robot and resolves the query); its one profile is "defaults" (robot_plan_options, the
// region space's defaults); its configuration the group's joint values (rad, m for prismatic
// joints), its checker the FCL checker of every self pair but the scene's allowed ones. The
// pieces it is made of are apps/robot_planning.hpp's (plan_robot, check_robot_path,
// shortcut_robot_path) and the view file of apps/view_file.hpp.
#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "pcaprm/apps/package.hpp"
#include "pcaprm/apps/packages/urdf/settings.hpp"
#include "pcaprm/apps/path_file.hpp"
#include "pcaprm/apps/robot_planning.hpp"
#include "pcaprm/apps/robot_scene.hpp"
#include "pcaprm/apps/scene_file.hpp"
#include "pcaprm/apps/settings.hpp"
#include "pcaprm/apps/view_file.hpp"

namespace pcaprm::apps {

struct urdf_package {
    using task = robot_task;
    using options = robot_plan_options;
    using configuration = Eigen::VectorXd;
    using checker = robot_checker;
    using trace = robot_trace;
    using problem_type = problem<urdf_package>;

    static constexpr std::string_view name = "urdf";
    static constexpr std::string_view body_word = "robot body";
    static constexpr std::string_view profile_name = "defaults";

    [[nodiscard]] static bool reads(const scene_file& s) { return s.urdf.has_value(); }

    // The robot loaded and the query resolved (load_robot_task), the settings merged
    // (options_for).
    [[nodiscard]] static problem_type load(const scene_file& s, const program_flags& f,
                                           sampler_kind, const std::vector<std::string>& settings) {
        if (f.profile && *f.profile != profile_name)
            throw error(errc::invalid_parameter,
                        "--profile: '" + *f.profile +
                            "' is not a profile of a URDF robot (defaults; the TX90 + SAH's "
                            "profiles are its own)");
        if (f.self_collision)
            throw error(errc::invalid_parameter,
                        "--self-collision: a TX90 + SAH flag; a URDF robot checks every self pair "
                        "but its SRDF's and the scene's allowed ones");
        problem_type p;
        p.profile = std::string(profile_name);
        p.task = load_robot_task(s);
        p.options = options_for(s, settings);
        return p;
    }

    // The one merge of a URDF robot's settings: the region space's defaults (the scene's and
    // `settings`' `regions` first, since the defaults depend on it:
    // robot_plan_options::default_prm), then the scene's planner.settings, then `settings`;
    // validated (validate_options).
    [[nodiscard]] static options options_for(const scene_file& s,
                                             const std::vector<std::string>& settings) {
        std::vector<std::string> all = s.settings;
        all.insert(all.end(), settings.begin(), settings.end());
        robot_plan_options scratch;
        for (const auto& row : all)
            apply_setting(row, scratch);
        options o = default_robot_options(scratch.region_kind);
        for (const auto& row : all)
            apply_setting(row, o);
        validate_options(o);
        return o;
    }

    [[nodiscard]] static checker make_checker(const problem_type& p) {
        return make_robot_task_checker(p.task, p.options.narrow);
    }

    template <class Checker, random_engine Rng>
    [[nodiscard]] static plan_result<configuration>
    plan(Checker& c, const problem_type& p, sampler_kind k, Rng& rng, trace* t = nullptr) {
        return plan_robot(c, p.task, k, rng, p.options, t);
    }

    // The strict resolution: a tenth of the planning resolution, and never coarser than
    // 0.001 rad (a tenth of the default 0.01), whatever --set resolution says.
    [[nodiscard]] static double strict_resolution(const problem_type& p) {
        return std::min(p.options.prm.resolution,
                        robot_plan_options::default_prm(region_space::joint).resolution) /
               10.0;
    }

    [[nodiscard]] static path_verification check(const problem_type& p,
                                                 const std::vector<configuration>& path) {
        return check_robot_path(p.task, path, p.options.verification, strict_resolution(p));
    }

    template <random_engine Rng>
    static std::size_t shortcut(const problem_type& p, std::vector<configuration>& path,
                                std::size_t tries, Rng& rng) {
        return shortcut_robot_path(p.task, path, p.options.prm.resolution, tries, rng);
    }

    [[nodiscard]] static double length(const problem_type& p,
                                       const std::vector<configuration>& path) {
        return pcaprm::path_length(robot_space(*p.task.robot), path);
    }

    [[nodiscard]] static std::string robot_name(const problem_type& p) {
        return p.task.robot->name();
    }

    // The robot, its bodies and pairs, and what the scene allows, before planning.
    [[nodiscard]] static std::string describe(const problem_type& p) {
        const auto& t = p.task;
        std::string out = "robot " + t.robot->name() + ": " + std::to_string(t.robot->dimension()) +
                          " joints, tip " + t.robot->tip_name() + ", " +
                          std::to_string(t.robot->collision_bodies().size()) +
                          " collision bodies, " +
                          std::to_string(t.robot->self_collision_pairs().size()) + " self pairs";
        if (!t.allowed_self_pairs.empty() || !t.allowed_obstacles.empty())
            out += " (the scene allows " + std::to_string(t.allowed_self_pairs.size()) +
                   " link pairs, " + std::to_string(t.allowed_obstacles.size()) +
                   " link-obstacle pairs)";
        out += "\n";
        if (!t.robot->self_collision_notes().empty()) out += t.robot->self_collision_notes() + "\n";
        return out;
    }

    // MoveIt's conventions (apps/robot_scene.hpp): skipped SRDF entries, clamped values.
    [[nodiscard]] static std::vector<std::string> warnings(const problem_type& p) {
        return p.task.warnings;
    }

    [[nodiscard]] static std::string run_line(const problem_type& p, const run_info& run) {
        return "scene " + p.task.name + ", robot " + p.task.robot->name() + ", sampler " +
               run.sampler + ", regions " + to_string(p.options.region_kind) + ", seed " +
               std::to_string(run.seed);
    }

    static void json_fields(const problem_type& p, nlohmann::json& j) {
        j["regions"] = to_string(p.options.region_kind);
    }

    [[nodiscard]] static std::string check_words(const problem_type& p) {
        if (p.options.verification == path_check::certified) return "every self pair";
        char buf[64];
        std::snprintf(buf, sizeof buf, "at %.6g rad", strict_resolution(p));
        return std::string(buf) + ", every self pair";
    }

    // A path file of ours ("positions") or one configuration per line, within the limits.
    [[nodiscard]] static std::vector<configuration> read_path(const std::string& file,
                                                              const problem_type& p) {
        const auto& r = *p.task.robot;
        auto path = read_path_file(file, r.dimension(), "positions");
        for (std::size_t i = 0; i < path.size(); ++i)
            for (Eigen::Index k = 0; k < path[i].size(); ++k)
                if (!(path[i][k] >= r.lower()[k] && path[i][k] <= r.upper()[k]))
                    throw error(errc::invalid_parameter,
                                file + ": waypoint " + std::to_string(i) + ": joint '" +
                                    r.coordinate_names()[static_cast<std::size_t>(k)] +
                                    "' = " + std::to_string(path[i][k]) +
                                    " is outside its limits [" + std::to_string(r.lower()[k]) +
                                    ", " + std::to_string(r.upper()[k]) + "]");
        return path;
    }

    // The URDF, the SRDF, the robot's meshes (as the URDF resolved them) and its package
    // folders.
    [[nodiscard]] static std::vector<file_argument> inputs(const scene_file& s,
                                                           const problem_type& p) {
        std::vector<file_argument> in{{"--scene /robot/urdf", s.urdf->urdf.string()}};
        if (s.urdf->srdf) in.push_back({"--scene /robot/srdf", s.urdf->srdf->string()});
        for (const auto& m : p.task.robot->mesh_files())
            in.push_back({"--scene /robot mesh", m.string()});
        for (const auto& f : s.urdf->package_path)
            in.push_back({"--scene /robot/package_path", f.string()});
        return in;
    }

    // The path file: joint values and the tip pose of every waypoint.
    [[nodiscard]] static nlohmann::json path_file(const problem_type& p,
                                                  const std::vector<configuration>& path,
                                                  const run_info& run, const path_verification& v,
                                                  double raw_length) {
        const auto& t = p.task;
        const auto numbers = [](const Eigen::VectorXd& x) {
            nlohmann::json a = nlohmann::json::array();
            for (Eigen::Index i = 0; i < x.size(); ++i)
                a.push_back(x[i]);
            return a;
        };
        nlohmann::json j;
        j["task"] = t.name;
        j["path_length"] = length(p, path); // after --smooth
        j["path_length_raw"] = raw_length;  // the planner's path, before --smooth
        j["certified"] = v.certified;       // every segment proved free
        j["verification"] = pcaprm::to_string(p.options.verification);
        j["robot"] = t.robot->name();
        j["sampler"] = run.sampler;
        j["seed"] = run.seed;
        j["joints"] = t.robot->coordinate_names();
        j["tip"] = t.robot->tip_name();
        j["units"] = {{"positions", "rad (m for prismatic joints)"}, {"tip", "m"}};
        nlohmann::json wps = nlohmann::json::array();
        for (const auto& c : path) {
            const Eigen::Isometry3d tip = t.robot->tip_pose(c);
            const Eigen::Quaterniond q(tip.linear());
            const Eigen::Vector3d x = tip.translation();
            wps.push_back({{"positions", numbers(c)},
                           {"tip_position", {x.x(), x.y(), x.z()}},
                           {"tip_quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}});
        }
        j["path"] = wps;
        return j;
    }

    [[nodiscard]] static nlohmann::json view(const problem_type& p, const run_info& run,
                                             const plan_result<configuration>& r,
                                             const std::vector<configuration>& path, const trace* t,
                                             double step) {
        const auto& task = p.task;
        const view_run vr{
            task.name, run.sampler, "robot-defaults", "all pairs", pcaprm::to_string(r.status),
            run.seed,  r.solved(),  run.verified};
        return robot_view_json(
            *task.robot, {task.robot->name(), "rad"},
            collision::checked_scene(*task.robot, tasks::scene_primitives(task.obstacles)), vr,
            task.init, task.goal, path, t, step);
    }
};

} // namespace pcaprm::apps
