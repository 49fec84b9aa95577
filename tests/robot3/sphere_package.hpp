#pragma once
// Robot #3, a test of the recipe in docs/robots.md ("A third robot"): a sphere of radius r
// moving in a box, as one robot package (apps/package.hpp) with nothing but this header. Its
// scene files say
//
//   "robot": {"model": "sphere", "radius": 0.05, "bounds": [[0, 0, 0], [1, 1, 1]]},
//   "query": {"init": {"position": [x, y, z]}, "goal": {"position": [x, y, z]}}
//
// and the obstacles of any scene file (boxes, cylinders, spheres; a mesh is refused). The
// checker is the exact analytic narrow phase (geometry/narrow_phase.hpp: a sphere against a box,
// cylinder or sphere decides every pair); a path is checked by sampling at a tenth of the
// planning resolution (the sphere has no motion bound, so nothing here is called certified).
// It has no view file, so --viewer-out is refused by name.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <pcaprm/apps/package.hpp>
#include <pcaprm/apps/path_file.hpp>
#include <pcaprm/apps/settings.hpp>
#include <pcaprm/geometry/narrow_phase.hpp>
#include <pcaprm/planner/path_tools.hpp>
#include <pcaprm/planner/region_family.hpp>
#include <pcaprm/space/box_space.hpp>
#include <pcaprm/tasks/task.hpp>

namespace robot3 {

namespace apps = pcaprm::apps;
using vector3 = Eigen::Vector3d;

struct sphere_task {
    std::string name;
    double radius = 0.0;
    vector3 lower, upper, init, goal;
    std::vector<pcaprm::tasks::obstacle> obstacles;
    std::vector<pcaprm::geometry::primitive> scene; // the obstacles as placed shapes
};

// The settings the registry knows for it: the region PRM's, the strategies', `verification`.
struct sphere_options {
    pcaprm::region_prm_parameters prm;
    double half_width_sigmas = 3.0;
    double min_half_width = 1e-3;
    std::size_t pca_window = 0;
    pcaprm::baseline_region baseline = pcaprm::baseline_region::component_ball;
    int bridge_points = 1;
    pcaprm::path_check verification = pcaprm::path_check::sampled;
};

// The exact test of the sphere against each obstacle.
class sphere_checker {
public:
    explicit sphere_checker(const sphere_task& t) : t_(&t) {}
    [[nodiscard]] bool is_valid(const vector3& q) const { return colliding(q) < 0; }
    struct contact {
        std::string_view robot_shape, other_shape;
        bool self = false;
    };
    [[nodiscard]] contact closest(const vector3& q) const {
        const int i = colliding(q);
        return {"sphere", i < 0 ? std::string_view() : std::string_view(t_->scene[i].name)};
    }

private:
    [[nodiscard]] int colliding(const vector3& q) const {
        namespace narrow = pcaprm::geometry::narrow;
        const vector3 size(t_->radius, 0.0, 0.0);
        Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
        at.translation() = q;
        const narrow::solid robot{pcaprm::geometry::shape_kind::sphere, size, at};
        for (std::size_t i = 0; i < t_->scene.size(); ++i) {
            const auto& o = t_->scene[i];
            if (narrow::intersect(robot, {o.kind, o.size, o.pose}) != narrow::verdict::apart)
                return static_cast<int>(i);
        }
        return -1;
    }
    const sphere_task* t_;
};

struct sphere_package {
    using task = sphere_task;
    using options = sphere_options;
    using configuration = vector3;
    using checker = sphere_checker;
    using trace = apps::plan_trace<3>;
    using problem_type = apps::problem<sphere_package>;

    static constexpr std::string_view name = "sphere";
    static constexpr std::string_view model = "sphere";
    static constexpr std::string_view body_word = "robot";

    [[nodiscard]] static bool reads(const apps::scene_file& s) { return s.model == model; }

    [[nodiscard]] static problem_type load(const apps::scene_file& s, const apps::program_flags& f,
                                           apps::sampler_kind,
                                           const std::vector<std::string>& settings) {
        using pcaprm::errc;
        using pcaprm::error;
        const auto fail = [&](const std::string& at, const std::string& what) {
            return error(errc::invalid_parameter, s.file + ": " + at + ": " + what);
        };
        if (f.profile || f.self_collision)
            throw error(errc::invalid_parameter,
                        "--profile and --self-collision: the sphere has neither");
        const auto point = [&](const nlohmann::json& j, const std::string& at) {
            if (!j.is_array() || j.size() != 3) throw fail(at, "expected [x, y, z]");
            vector3 v;
            for (int i = 0; i < 3; ++i) {
                if (!j[static_cast<std::size_t>(i)].is_number() ||
                    !std::isfinite(j[static_cast<std::size_t>(i)].get<double>()))
                    throw fail(at + "/" + std::to_string(i), "must be a finite number");
                v[i] = j[static_cast<std::size_t>(i)].get<double>();
            }
            return v;
        };
        problem_type p;
        p.profile = "defaults";
        auto& t = p.task;
        t.name = s.task.name;
        const auto& r = s.robot;
        for (const auto& [key, value] : r.items())
            if (key != "model" && key != "radius" && key != "bounds")
                throw fail("/robot/" + key, "unknown field (model, radius, bounds)");
        if (!r.contains("radius") || !r["radius"].is_number() ||
            !(r["radius"].get<double>() > 0.0) || !std::isfinite(r["radius"].get<double>()))
            throw fail("/robot/radius", "must be a finite number > 0");
        t.radius = r["radius"].get<double>();
        if (!r.contains("bounds") || !r["bounds"].is_array() || r["bounds"].size() != 2)
            throw fail("/robot/bounds", "expected [[lower x, y, z], [upper x, y, z]]");
        t.lower = point(r["bounds"][0], "/robot/bounds/0");
        t.upper = point(r["bounds"][1], "/robot/bounds/1");
        if (!(t.lower.array() < t.upper.array()).all())
            throw fail("/robot/bounds", "every lower bound must be below its upper bound");
        for (const char* end : {"init", "goal"}) {
            const auto& q = s.query[end];
            const std::string at = std::string("/query/") + end;
            if (!q.is_object() || q.size() != 1 || !q.contains("position"))
                throw fail(at, "expected {\"position\": [x, y, z]}");
            const vector3 v = point(q["position"], at + "/position");
            if (!((v.array() >= t.lower.array()).all() && (v.array() <= t.upper.array()).all()))
                throw fail(at + "/position", "outside the robot's bounds");
            (std::string_view(end) == "init" ? t.init : t.goal) = v;
        }
        t.obstacles = s.task.obstacles;
        for (const auto& o : t.obstacles)
            if (o.mesh) throw fail("/obstacles", "the sphere robot takes no mesh obstacle");
        t.scene = pcaprm::tasks::scene_primitives(t.obstacles);
        // The one merge: defaults, the file's settings, then the command line's.
        for (const auto& row : s.settings)
            apps::apply_setting(row, p.options);
        for (const auto& row : settings)
            apps::apply_setting(row, p.options);
        apps::validate_options(p.options);
        return p;
    }

    [[nodiscard]] static pcaprm::box_space<3> space(const problem_type& p) {
        return pcaprm::box_space<3>(p.task.lower, p.task.upper);
    }

    [[nodiscard]] static checker make_checker(const problem_type& p) { return checker(p.task); }

    template <class Checker, pcaprm::random_engine Rng>
    [[nodiscard]] static pcaprm::plan_result<configuration>
    plan(Checker& c, const problem_type& p, apps::sampler_kind k, Rng& rng, trace* t = nullptr) {
        const auto& o = p.options;
        const apps::strategy_options<3> s{
            o.half_width_sigmas,     o.min_half_width,        o.pca_window,   o.baseline,
            vector3::Constant(0.05), vector3::Constant(0.05), o.bridge_points};
        const pcaprm::ball_regions<vector3> regions;
        return apps::plan_query(space(p), c, regions, p.task.init, p.task.goal, k, rng, o.prm, s,
                                pcaprm::space_distance{}, t);
    }

    [[nodiscard]] static double strict_resolution(const problem_type& p) {
        return p.options.prm.resolution / 10.0;
    }

    [[nodiscard]] static pcaprm::path_verification check(const problem_type& p,
                                                         const std::vector<configuration>& path) {
        checker c(p.task);
        return pcaprm::verify_path(space(p), c, path, strict_resolution(p));
    }

    template <pcaprm::random_engine Rng>
    static std::size_t shortcut(const problem_type& p, std::vector<configuration>& path,
                                std::size_t tries, Rng& rng) {
        checker c(p.task);
        return pcaprm::shortcut_path(space(p), c, path, p.options.prm.resolution, tries, rng);
    }

    [[nodiscard]] static double length(const problem_type& p,
                                       const std::vector<configuration>& path) {
        return pcaprm::path_length(space(p), path);
    }

    [[nodiscard]] static std::string run_line(const problem_type& p, const apps::run_info& run) {
        return "scene " + p.task.name + ", sphere of radius " + std::to_string(p.task.radius) +
               " m, sampler " + run.sampler + ", seed " + std::to_string(run.seed);
    }

    [[nodiscard]] static std::string check_words(const problem_type& p) {
        return "at " + std::to_string(strict_resolution(p)) + " m, every obstacle";
    }

    [[nodiscard]] static std::vector<configuration> read_path(const std::string& file,
                                                              const problem_type& p) {
        std::vector<configuration> out;
        for (const auto& row : apps::read_path_file(file, 3, "position")) {
            if (!((row.array() >= p.task.lower.array()).all() &&
                  (row.array() <= p.task.upper.array()).all()))
                throw pcaprm::error(pcaprm::errc::invalid_parameter,
                                    file + ": waypoint " + std::to_string(out.size()) +
                                        ": outside the robot's bounds");
            out.push_back(row);
        }
        return out;
    }

    [[nodiscard]] static nlohmann::json
    path_file(const problem_type& p, const std::vector<configuration>& path,
              const apps::run_info& run, const pcaprm::path_verification& v, double raw_length) {
        nlohmann::json j;
        j["task"] = p.task.name;
        j["robot"] = name;
        j["sampler"] = run.sampler;
        j["seed"] = run.seed;
        j["certified"] = v.certified;
        j["path_length"] = length(p, path);
        j["path_length_raw"] = raw_length;
        nlohmann::json wps = nlohmann::json::array();
        for (const auto& c : path)
            wps.push_back({{"position", {c.x(), c.y(), c.z()}}});
        j["path"] = wps;
        return j;
    }
};

static_assert(apps::robot_package<sphere_package>);
static_assert(!apps::viewable_package<sphere_package>); // --viewer-out is refused

} // namespace robot3
