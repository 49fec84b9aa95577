#pragma once
// The TX90 + SAH package (apps/package.hpp): the flagship's robot as the one planning stack sees
// it. A scene file with "robot": {"model": "tx90-sah", ...} or a shipped task of data/tasks is
// its; its profiles are strict, paper and kautham-2013 (apps/grasp_profiles.hpp), its
// configuration the 11 controls in [0, 1] (robots/tx90_sah), its checker the FCL scene of
// apps/tx90_sah_checker.hpp at the self-collision level of --self-collision (default full).
// The pieces it is made of are apps/grasp.hpp's (plan_grasp, check_path, shortcut) and the view
// file of apps/view_file.hpp.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "pcaprm/apps/grasp.hpp"
#include "pcaprm/apps/grasp_profiles.hpp"
#include "pcaprm/apps/package.hpp"
#include "pcaprm/apps/packages/tx90_sah/settings.hpp"
#include "pcaprm/apps/path_file.hpp"
#include "pcaprm/apps/scene_file.hpp"
#include "pcaprm/apps/view_file.hpp"

namespace pcaprm::apps {

struct tx90_sah_package {
    using task = tasks::task;
    using options = grasp_options;
    using configuration = tx90_sah::configuration;
    using checker = tx90_sah_checker;
    using trace = grasp_trace;
    using problem_type = problem<tx90_sah_package>;

    static constexpr std::string_view name = "tx90-sah";
    static constexpr std::string_view model = "tx90-sah"; // "robot": {"model": "tx90-sah", ...}
    static constexpr std::string_view body_word = "robot shape";

    [[nodiscard]] static bool reads(const scene_file& s) { return !s.urdf && s.model == model; }

    // The profile (--profile, else the file's planner.profile, else strict), the file's rows for
    // it, its planner.settings, then `settings` (--set and the shortcut flags), validated.
    [[nodiscard]] static problem_type load(const scene_file& s, const program_flags& f,
                                           sampler_kind k,
                                           const std::vector<std::string>& settings) {
        problem_type p;
        p.profile = f.profile ? *f.profile : s.profile ? *s.profile : std::string("strict");
        const auto profile = grasp_profile_from_name(p.profile);
        if (!profile) {
            std::string known;
            for (const auto n : grasp_profile_names)
                known += (known.empty() ? "" : ", ") + std::string(n);
            throw error(errc::invalid_parameter, "--profile: '" + p.profile +
                                                     "' is not a profile of the TX90 + SAH (" +
                                                     known + ")");
        }
        p.options = options_with_settings(*profile, s, k, settings);
        p.task = s.task;
        p.options.level = self_collision::full;
        if (f.self_collision) {
            const auto level = self_collision_from_name(*f.self_collision);
            if (!level)
                throw error(errc::invalid_parameter, "--self-collision: '" + *f.self_collision +
                                                         "' is not one of full, arm_only, none");
            p.options.level = *level;
        }
        return p;
    }

    [[nodiscard]] static checker make_checker(const problem_type& p) {
        return make_tx90_sah_checker(p.task, p.options.level, p.options.narrow);
    }

    template <class Checker, random_engine Rng>
    [[nodiscard]] static plan_result<configuration>
    plan(Checker& c, const problem_type& p, sampler_kind k, Rng& rng, trace* t = nullptr) {
        return plan_grasp(c, p.task, k, rng, p.options, t);
    }

    // Full self-collision, whatever the planner checked; sampled at
    // strict_verification_resolution control units with verification=sampled.
    [[nodiscard]] static path_verification check(const problem_type& p,
                                                 const std::vector<configuration>& path) {
        return apps::check_path(p.task, self_collision::full, path, p.options.verification);
    }

    // Shortcuts are checked in control space, at the planning step or 0.005, the finer.
    template <random_engine Rng>
    static std::size_t shortcut(const problem_type& p, std::vector<configuration>& path,
                                std::size_t tries, Rng& rng) {
        const double step = p.options.metric == edge_metric::controls
                                ? std::min(p.options.prm.resolution, 0.005)
                                : 0.005;
        return apps::shortcut(path, p.task, p.options.level, step, tries, rng);
    }

    [[nodiscard]] static double length(const problem_type&,
                                       const std::vector<configuration>& path) {
        return path_length(path);
    }

    [[nodiscard]] static std::string robot_name(const problem_type&) { return std::string(name); }
    [[nodiscard]] static std::string describe(const problem_type&) { return {}; }
    [[nodiscard]] static std::vector<std::string> warnings(const problem_type&) { return {}; }

    [[nodiscard]] static std::string run_line(const problem_type& p, const run_info& run) {
        return "task " + p.task.name + ", sampler " + run.sampler + ", profile " + p.profile +
               ", seed " + std::to_string(run.seed) + ", self-collision " +
               to_string(p.options.level);
    }

    static void json_fields(const problem_type& p, nlohmann::json& j) {
        j["self_collision"] = to_string(p.options.level);
    }

    // How check() checks, for the programs' lines.
    [[nodiscard]] static std::string check_words(const problem_type& p) {
        if (p.options.verification == path_check::certified) return "full self-collision";
        char buf[64];
        std::snprintf(buf, sizeof buf, "at %.6g control units", strict_verification_resolution);
        return std::string(buf) + ", full self-collision";
    }

    // A path file of ours ("controls") or 11 controls per line, each in [0, 1].
    [[nodiscard]] static std::vector<configuration> read_path(const std::string& file,
                                                              const problem_type&) {
        const auto rows = read_path_file(file, tx90_sah::dimension, "controls");
        std::vector<configuration> path;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            if (!((rows[i].array() >= 0.0).all() && (rows[i].array() <= 1.0).all()))
                throw error(errc::invalid_parameter, file + ": waypoint " + std::to_string(i) +
                                                         ": controls must be in [0, 1]");
            path.push_back(rows[i]);
        }
        return path;
    }

    // Nothing but the scene file and its obstacles' meshes (the program adds those).
    [[nodiscard]] static std::vector<file_argument> inputs(const scene_file&, const problem_type&) {
        return {};
    }

    // The path file: controls, joints in degrees, the flange pose and IK branch of every
    // waypoint, and the scene.
    [[nodiscard]] static nlohmann::json path_file(const problem_type& p,
                                                  const std::vector<configuration>& path,
                                                  const run_info& run, const path_verification& v,
                                                  double raw_length) {
        constexpr double rad2deg = 180.0 / 3.14159265358979323846;
        const auto vec = [](const auto& x, double scale = 1.0) {
            nlohmann::json a = nlohmann::json::array();
            for (Eigen::Index i = 0; i < x.size(); ++i)
                a.push_back(x(i) * scale);
            return a;
        };
        const auto& t = p.task;
        const tx90_sah robot = make_tx90_sah(t);
        nlohmann::json j;
        j["task"] = std::string(t.name);
        j["certified"] = v.certified; // every segment proved free (collision/certified_motion.hpp)
        j["verification"] = pcaprm::to_string(p.options.verification);
        j["sampler"] = run.sampler;
        j["seed"] = run.seed;
        j["self_collision"] = to_string(p.options.level);
        j["path_length"] = path_length(path); // control space, after --smooth
        j["path_length_raw"] = raw_length;    // the planner's path, before it
        j["units"] = {
            {"controls", "[0,1]"}, {"joints", "deg"}, {"flange", "m"}, {"scene", "m, rad"}};
        j["base"] = {{"position", vec(t.base.position)}, {"yaw", t.base.yaw}};
        nlohmann::json obs = nlohmann::json::array();
        for (const auto& o : t.obstacles)
            obs.push_back({{"name", o.name},
                           {"kind", tasks::to_string(o.kind)},
                           {"dims", vec(o.dims)},
                           {"centre", vec(o.centre)},
                           {"axis", vec(o.axis)},
                           {"angle", o.angle}});
        j["scene"] = {{"obstacles", obs}};
        nlohmann::json wps = nlohmann::json::array();
        for (const auto& c : path) {
            nlohmann::json joints = vec(tx90_sah::arm_joints(c), rad2deg);
            for (const auto& x : vec(tx90_sah::hand_joints(c), rad2deg))
                joints.push_back(x);
            // The flange pose: what a scene file's "wrist" goal takes (docs/scene-format.md).
            const Eigen::Quaterniond q(robot.flange_pose(c).linear());
            wps.push_back({{"controls", vec(c)},
                           {"joints_deg", joints},
                           {"flange_position", vec(robot.flange_position(c))},
                           {"flange_quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}},
                           {"branch", robot.branch_of(c).index()}});
        }
        j["path"] = wps;
        return j;
    }

    [[nodiscard]] static nlohmann::json view(const problem_type& p, const run_info& run,
                                             const plan_result<configuration>& r,
                                             const std::vector<configuration>& path, const trace* t,
                                             double step) {
        const view_run vr{p.task.name,
                          run.sampler,
                          p.profile,
                          to_string(p.options.level),
                          pcaprm::to_string(r.status),
                          run.seed,
                          r.solved(),
                          run.verified};
        return view_json(p.task, vr, path, t, step);
    }
};

} // namespace pcaprm::apps
