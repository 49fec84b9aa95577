#pragma once
// The definitions of apps/robot_scene.hpp: included by it (header-only), or compiled once with
// PCAPRM_SEPARATE_COMPILATION (apps/impl/config.hpp).
#include "pcaprm/apps/impl/scene_reader.hpp"
#include "pcaprm/apps/robot_scene.hpp"

namespace pcaprm::apps {

namespace robot_scene_detail {

using json = nlohmann::json;
using scene_detail::reader;

[[nodiscard]] inline std::string bare(const error& e) {
    const std::string prefix = std::string("pcaprm: ") + pcaprm::to_string(e.code()) + ": ";
    const std::string what = e.what();
    return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

// A value up to robots::joint_limit_tolerance outside a limit is clamped onto it, with a
// warning line; farther is refused.
inline void check_limits(const reader& r, const robots::urdf_robot& robot, Eigen::VectorXd& q,
                         const std::string& at, bool by_name, std::vector<std::string>& warnings) {
    for (Eigen::Index k = 0; k < q.size(); ++k) {
        const double lo = robot.lower()[k], hi = robot.upper()[k];
        if (q[k] >= lo && q[k] <= hi) continue;
        const auto& name = robot.coordinate_names()[static_cast<std::size_t>(k)];
        const std::string where =
            at + (by_name ? "/joints/" + name : "/positions/" + std::to_string(k));
        const double limit = q[k] < lo ? lo : hi;
        if (std::abs(q[k] - limit) <= robots::joint_limit_tolerance) {
            warnings.push_back(r.file() + ": " + where + ": " + scene_detail::num(q[k]) +
                               " is outside the limits of " + name + " [" + scene_detail::num(lo) +
                               ", " + scene_detail::num(hi) + "] by at most " +
                               scene_detail::num(robots::joint_limit_tolerance) +
                               ": clamped onto " + scene_detail::num(limit));
            q[k] = limit;
            continue;
        }
        r.fail(where, scene_detail::num(q[k]) + " is outside the limits of " + name + " [" +
                          scene_detail::num(lo) + ", " + scene_detail::num(hi) + "]");
    }
}

[[nodiscard]] inline Eigen::VectorXd query_value(const reader& r, const robots::urdf_robot& robot,
                                                 const json& v, const std::string& at,
                                                 const Eigen::VectorXd* init,
                                                 std::vector<std::string>& warnings) {
    const auto n = static_cast<Eigen::Index>(robot.dimension());
    const auto& names = robot.coordinate_names();
    if (!v.is_object() || v.size() != 1)
        r.fail(at, std::string("expected one of {\"positions\": [...]}, {\"joints\": {...}}, "
                               "{\"state\": \"...\"}") +
                       (init ? ", {\"tip\": {...}}" : ""));
    Eigen::VectorXd q(n);
    if (v.contains("positions")) {
        const json& p = v["positions"];
        if (!p.is_array() || p.size() != static_cast<std::size_t>(n))
            r.fail(at + "/positions",
                   "expected an array of " + std::to_string(n) + " joint values (" + names.front() +
                       " ... " + names.back() + ")" +
                       (p.is_array() ? ", got " + std::to_string(p.size()) : ""));
        for (Eigen::Index k = 0; k < n; ++k)
            q[k] = r.number(p[static_cast<std::size_t>(k)], at + "/positions/" + std::to_string(k));
        check_limits(r, robot, q, at, false, warnings);
        return q;
    }
    if (v.contains("joints")) {
        const json& js = v["joints"];
        if (!js.is_object()) r.fail(at + "/joints", "expected an object of joint: value");
        std::vector<bool> given(static_cast<std::size_t>(n), false);
        for (const auto& [k, x] : js.items()) {
            std::size_t idx = names.size();
            for (std::size_t i = 0; i < names.size(); ++i)
                if (names[i] == k) idx = i;
            if (idx == names.size())
                r.fail(at + "/joints/" + k, "unknown joint '" + k + "' (the group's joints: " +
                                                names.front() + " ... " + names.back() + ")");
            q[static_cast<Eigen::Index>(idx)] = r.number(x, at + "/joints/" + k);
            given[idx] = true;
        }
        for (std::size_t i = 0; i < names.size(); ++i)
            if (!given[i]) r.fail(at + "/joints", "missing joint '" + names[i] + "'");
        check_limits(r, robot, q, at, true, warnings);
        return q;
    }
    if (v.contains("state")) {
        const std::string state = r.text(v["state"], at + "/state");
        try {
            return robot.named_state(state);
        } catch (const error& e) {
            r.fail(at + "/state", bare(e));
        }
    }
    if (v.contains("tip")) {
        if (!init) r.fail(at + "/tip", "the start is given by joint values, not a tip pose");
        const std::string tat = at + "/tip";
        const json& t = v["tip"];
        r.only(t, tat, {"position", "rotation"});
        const Eigen::Vector3d p = r.vector<3>(r.field(t, tat, "position"), tat + "/position");
        std::optional<Eigen::Quaterniond> rot;
        if (t.contains("rotation"))
            rot = Eigen::Quaterniond(r.rotation(t["rotation"], tat + "/rotation"));
        std::mt19937_64 rng(0); // the same file gives the same goal
        robots::ik_options o;
        const auto sol = robots::solve_tip(robot, p, rot, *init, rng, o);
        if (!sol)
            r.fail(tat,
                   "no IK solution for the tip '" + robot.tip_name() +
                       "' within the joint limits (" + std::to_string(o.restarts + 1) +
                       " attempts, tolerance " + scene_detail::num(o.position_tolerance) + " m" +
                       (rot ? ", " + scene_detail::num(o.orientation_tolerance) + " rad" : "") +
                       ")");
        return *sol;
    }
    r.fail(at + "/" + v.begin().key(), "unknown form '" + v.begin().key() + "'");
}

// The scene's allowed pairs against the robot's links and the scene's obstacles.
inline void resolve_allowed(const reader& r, const urdf_robot_description& d, robot_task& t) {
    const auto& robot = *t.robot;
    const auto link_of = [&](const std::string& n) -> std::optional<std::size_t> {
        const auto& names = robot.link_names();
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == n) return i;
        return std::nullopt;
    };
    const auto obstacle_of = [&](const std::string& n) -> std::optional<std::size_t> {
        for (std::size_t k = 0; k < t.obstacles.size(); ++k)
            if (t.obstacles[k].name == n) return k;
        return std::nullopt;
    };
    for (std::size_t i = 0; i < d.allowed.size(); ++i) {
        const std::string at = "/robot/allowed_collisions/" + std::to_string(i);
        std::optional<std::size_t> link[2], obstacle[2];
        for (std::size_t k = 0; k < 2; ++k) {
            const std::string& n = d.allowed[i][k];
            link[k] = link_of(n);
            obstacle[k] = obstacle_of(n);
            if (!link[k] && !obstacle[k])
                r.fail(at + "/" + std::to_string(k),
                       "'" + n + "' is neither a link of the robot '" + robot.name() +
                           "' nor an obstacle of the scene");
            if (link[k] && obstacle[k])
                r.fail(at + "/" + std::to_string(k),
                       "'" + n + "' names both a link of the robot and an obstacle");
        }
        if (obstacle[0] && obstacle[1])
            r.fail(at, "two obstacles ('" + d.allowed[i][0] + "', '" + d.allowed[i][1] +
                           "'): obstacles are never tested against each other");
        if (link[0] && link[1]) {
            t.allowed_self_pairs.push_back({*link[0], *link[1]});
            continue;
        }
        const std::size_t k = link[0] ? 0 : 1;
        t.allowed_obstacles.push_back({*link[k], *obstacle[1 - k]});
    }
}

} // namespace robot_scene_detail

[[nodiscard]] PCAPRM_APPS_INLINE robots::urdf_robot_options robot_options(const scene_file& s) {
    if (!s.urdf)
        throw error(errc::invalid_parameter,
                    s.file + ": /robot: not a URDF robot (\"urdf\" missing)");
    const auto& d = *s.urdf;
    robots::urdf_robot_options o;
    o.urdf = d.urdf;
    o.srdf = d.srdf;
    o.group = d.group;
    o.joints = d.joints;
    o.tip = d.tip;
    for (const auto& [k, v] : d.fixed)
        o.fixed[k] = v;
    o.base = d.base;
    o.package_path = d.package_path;
    return o;
}

[[nodiscard]] PCAPRM_APPS_INLINE bool same_robot(const robots::urdf_robot_options& a,
                                                 const robots::urdf_robot_options& b) {
    return a.urdf == b.urdf && a.srdf == b.srdf && a.group == b.group && a.joints == b.joints &&
           a.tip == b.tip && a.fixed == b.fixed && a.base.matrix() == b.base.matrix() &&
           a.package_path == b.package_path;
}

[[nodiscard]] PCAPRM_APPS_INLINE robot_task
load_robot_task(const scene_file& s, std::shared_ptr<const robots::urdf_robot> robot) {
    using namespace robot_scene_detail;
    const auto o = robot_options(s);
    const auto& d = *s.urdf;
    const reader r(s.file);
    robot_task t;
    t.name = s.task.name;
    t.file = s.file;
    t.obstacles = s.task.obstacles;
    try {
        t.robot = robot ? std::move(robot)
                        : std::make_shared<const robots::urdf_robot>(robots::load_urdf_robot(o));
    } catch (const error& e) {
        throw error(e.code(), s.file + ": /robot: " + bare(e));
    }
    for (const auto& w : t.robot->warnings())
        t.warnings.push_back(s.file + ": /robot: " + w);
    t.init = query_value(r, *t.robot, d.init, "/query/init", nullptr, t.warnings);
    t.goal = query_value(r, *t.robot, d.goal, "/query/goal", &t.init, t.warnings);
    resolve_allowed(r, d, t);
    return t;
}

} // namespace pcaprm::apps
