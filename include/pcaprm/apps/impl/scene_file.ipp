#pragma once
// The definitions of apps/scene_file.hpp: included by it (header-only), or compiled once with
// PCAPRM_SEPARATE_COMPILATION (apps/impl/config.hpp).
#include "pcaprm/apps/impl/scene_reader.hpp"
#include "pcaprm/apps/scene_file.hpp"

namespace pcaprm::apps {

namespace scene_detail {

// "reference": where the task comes from and the numbers to cross-check it with (optional).
inline void reference(const reader& r, const json& v, tasks::task& t) {
    r.only(v, "/reference", {"source", "init_wrist", "goal_wrist", "authors_file"});
    if (v.contains("source")) t.source = r.text(v["source"], "/reference/source");
    if (v.contains("init_wrist"))
        t.init_flange = r.vector<3>(v["init_wrist"], "/reference/init_wrist");
    if (v.contains("goal_wrist"))
        t.goal_flange = r.vector<3>(v["goal_wrist"], "/reference/goal_wrist");
    if (!v.contains("authors_file")) return;
    const json& f = v["authors_file"];
    const std::string at = "/reference/authors_file";
    r.only(f, at,
           {"delta_r", "delta_i", "k_vs", "k_ms", "max_samples", "neighbours", "lambda_sigma"});
    const auto count = [&](const char* key) {
        const double x = r.number(r.field(f, at, key), at + "/" + key);
        if (!(x >= 0.0 && x <= 1e9 && std::floor(x) == x))
            r.fail(at + "/" + key, "must be a whole number >= 0, got " + f[key].dump());
        return static_cast<int>(x);
    };
    auto& p = t.original_file;
    p.delta_r = r.positive(r.field(f, at, "delta_r"), at + "/delta_r");
    p.delta_i = r.positive(r.field(f, at, "delta_i"), at + "/delta_i");
    p.k_vs = count("k_vs");
    p.k_ms = count("k_ms");
    p.max_samples = count("max_samples");
    p.neighbours = count("neighbours");
    p.lambda_sigma = r.positive(r.field(f, at, "lambda_sigma"), at + "/lambda_sigma");
}

// N controls, each in [0, 1].
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, 1> unit_controls(const reader& r, const json& v,
                                                        const std::string& at) {
    const Eigen::Matrix<double, N, 1> c = r.vector<N>(v, at);
    for (int i = 0; i < N; ++i)
        if (c(i) < 0.0 || c(i) > 1.0)
            r.fail(at + "/" + std::to_string(i),
                   num(c(i)) + " is outside the controls' range [0, 1]");
    return c;
}

// A configuration: {"controls": [11 in [0, 1]]} or {"arm_deg": [6 joint angles], "hand": [5]}.
// TX90 IK branch index: 4 * shoulder + 2 * elbow + wrist, with shoulder = the wrist centre
// behind joint 1's axis, elbow = q3 < 0, wrist = q5 < 0 (robots::tx90::branch).
[[nodiscard]] inline std::string branch_text(robots::tx90::branch b) {
    return std::to_string(b.index()) + " (shoulder " + (b.shoulder ? "back" : "front") +
           (b.elbow ? ", q3 < 0" : ", q3 >= 0") + (b.wrist ? ", q5 < 0)" : ", q5 >= 0)");
}

// {"wrist": {"position", "rotation", "branch"}, "hand": [5]}: the flange pose in the world,
// solved by the TX90's closed-form IK on the given branch, or on the valid branch nearest
// (joint space) to `nearest_to` (the goal's default: the branch nearest init).
[[nodiscard]] inline tasks::controls wrist_configuration(const reader& r, const json& v,
                                                         const std::string& at,
                                                         const Eigen::Isometry3d& base,
                                                         const tasks::controls* nearest_to) {
    r.only(v, at, {"wrist", "hand"});
    const json& w = r.field(v, at, "wrist");
    const std::string wat = at + "/wrist";
    r.only(w, wat, {"position", "rotation", "branch"});
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = r.position<3>(r.field(w, wat, "position"), wat + "/position");
    if (w.contains("rotation"))
        pose.linear() = r.rotation(w["rotation"], wat + "/rotation").matrix();
    std::optional<robots::tx90::branch> branch;
    if (w.contains("branch") && !(w["branch"].is_string() && w["branch"] == "nearest")) {
        const double b = r.number(w["branch"], wat + "/branch");
        if (!(b >= 0 && b <= 7 && std::floor(b) == b))
            r.fail(wat + "/branch",
                   "expected \"nearest\" or a branch number 0..7, got " + w["branch"].dump());
        branch = robots::tx90::branch::from_index(static_cast<int>(b));
    } else if (!nearest_to) {
        r.fail(wat + "/branch", "\"nearest\" means nearest init: give init's branch, 0..7");
    }
    const auto ik = robots::tx90::inverse_kinematics(pose, base);
    if (ik.status == robots::tx90::ik_status::unreachable)
        r.fail(wat, "pose unreachable by the TX90 IK: the wrist centre is out of the arm's reach");
    if (ik.status == robots::tx90::ik_status::all_out_of_limits)
        r.fail(wat, "pose unreachable by the TX90 IK: every branch's solution violates a joint "
                    "limit");
    std::string valid;
    for (int i = 0; i < robots::tx90::branch_count; ++i)
        if (ik.valid(robots::tx90::branch::from_index(i)))
            valid += (valid.empty() ? "" : ", ") + std::to_string(i);
    tasks::controls c;
    c.tail<5>() = unit_controls<5>(r, r.field(v, at, "hand"), at + "/hand");
    const robots::tx90::vector6 reference =
        nearest_to ? robots::tx90_sah::arm_joints(*nearest_to) : robots::tx90::vector6::Zero();
    std::optional<robots::tx90::vector6> best;
    for (int i = 0; i < robots::tx90::branch_count; ++i) {
        const auto b = robots::tx90::branch::from_index(i);
        if ((branch && b != *branch) || !ik.valid(b)) continue;
        const auto q = robots::tx90::solve_branch(pose, base, b, reference);
        if (q && (!best || (*q - reference).norm() < (*best - reference).norm())) best = q;
    }
    if (!best && branch)
        r.fail(wat + "/branch",
               "branch " + branch_text(*branch) +
                   " has no solution within the joint limits; valid branches: " + valid);
    if (!best) // joints 4 and 6 near the start's left every valid branch out of the limits
        r.fail(wat, "pose unreachable by the TX90 IK: no branch has a solution within the joint "
                    "limits near the start's joints 4 and 6");
    c.head<6>() = robots::tx90_sah::arm_controls(*best);
    return c;
}

[[nodiscard]] inline tasks::controls query_configuration(const reader& r, const json& v,
                                                         const std::string& at,
                                                         const Eigen::Isometry3d& base,
                                                         const tasks::controls* nearest_to) {
    if (v.is_object() && v.contains("wrist"))
        return wrist_configuration(r, v, at, base, nearest_to);
    r.only(v, at, {"controls", "arm_deg", "hand", "wrist"});
    if (v.contains("controls")) {
        if (v.size() != 1) r.fail(at, "give either controls or arm_deg with hand");
        return unit_controls<11>(r, v["controls"], at + "/controls");
    }
    const Eigen::Matrix<double, 6, 1> deg = r.vector<6>(r.field(v, at, "arm_deg"), at + "/arm_deg");
    robots::tx90::vector6 q;
    for (int i = 0; i < 6; ++i) {
        const auto k = static_cast<std::size_t>(i);
        q(i) = deg(i) * (std::numbers::pi / 180.0);
        if (q(i) < robots::tx90::lower[k] || q(i) > robots::tx90::upper[k])
            r.fail(at + "/arm_deg/" + std::to_string(i),
                   num(deg(i)) + " deg is outside joint " + std::to_string(i + 1) + "'s limits [" +
                       num(robots::tx90::lower[k] * 180.0 / std::numbers::pi) + ", " +
                       num(robots::tx90::upper[k] * 180.0 / std::numbers::pi) + "] deg");
    }
    tasks::controls c;
    c.head<6>() = robots::tx90_sah::arm_controls(q);
    c.tail<5>() = unit_controls<5>(r, r.field(v, at, "hand"), at + "/hand");
    return c;
}

[[nodiscard]] inline tasks::obstacle obstacle(const reader& r, const json& v,
                                              const std::string& at) {
    tasks::obstacle o;
    o.name = r.text(r.field(v, at, "name"), at + "/name");
    if (o.name.empty()) r.fail(at + "/name", "must not be empty");
    const std::string shape = r.text(r.field(v, at, "shape"), at + "/shape");
    const json& pose = r.field(v, at, "pose");
    r.only(pose, at + "/pose", {"position", "rotation"});
    o.centre = r.position<3>(r.field(pose, at + "/pose", "position"), at + "/pose/position");
    if (pose.contains("rotation")) {
        const Eigen::AngleAxisd aa = r.rotation(pose["rotation"], at + "/pose/rotation");
        o.axis = aa.axis();
        o.angle = aa.angle();
    }
    if (shape == "box") {
        r.only(v, at, {"name", "shape", "size", "pose"});
        o.kind = tasks::obstacle_kind::box;
        const json& size = r.field(v, at, "size");
        (void)r.vector<3>(size, at + "/size");
        for (int i = 0; i < 3; ++i)
            o.dims(i) = r.positive_bounded(size[static_cast<std::size_t>(i)],
                                           at + "/size/" + std::to_string(i));
    } else if (shape == "cylinder") {
        r.only(v, at, {"name", "shape", "radius", "height", "pose"});
        o.kind = tasks::obstacle_kind::cylinder;
        const double radius = r.positive_bounded(r.field(v, at, "radius"), at + "/radius");
        o.dims = Eigen::Vector3d(radius, radius,
                                 r.positive_bounded(r.field(v, at, "height"), at + "/height"));
    } else if (shape == "sphere") {
        r.only(v, at, {"name", "shape", "radius", "pose"});
        o.kind = tasks::obstacle_kind::sphere;
        const double radius = r.positive_bounded(r.field(v, at, "radius"), at + "/radius");
        o.dims = Eigen::Vector3d(radius, radius, radius);
    } else if (shape == "mesh") {
        r.only(v, at, {"name", "shape", "file", "scale", "pose"});
        o.kind = tasks::obstacle_kind::mesh;
        const std::string file = r.text(r.field(v, at, "file"), at + "/file");
        if (file.empty()) r.fail(at + "/file", "must not be empty");
        Eigen::Vector3d scale = Eigen::Vector3d::Ones();
        if (v.contains("scale")) {
            if (v["scale"].is_array()) {
                scale = r.vector<3>(v["scale"], at + "/scale");
                for (int i = 0; i < 3; ++i)
                    (void)r.positive_bounded(v["scale"][static_cast<std::size_t>(i)],
                                             at + "/scale/" + std::to_string(i));
            } else {
                scale.setConstant(r.positive_bounded(v["scale"], at + "/scale"));
            }
        }
        const std::filesystem::path path = std::filesystem::path(file).is_absolute()
                                               ? std::filesystem::path(file)
                                               : r.folder() / file;
        try {
            auto mesh = geometry::load_mesh(path, scale);
            mesh.file = file;
            o.mesh = std::make_shared<const geometry::triangle_mesh>(std::move(mesh));
        } catch (const error& e) {
            const std::string what = e.what(), prefix = "pcaprm: ";
            const auto colon = what.find(": ", prefix.size()); // after "pcaprm: <code>"
            r.fail(at + "/file", colon == std::string::npos ? what : what.substr(colon + 2));
        }
    } else {
        r.fail(at + "/shape", "unknown shape '" + shape + "' (box, cylinder, sphere, mesh)");
    }
    return o;
}

// A setting's value as apply_setting text: numbers in the shortest form that reads back as the
// same double (1e1 is "10"), booleans, strings.
[[nodiscard]] inline std::string setting_text(const reader& r, const json& v,
                                              const std::string& at) {
    if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
    if (v.is_string()) return v.get<std::string>();
    if (v.is_number_integer()) return v.dump();
    if (v.is_number()) return settings_detail::shortest(r.number(v, at));
    r.fail(at, "expected a number, a boolean or a string, got " + std::string(v.type_name()));
}

// An object of settings ({"k_vs": 10, "baseline": "authors_2013"}) as key=value rows, each
// checked by the registry where it is written (the message after the JSON pointer is
// apply_setting's).
[[nodiscard]] inline std::vector<std::string> settings_object(const reader& r, const json& set,
                                                              const std::string& at) {
    if (!set.is_object()) r.fail(at, "expected an object of key: value");
    std::vector<std::string> out;
    for (const auto& [k, v] : set.items()) {
        const std::string field = at + "/" + k;
        const std::string text = setting_text(r, v, field);
        out.push_back(k + "=" + text);
        // The key and its value, by the registry alone: which robot's options the key applies
        // to is the planner's business (a URDF robot's file has keys the TX90's has not).
        const setting_info* info = find_setting(k);
        if (!info) r.fail(field, "unknown setting '" + k + "'");
        try {
            (void)parse_setting_value(*info, k, text);
        } catch (const error& e) {
            r.fail(field, error_message(e));
        }
    }
    return out;
}

// planner.profiles: {"strict": {"settings": {...}}, "kautham-2013": {"pca": {...},
// "baseline": {...}}}.
[[nodiscard]] inline tuned_profiles profiles_object(const reader& r, const json& v,
                                                    const std::string& at) {
    if (!v.is_object()) r.fail(at, "expected an object of profile: {settings, pca, baseline}");
    tuned_profiles out;
    for (const auto& [name, rows] : v.items()) {
        const std::string pat = at + "/" + name;
        if (!grasp_profile_from_name(name))
            r.fail(pat, "unknown profile '" + name + "' (strict, paper, kautham-2013)");
        r.only(rows, pat, {"settings", "pca", "baseline"});
        profile_tuning t;
        if (rows.contains("settings"))
            t.settings = settings_object(r, rows["settings"], pat + "/settings");
        if (rows.contains("pca")) t.pca = settings_object(r, rows["pca"], pat + "/pca");
        if (rows.contains("baseline"))
            t.baseline = settings_object(r, rows["baseline"], pat + "/baseline");
        out[name] = std::move(t);
    }
    return out;
}

// A pose {"position": [3], "rotation": {...}} (rotation optional).
[[nodiscard]] inline Eigen::Isometry3d pose(const reader& r, const json& v, const std::string& at) {
    r.only(v, at, {"position", "rotation"});
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = r.position<3>(r.field(v, at, "position"), at + "/position");
    if (v.contains("rotation")) t.linear() = r.rotation(v["rotation"], at + "/rotation").matrix();
    return t;
}

// "robot": {"urdf", "srdf", "group" | "joints", "tip", "fixed", "base", "package_path"}.
[[nodiscard]] inline urdf_robot_description urdf_description(const reader& r, const json& v) {
    const std::string at = "/robot";
    r.only(v, at,
           {"urdf", "srdf", "group", "joints", "tip", "fixed", "base", "package_path",
            "allowed_collisions"});
    urdf_robot_description d;
    d.written = v;
    const auto file = [&](const json& x, const std::string& where) {
        const std::string name = r.text(x, where);
        if (name.empty()) r.fail(where, "must not be empty");
        const std::filesystem::path p(name);
        return p.is_absolute() ? p : r.folder() / p;
    };
    d.urdf = file(v["urdf"], at + "/urdf");
    if (v.contains("srdf")) d.srdf = file(v["srdf"], at + "/srdf");
    if (v.contains("group") && v.contains("joints"))
        r.fail(at, "give a group or a joint list, not both");
    if (v.contains("group")) {
        d.group = r.text(v["group"], at + "/group");
        if (!d.srdf) r.fail(at + "/group", "a group needs an SRDF file (\"srdf\")");
    }
    if (v.contains("joints")) {
        const json& js = v["joints"];
        if (!js.is_array() || js.empty())
            r.fail(at + "/joints", "expected a non-empty array of joint names");
        for (std::size_t i = 0; i < js.size(); ++i)
            d.joints.push_back(r.text(js[i], at + "/joints/" + std::to_string(i)));
    }
    if (v.contains("tip")) d.tip = r.text(v["tip"], at + "/tip");
    if (v.contains("fixed")) {
        const json& f = v["fixed"];
        if (!f.is_object()) r.fail(at + "/fixed", "expected an object of joint: value");
        for (const auto& [k, x] : f.items())
            d.fixed.emplace_back(k, r.number(x, at + "/fixed/" + k));
    }
    if (v.contains("base")) d.base = pose(r, v["base"], at + "/base");
    if (v.contains("package_path")) {
        const json& pp = v["package_path"];
        if (!pp.is_array()) r.fail(at + "/package_path", "expected an array of folders");
        for (std::size_t i = 0; i < pp.size(); ++i)
            d.package_path.push_back(file(pp[i], at + "/package_path/" + std::to_string(i)));
    }
    if (v.contains("allowed_collisions")) {
        const std::string aat = at + "/allowed_collisions";
        const json& a = v["allowed_collisions"];
        if (!a.is_array()) r.fail(aat, "expected an array of [name, name] pairs");
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string pat = aat + "/" + std::to_string(i);
            if (!a[i].is_array() || a[i].size() != 2)
                r.fail(pat, "expected a pair [name, name] (a link with a link or an obstacle)");
            std::array<std::string, 2> pr{r.text(a[i][0], pat + "/0"), r.text(a[i][1], pat + "/1")};
            for (int k = 0; k < 2; ++k)
                if (pr[static_cast<std::size_t>(k)].empty())
                    r.fail(pat + "/" + std::to_string(k), "must not be empty");
            if (pr[0] == pr[1]) r.fail(pat, "names '" + pr[0] + "' twice");
            d.allowed.push_back(std::move(pr));
        }
    }
    return d;
}

} // namespace scene_detail

[[nodiscard]] PCAPRM_APPS_INLINE scene_file parse_scene(const nlohmann::json& j,
                                                        const std::string& file,
                                                        std::span<const std::string_view> models) {
    using namespace scene_detail;
    const reader r(file);
    r.only(j, "",
           {"format", "name", "robot", "obstacles", "query", "narrowing", "planner", "reference"});
    if (r.text(r.field(j, "", "format"), "/format") != scene_format)
        r.fail("/format", "must be \"" + std::string(scene_format) + "\"");
    scene_file s;
    s.file = file;
    s.task.name = r.text(r.field(j, "", "name"), "/name");
    if (s.task.name.empty()) r.fail("/name", "must not be empty");

    const json& robot = r.field(j, "", "robot");
    const bool urdf_robot = robot.is_object() && robot.contains("urdf");
    if (urdf_robot) {
        s.urdf = urdf_description(r, robot);
        s.model = "urdf";
    } else if (s.model = r.text(r.field(robot, "/robot", "model"), "/robot/model");
               s.model != "tx90-sah") {
        // Another robot package's model (robot_package::name): its robot and query as written,
        // for the package to read (apps/package.hpp); the rest of the file is read here.
        std::string known = "tx90-sah";
        bool found = false;
        for (const auto m : models) {
            found = found || m == s.model;
            if (m != "tx90-sah") known += ", " + std::string(m);
        }
        if (!found)
            r.fail("/robot/model", "unknown robot (" + known + ", or give \"urdf\": a URDF file)");
        s.robot = robot;
    } else {
        r.only(robot, "/robot", {"model", "base"});
        const json& base = r.field(robot, "/robot", "base");
        r.only(base, "/robot/base", {"position", "yaw", "yaw_deg"});
        s.task.base.position =
            r.position<3>(r.field(base, "/robot/base", "position"), "/robot/base/position");
        if (base.contains("yaw") == base.contains("yaw_deg"))
            r.fail("/robot/base", "give exactly one of yaw [rad] and yaw_deg");
        s.task.base.yaw = base.contains("yaw") ? r.number(base["yaw"], "/robot/base/yaw")
                                               : r.number(base["yaw_deg"], "/robot/base/yaw_deg") *
                                                     (std::numbers::pi / 180.0);
    }

    const json& obstacles = r.field(j, "", "obstacles");
    if (!obstacles.is_array()) r.fail("/obstacles", "expected an array of obstacles");
    std::set<std::string> names;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
        const std::string at = "/obstacles/" + std::to_string(i);
        s.task.obstacles.push_back(obstacle(r, obstacles[i], at));
        if (!names.insert(s.task.obstacles.back().name).second)
            r.fail(at + "/name", "duplicate obstacle name '" + s.task.obstacles.back().name + "'");
    }

    const json& query = r.field(j, "", "query");
    r.only(query, "/query", {"init", "goal"});
    if (s.urdf) {
        s.urdf->init = r.field(query, "/query", "init");
        s.urdf->goal = r.field(query, "/query", "goal");
    } else if (s.model != "tx90-sah") {
        s.query = {{"init", r.field(query, "/query", "init")},
                   {"goal", r.field(query, "/query", "goal")}};
    } else {
        const Eigen::Isometry3d base_pose = s.task.base.isometry();
        s.task.init = query_configuration(r, r.field(query, "/query", "init"), "/query/init",
                                          base_pose, nullptr);
        s.task.goal = query_configuration(r, r.field(query, "/query", "goal"), "/query/goal",
                                          base_pose, &s.task.init);
    }

    if (j.contains("narrowing")) {
        const json& n = j["narrowing"];
        if (!n.is_object()) r.fail("/narrowing", "expected an object");
        r.only(n, "/narrowing",
               {"source", "target", "clearance", "original", "growth", "near", "grown", "kept",
                "nearest", "start_clearance"});
        for (const char* key : {"target", "clearance", "original", "growth", "near"})
            if (n.contains(key)) (void)r.number(n[key], "/narrowing/" + std::string(key));
        s.narrowing = n;
    }

    if (j.contains("planner")) {
        const json& p = j["planner"];
        r.only(p, "/planner", {"profile", "profiles", "settings"});
        if (p.contains("profile")) {
            s.profile = r.text(p["profile"], "/planner/profile");
            if (s.model == "tx90-sah" && !grasp_profile_from_name(*s.profile))
                r.fail("/planner/profile",
                       "unknown profile '" + *s.profile + "' (strict, paper, kautham-2013)");
        }
        if (p.contains("profiles"))
            s.profiles = profiles_object(r, p["profiles"], "/planner/profiles");
        if (p.contains("settings"))
            s.settings = settings_object(r, p["settings"], "/planner/settings");
    }
    // The paper's parameters (Table 1) for the planner's defaults; profiles override them.
    s.task.paper = tasks::paper_params;
    s.task.original_file = tasks::paper_params;
    s.has_reference = j.contains("reference");
    if (s.has_reference) scene_detail::reference(r, j["reference"], s.task);
    return s;
}

namespace scene_detail {

// A JSON pointer token: '~' as "~0", '/' as "~1" (RFC 6901).
[[nodiscard]] inline std::string pointer_token(const std::string& key) {
    std::string t;
    for (const char c : key)
        t += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return t;
}

// A SAX pass that refuses a key twice in one object (nlohmann's DOM parser keeps the last one
// silently: "obstacles" twice, the second [], planned a scene without obstacles), naming the
// duplicate's JSON pointer. It keeps the keys of the open objects only, and builds nothing.
// (Not nlohmann's parser callback: its DOM builder searches the parent array for discarded
// values after every object, quadratic in an array of obstacles.) A syntax error ends the pass:
// the DOM parse that follows reports it.
class duplicate_key_check final : public nlohmann::json_sax<nlohmann::json> {
public:
    explicit duplicate_key_check(std::string file) : file_(std::move(file)) {}

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(true); }
    bool start_array(std::size_t) override { return open(false); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }
    bool key(string_t& key) override {
        if (!open_.back().keys.insert(key).second) {
            std::string at;
            for (const auto& t : path_)
                at += "/" + t;
            throw error(errc::invalid_parameter, file_ + ": " + at + "/" + pointer_token(key) +
                                                     ": duplicate key '" + key +
                                                     "' (a JSON object has each key once)");
        }
        path_.push_back(pointer_token(key));
        return true;
    }
    bool parse_error(std::size_t, const std::string&, const nlohmann::json::exception&) override {
        return false;
    }

private:
    struct container {
        bool object;
        std::size_t index;
        std::set<std::string> keys;
    };
    // A value ends: in an object, its key's token goes; in an array, the index moves on.
    bool value() {
        if (open_.empty()) return true;
        if (open_.back().object)
            path_.pop_back();
        else
            ++open_.back().index;
        return true;
    }
    // A container starts: in an array, its index is its token (in an object, its key is).
    bool open(bool object) {
        if (!open_.empty() && !open_.back().object)
            path_.push_back(std::to_string(open_.back().index++));
        open_.push_back({object, 0, {}});
        return true;
    }
    bool close() {
        open_.pop_back();
        if (!open_.empty()) path_.pop_back();
        return true;
    }
    std::string file_;
    std::vector<container> open_;
    std::vector<std::string> path_;
};

// The JSON of a scene file's text: strict JSON, no key twice in an object; `file` names it.
[[nodiscard]] inline nlohmann::json parse_scene_text(const std::string& text,
                                                     const std::string& file) {
    try {
        duplicate_key_check check(file);
        (void)nlohmann::json::sax_parse(text, &check);
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        std::string why = e.what(); // "[json.exception.parse_error.101] parse error at line ..."
        if (const auto end = why.find("] "); end != std::string::npos) why = why.substr(end + 2);
        throw error(errc::invalid_parameter,
                    file + ": not valid JSON: " + why + " (NaN and Inf are not JSON numbers)");
    } catch (const nlohmann::json::out_of_range& e) { // 1e999: no double holds it
        const std::string what = e.what();
        const auto number = what.find("number overflow");
        throw error(errc::invalid_parameter,
                    file + ": not valid JSON: " +
                        (number == std::string::npos ? what : what.substr(number)) +
                        " (not a finite double)");
    }
}

} // namespace scene_detail

[[nodiscard]] PCAPRM_APPS_INLINE scene_file load_scene(const std::string& path,
                                                       std::span<const std::string_view> models) {
    const nlohmann::json j =
        scene_detail::parse_scene_text(io::read_input_file(path, io::scene_input), path);
    auto s = parse_scene(j, path, models);
    s.file = path;
    return s;
}

[[nodiscard]] PCAPRM_APPS_INLINE nlohmann::ordered_json reference_json(const tasks::task& t) {
    using json = nlohmann::ordered_json;
    json ref = json::object();
    if (!t.source.empty()) ref["source"] = t.source;
    const auto vec3 = [](const Eigen::Vector3d& v) { return json{v.x(), v.y(), v.z()}; };
    if (!t.init_flange.isZero()) ref["init_wrist"] = vec3(t.init_flange);
    if (!t.goal_flange.isZero()) ref["goal_wrist"] = vec3(t.goal_flange);
    const auto& p = t.original_file;
    ref["authors_file"] = {{"delta_r", p.delta_r},
                           {"delta_i", p.delta_i},
                           {"k_vs", p.k_vs},
                           {"k_ms", p.k_ms},
                           {"max_samples", p.max_samples},
                           {"neighbours", p.neighbours},
                           {"lambda_sigma", p.lambda_sigma}};
    return ref;
}

namespace scene_detail {

[[nodiscard]] inline nlohmann::ordered_json obstacles_json(const tasks::task& t) {
    using json = nlohmann::ordered_json;
    const auto vec = [](const auto& v) {
        json a = json::array();
        for (Eigen::Index i = 0; i < v.size(); ++i)
            a.push_back(v(i));
        return a;
    };
    json obs = json::array();
    for (const auto& o : t.obstacles) {
        json x = {{"name", o.name}, {"shape", tasks::to_string(o.kind)}};
        switch (o.kind) {
        case tasks::obstacle_kind::box:
            x["size"] = vec(o.dims);
            break;
        case tasks::obstacle_kind::cylinder:
            x["radius"] = o.dims.x();
            x["height"] = o.dims.z();
            break;
        case tasks::obstacle_kind::sphere:
            x["radius"] = o.dims.x();
            break;
        case tasks::obstacle_kind::capsule: // made in code only
            throw error(errc::invalid_parameter,
                        "obstacle '" + o.name + "': a capsule has no scene-file form");
        case tasks::obstacle_kind::mesh:
            x["file"] = o.mesh->file;
            if (o.mesh->scale != Eigen::Vector3d::Ones()) x["scale"] = vec(o.mesh->scale);
            break;
        }
        json pose = {{"position", vec(o.centre)}};
        if (o.angle != 0.0) pose["rotation"] = {{"axis", vec(o.axis)}, {"angle", o.angle}};
        x["pose"] = pose;
        obs.push_back(x);
    }
    return obs;
}

// A URDF robot's scene: its "robot" object and query as written, in the documented order.
[[nodiscard]] inline nlohmann::ordered_json urdf_scene_json(const scene_file& s) {
    using json = nlohmann::ordered_json;
    json robot = json::object();
    for (const char* key : {"urdf", "srdf", "group", "joints", "tip", "fixed", "base",
                            "package_path", "allowed_collisions"})
        if (s.urdf->written.contains(key)) robot[key] = json(s.urdf->written[key]);
    json j = {{"format", scene_format},
              {"name", s.task.name},
              {"robot", robot},
              {"obstacles", obstacles_json(s.task)},
              {"query", {{"init", json(s.urdf->init)}, {"goal", json(s.urdf->goal)}}}};
    return j;
}

// Another package's robot: its robot object and query as written.
[[nodiscard]] inline nlohmann::ordered_json package_scene_json(const scene_file& s) {
    using json = nlohmann::ordered_json;
    return {{"format", scene_format},
            {"name", s.task.name},
            {"robot", json(s.robot)},
            {"obstacles", obstacles_json(s.task)},
            {"query", {{"init", json(s.query["init"])}, {"goal", json(s.query["goal"])}}}};
}

} // namespace scene_detail

[[nodiscard]] PCAPRM_APPS_INLINE nlohmann::ordered_json to_scene_json(const tasks::task& t) {
    using json = nlohmann::ordered_json;
    const auto vec = [](const auto& v) {
        json a = json::array();
        for (Eigen::Index i = 0; i < v.size(); ++i)
            a.push_back(v(i));
        return a;
    };
    const json obs = scene_detail::obstacles_json(t);
    return {
        {"format", scene_format},
        {"name", t.name},
        {"robot",
         {{"model", "tx90-sah"},
          {"base", {{"position", vec(t.base.position)}, {"yaw", t.base.yaw}}}}},
        {"obstacles", obs},
        {"query", {{"init", {{"controls", vec(t.init)}}}, {"goal", {{"controls", vec(t.goal)}}}}},
        {"reference", reference_json(t)}};
}

[[nodiscard]] PCAPRM_APPS_INLINE nlohmann::ordered_json setting_json(std::string_view row) {
    const auto eq = row.find('=');
    const std::string_view key = row.substr(0, eq), text = row.substr(eq + 1);
    const setting_info* s = eq == std::string_view::npos ? nullptr : find_setting(key);
    if (!s) throw error(errc::invalid_parameter, "not a setting row: '" + std::string(row) + "'");
    const double v = parse_setting_value(*s, key, text);
    switch (s->type) {
    case setting_type::boolean:
        return v != 0.0;
    case setting_type::named:
        return setting_value_text(*s, v);
    case setting_type::integer:
        return static_cast<long long>(v);
    case setting_type::number:
        break;
    }
    return v;
}

[[nodiscard]] PCAPRM_APPS_INLINE nlohmann::ordered_json planner_json(const scene_file& s) {
    using json = nlohmann::ordered_json;
    const auto rows = [](const std::vector<std::string>& list) {
        json o = json::object();
        for (const auto& row : list)
            o[row.substr(0, row.find('='))] = setting_json(row);
        return o;
    };
    json p = json::object();
    if (s.profile) p["profile"] = *s.profile;
    if (!s.profiles.empty()) {
        json profiles = json::object();
        for (const auto& [name, t] : s.profiles) {
            json x = json::object();
            if (!t.settings.empty()) x["settings"] = rows(t.settings);
            if (!t.pca.empty()) x["pca"] = rows(t.pca);
            if (!t.baseline.empty()) x["baseline"] = rows(t.baseline);
            profiles[name] = x;
        }
        p["profiles"] = profiles;
    }
    if (!s.settings.empty()) p["settings"] = rows(s.settings);
    return p;
}

[[nodiscard]] PCAPRM_APPS_INLINE nlohmann::ordered_json to_scene_json(const scene_file& s) {
    const bool tx90 = !s.urdf && s.model == "tx90-sah";
    auto j = s.urdf ? scene_detail::urdf_scene_json(s)
             : tx90 ? to_scene_json(s.task)
                    : scene_detail::package_scene_json(s);
    const auto planner = planner_json(s);
    const bool reference = tx90 || s.has_reference;
    const nlohmann::ordered_json ref =
        reference ? reference_json(s.task) : nlohmann::ordered_json{};
    j.erase("reference");
    if (!s.narrowing.is_null()) j["narrowing"] = nlohmann::ordered_json(s.narrowing);
    if (!planner.empty()) j["planner"] = planner;
    if (reference) j["reference"] = ref;
    return j;
}

[[nodiscard]] PCAPRM_APPS_INLINE std::string scene_text(const scene_file& s) {
    const auto j = to_scene_json(s);
    std::string out = "{\n";
    const auto field = [&](const char* key, const std::string& value, bool last = false) {
        out += " \"" + std::string(key) + "\": " + value + (last ? "\n" : ",\n");
    };
    field("format", j["format"].dump());
    field("name", j["name"].dump());
    field("robot", j["robot"].dump());
    out += " \"obstacles\": [\n";
    for (std::size_t i = 0; i < j["obstacles"].size(); ++i)
        out += "  " + j["obstacles"][i].dump() + (i + 1 < j["obstacles"].size() ? ",\n" : "\n");
    out += " ],\n \"query\": {\n  \"init\": " + j["query"]["init"].dump() +
           ",\n  \"goal\": " + j["query"]["goal"].dump() + "\n },\n";
    if (j.contains("narrowing")) field("narrowing", j["narrowing"].dump());
    if (j.contains("planner")) {
        out += " \"planner\": {\n";
        std::size_t n = 0;
        for (const auto& [key, value] : j["planner"].items()) {
            const bool last = ++n == j["planner"].size();
            if (key != "profiles") {
                out += "  \"" + key + "\": " + value.dump() + (last ? "\n" : ",\n");
                continue;
            }
            out += "  \"profiles\": {\n";
            std::size_t m = 0;
            for (const auto& [name, rows] : value.items())
                out += "   \"" + name + "\": " + rows.dump() + (++m == value.size() ? "\n" : ",\n");
            out += last ? "  }\n" : "  },\n";
        }
        out += " },\n";
    }
    if (!j.contains("reference")) {
        out.erase(out.size() - 2, 1); // the last field's comma
        return out + "}\n";
    }
    out += " \"reference\": " + j["reference"].dump() + "\n}\n";
    return out;
}

[[nodiscard]] PCAPRM_APPS_INLINE std::string scene_text(const tasks::task& t) {
    scene_file s;
    s.task = t;
    return scene_text(s);
}

} // namespace pcaprm::apps
