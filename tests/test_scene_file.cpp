// Scene and query files (pcaprm/apps/scene_file.hpp, docs/scene-format.md): the shipped task files
// are the built-in tasks bit for bit, a written task reads back as itself, and the forms the
// format allows (degrees, quaternions, joint angles) mean what they say.
#include <doctest/doctest.h>

#include <pcaprm/apps/grasp_profiles.hpp>
#include <pcaprm/apps/scene_file.hpp>
#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/apps/tx90_sah_checker.hpp>

#include "scene_compare.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <numbers>
#include <string>

#include <sys/stat.h>

using namespace pcaprm;

namespace {
void check_same_task(const tasks::task& a, const tasks::task& b) {
    CHECK(a.name == b.name);
    CHECK(a.base.position == b.base.position);
    CHECK(a.base.yaw == b.base.yaw);
    CHECK(a.init == b.init);
    CHECK(a.goal == b.goal);
    test::check_same_obstacles(a.obstacles, b.obstacles); // bit for bit, so FCL sees the same scene
}

nlohmann::json minimal_scene() {
    return nlohmann::json::parse(R"({
      "format": "pcaprm-scene/1", "name": "mine",
      "robot": {"model": "tx90-sah", "base": {"position": [0, 0, 0], "yaw_deg": 90}},
      "obstacles": [
        {"name": "ball", "shape": "sphere", "radius": 0.1, "pose": {"position": [1, 2, 3]}},
        {"name": "tilted", "shape": "box", "size": [0.1, 0.2, 0.3],
         "pose": {"position": [0, 1, 0], "rotation": {"quaternion_xyzw": [0, 0, 0.7071067811865476, 0.7071067811865476]}}},
        {"name": "leaning", "shape": "cylinder", "radius": 0.02, "height": 0.3,
         "pose": {"position": [0, 1, 1], "rotation": {"axis": [1, 0, 0], "angle_deg": 30}}}
      ],
      "query": {"init": {"controls": [0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5]},
                "goal": {"arm_deg": [0, 0, 90, 0, 45, 0], "hand": [0, 0.25, 0.5, 0.75, 1]}},
      "planner": {"profile": "paper", "settings": {"k_vs": 5, "delta_r": 0.2, "count_free_vs": true}}
    })");
}
} // namespace

TEST_CASE("the shipped task files read back as themselves through the writer") {
    const auto names = apps::shipped_task_names();
    CHECK(names.size() >= 4);
    for (const auto& name : names) {
        CAPTURE(name);
        const auto scene = apps::load_task_scene(name);
        CHECK(scene.task.name == name);
        CHECK_FALSE(scene.profile);
        CHECK(scene.settings.empty());
        const auto text = apps::scene_text(scene);
        const auto back = apps::parse_scene(nlohmann::json::parse(text), "written");
        check_same_task(back.task, scene.task);
        CHECK(apps::scene_text(back) == text); // the planner section too
        for (const auto& [name_of_profile, rows] : scene.profiles) {
            const std::string profile = name_of_profile; // (clang 14: no lambda captures a binding)
            CAPTURE(profile);
            REQUIRE(back.profiles.count(profile));
            CHECK(back.profiles.at(profile).settings == rows.settings);
            CHECK(back.profiles.at(profile).pca == rows.pca);
            CHECK(back.profiles.at(profile).baseline == rows.baseline);
        }
    }
}

TEST_CASE("the paper's task files are in the writer's form, and carry their reference") {
    for (const char* name : {"t-object", "t-object-three-cans", "yellow-can"}) {
        CAPTURE(std::string(name));
        std::ifstream in(apps::task_file(name));
        const std::string file((std::istreambuf_iterator<char>(in)), {});
        const auto scene = apps::load_task_scene(name);
        const auto& t = scene.task;
        CHECK(apps::scene_text(scene) == file); // regenerating them changes nothing
        CHECK_FALSE(scene.profiles.empty());    // their tunings of the profiles
        CHECK_FALSE(t.source.empty());
        CHECK_FALSE(t.goal_flange.isZero());
        CHECK(t.original_file.max_samples > 0);
    }
}

TEST_CASE("scene forms: degrees, quaternions, axis-angle, joint angles, planner settings") {
    const auto s = apps::parse_scene(minimal_scene(), "mine.json");
    CHECK(s.task.name == "mine");
    CHECK(s.task.base.yaw == doctest::Approx(std::numbers::pi / 2));
    REQUIRE(s.task.obstacles.size() == 3);
    CHECK(s.task.obstacles[0].kind == tasks::obstacle_kind::sphere);
    CHECK(s.task.obstacles[0].dims.x() == 0.1);
    // The quaternion is 90 deg about z: local x maps to world y.
    const Eigen::Vector3d x = s.task.obstacles[1].rotation() * Eigen::Vector3d::UnitX();
    CHECK((x - Eigen::Vector3d::UnitY()).norm() < 1e-12);
    CHECK(s.task.obstacles[2].angle == doctest::Approx(std::numbers::pi / 6));
    CHECK(s.task.obstacles[2].axis == Eigen::Vector3d::UnitX());
    // Joint angles in degrees become the controls that give them back.
    const auto q = robots::tx90_sah::arm_joints(s.task.goal);
    CHECK(q(2) == doctest::Approx(std::numbers::pi / 2));
    CHECK(q(4) == doctest::Approx(std::numbers::pi / 4));
    CHECK(s.task.goal(10) == 1.0);
    CHECK(s.profile == "paper");
    REQUIRE(s.settings.size() == 3);
    // Settings keep their values: applied on top of a profile they set what they say.
    auto o =
        apps::options_with_settings(apps::grasp_profile::paper, s, apps::sampler_kind::pca, {});
    CHECK(o.prm.k_vs == 5);
    CHECK(o.prm.delta_r == 0.2);
    CHECK(o.prm.count_free_vs);
}

TEST_CASE("scene errors name the file, the JSON pointer and the problem") {
    const auto fails_with = [](nlohmann::json j, const char* what) {
        CAPTURE(j.dump());
        CHECK_THROWS_WITH_AS((void)apps::parse_scene(j, "x.json"), doctest::Contains(what),
                             pcaprm::error);
    };
    auto j = minimal_scene();
    j["obstacles"][0]["radius"] = -1;
    fails_with(j, "x.json: /obstacles/0/radius: must be a finite number > 0");
    j = minimal_scene();
    j["obstacles"][2]["pose"]["rotation"]["angle"] = 1.0; // both angle and angle_deg
    fails_with(j, "x.json: /obstacles/2/pose/rotation: give exactly one of angle");
    j = minimal_scene();
    j["robot"]["model"] = "ur5";
    fails_with(j, "x.json: /robot/model: unknown robot");
    j = minimal_scene();
    j["query"]["goal"]["hand"][4] = 1.5;
    fails_with(j, "x.json: /query/goal/hand/4: 1.5");
    j = minimal_scene();
    j["planner"]["settings"]["colour"] = "red";
    fails_with(j, "x.json: /planner/settings/colour: unknown setting 'colour'");
    j = minimal_scene();
    j["planner"]["settings"]["k_vs"] = nlohmann::json::array();
    fails_with(j, "x.json: /planner/settings/k_vs: expected a number, a boolean or a string");
    j = minimal_scene();
    j["planner"]["profiles"]["fast"]["settings"]["k_vs"] = 5;
    fails_with(j, "x.json: /planner/profiles/fast: unknown profile 'fast' (strict, paper, "
                  "kautham-2013)");
    j = minimal_scene();
    j["planner"]["profiles"]["strict"]["gaussian"]["k_vs"] = 5;
    fails_with(j, "x.json: /planner/profiles/strict/gaussian: unknown field 'gaussian'");
    j = minimal_scene();
    j["planner"]["profiles"]["strict"]["baseline"] = 5;
    fails_with(j, "x.json: /planner/profiles/strict/baseline: expected an object of key: value");
    j = minimal_scene();
    j["planner"]["profiles"]["kautham-2013"]["pca"]["neighbours"] = 1e1; // an integer: 10
    CHECK(apps::parse_scene(j, "x.json").profiles.at("kautham-2013").pca ==
          std::vector<std::string>{"neighbours=10"});
}

TEST_CASE("a goal given as a wrist pose: the TX90 IK on the given branch or the nearest one") {
    const auto t = apps::load_task("yellow-can");
    const auto model = apps::make_tx90_sah(t);
    const Eigen::Isometry3d flange = model.flange_pose(t.goal);
    const Eigen::Quaterniond q(flange.linear());
    auto j = apps::to_scene_json(t);
    const auto wrist_goal = [&](nlohmann::ordered_json branch) {
        nlohmann::ordered_json w = {
            {"position",
             {flange.translation().x(), flange.translation().y(), flange.translation().z()}},
            {"rotation", {{"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}}}};
        if (!branch.is_null()) w["branch"] = branch;
        nlohmann::ordered_json hand = nlohmann::ordered_json::array();
        for (int i = 6; i < 11; ++i)
            hand.push_back(t.goal(i));
        j["query"]["goal"] = {{"wrist", w}, {"hand", hand}};
        return apps::parse_scene(nlohmann::json::parse(j.dump()), "wrist.json").task.goal;
    };
    const int branch = model.branch_of(t.goal).index();
    const auto given = wrist_goal(branch);
    CHECK((given - t.goal).cwiseAbs().maxCoeff() < 1e-9);
    // "nearest" (the default): the valid branch whose joints are nearest init's.
    const auto nearest = wrist_goal("nearest");
    CHECK(wrist_goal(nullptr) == nearest);
    CHECK((model.flange_pose(nearest).matrix() - flange.matrix()).cwiseAbs().maxCoeff() < 1e-9);
    const auto qi = robots::tx90_sah::arm_joints(t.init);
    const double d = (robots::tx90_sah::arm_joints(nearest) - qi).norm();
    const auto ik = robots::tx90::inverse_kinematics(flange, model.base);
    int valid = 0;
    for (int b = 0; b < robots::tx90::branch_count; ++b) {
        const auto br = robots::tx90::branch::from_index(b);
        if (!ik.valid(br)) continue;
        ++valid;
        const auto other = robots::tx90::solve_branch(flange, model.base, br, qi);
        REQUIRE(other.has_value());
        CHECK(d <= (*other - qi).norm() + 1e-12);
    }
    CHECK(valid >= 2); // a real choice
    // A branch without a solution within the limits is refused, naming the valid ones: at the
    // start's wrist pose, branch 3 puts joint 3 out of its limits.
    {
        const Eigen::Isometry3d at_init = model.flange_pose(t.init);
        const auto init_ik = robots::tx90::inverse_kinematics(at_init, model.base);
        REQUIRE_FALSE(init_ik.valid(robots::tx90::branch::from_index(3)));
        auto k = apps::to_scene_json(t);
        const Eigen::Quaterniond qi(at_init.linear());
        k["query"]["goal"] = {
            {"wrist",
             {{"position",
               {at_init.translation().x(), at_init.translation().y(), at_init.translation().z()}},
              {"rotation", {{"quaternion_xyzw", {qi.x(), qi.y(), qi.z(), qi.w()}}}},
              {"branch", 3}}},
            {"hand", {0.5, 0.5, 0.5, 0.5, 0.5}}};
        CHECK_THROWS_WITH_AS((void)apps::parse_scene(nlohmann::json::parse(k.dump()), "b3.json"),
                             "pcaprm: invalid parameter: b3.json: /query/goal/wrist/branch: branch "
                             "3 (shoulder front, q3 < 0, q5 < 0) has no solution within the joint "
                             "limits; valid branches: 0, 1, 2, 4, 5, 6, 7",
                             error);
    }
    // Errors: out of reach, a branch out of limits, "nearest" for init.
    j["query"]["goal"] = {{"wrist", {{"position", {5.0, 0.0, 0.5}}}},
                          {"hand", {0.5, 0.5, 0.5, 0.5, 0.5}}};
    CHECK_THROWS_WITH_AS((void)apps::parse_scene(nlohmann::json::parse(j.dump()), "far.json"),
                         "pcaprm: invalid parameter: far.json: /query/goal/wrist: pose "
                         "unreachable by the TX90 IK: the wrist centre is out of the arm's reach",
                         error);
    j["query"]["init"] = j["query"]["goal"];
    j["query"]["init"]["wrist"]["position"] = {-0.4, 0.9, 0.7};
    CHECK_THROWS_WITH_AS(
        (void)apps::parse_scene(nlohmann::json::parse(j.dump()), "init.json"),
        doctest::Contains("init.json: /query/init/wrist/branch: \"nearest\" means nearest init"),
        error);
}

TEST_CASE("mesh obstacles: OBJ next to the scene, scaled, written back as given") {
    const auto dir = std::filesystem::temp_directory_path() / "pcaprm_test_scene_mesh";
    std::filesystem::create_directories(dir / "meshes");
    std::ofstream(dir / "meshes" / "wedge.obj")
        << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    auto j = minimal_scene();
    j["obstacles"].push_back({{"name", "wedge"},
                              {"shape", "mesh"},
                              {"file", "meshes/wedge.obj"},
                              {"scale", 0.1},
                              {"pose", {{"position", {0.5, 0.5, 0.0}}}}});
    const auto file = (dir / "scene.json").string();
    std::ofstream(file) << j.dump();
    const auto s = apps::load_scene(file);
    const auto& o = s.task.obstacles.back();
    CHECK(o.kind == tasks::obstacle_kind::mesh);
    REQUIRE(o.mesh);
    CHECK(o.mesh->triangles.size() == 4);
    CHECK(o.mesh->upper() == Eigen::Vector3d(0.1, 0.1, 0.1));
    const auto back = apps::to_scene_json(s.task);
    CHECK(back["obstacles"].back()["file"] == "meshes/wedge.obj");
    CHECK(back["obstacles"].back()["scale"] == nlohmann::ordered_json({0.1, 0.1, 0.1}));
    // The checker sees it: a robot far away is free; the scene has one more shape.
    auto checker = apps::make_tx90_sah_checker(s.task);
    CHECK(checker.obstacle_count() == s.task.obstacles.size() + 1);
    // Missing, unreadable and malformed mesh files are named with the JSON pointer.
    j["obstacles"].back()["file"] = "meshes/none.obj";
    std::string message;
    try {
        (void)apps::parse_scene(j, file);
    } catch (const error& e) {
        message = e.what();
    }
    CHECK(message == "pcaprm: invalid parameter: " + file + ": /obstacles/3/file: " +
                         (dir / "meshes/none.obj").string() + ": mesh file missing or not a file");
}

// Issue 19, items 2-4: scene files are regular files of at most 64 MB, strict JSON with no key
// twice in an object, and geometry within 1e6 m (docs/errors.md, rows i1-i5, g1-g3).
namespace {
std::string load_error(const std::string& file) {
    try {
        (void)apps::load_scene(file);
    } catch (const error& e) {
        return e.what();
    }
    return "no error";
}
std::string parse_error(const nlohmann::json& j) {
    try {
        (void)apps::parse_scene(j, "x.json");
    } catch (const error& e) {
        return e.what();
    }
    return "no error";
}
} // namespace

TEST_CASE("scene file: a key twice in one object is refused by its JSON pointer") {
    const auto dir = std::filesystem::temp_directory_path() / "pcaprm_test_scene_duplicates";
    std::filesystem::create_directories(dir);
    const auto file = (dir / "dup.json").string();
    // "obstacles" twice, the second []: the parser kept the last one, a scene without obstacles.
    std::string text = minimal_scene().dump();
    text.insert(text.size() - 1, ", \"obstacles\": []");
    std::ofstream(file) << text;
    CHECK(load_error(file) == "pcaprm: invalid parameter: " + file +
                                  ": /obstacles: duplicate key 'obstacles' (a JSON object has "
                                  "each key once)");
    // Deeper: the pointer names the array index and the object; '/' and '~' are escaped.
    std::ofstream(file) << R"({"format": "pcaprm-scene/1", "obstacles": [{"name": "a"},
        {"name": "b", "pose": {"position": [0, 0, 0], "position": [1, 1, 1]}}]})";
    CHECK(load_error(file) == "pcaprm: invalid parameter: " + file +
                                  ": /obstacles/1/pose/position: duplicate key 'position' (a "
                                  "JSON object has each key once)");
    std::ofstream(file) << R"({"a": [[], [1, {"x/y~": 1, "x/y~": 2}]]})";
    CHECK(load_error(file) == "pcaprm: invalid parameter: " + file +
                                  ": /a/1/1/x~1y~0: duplicate key 'x/y~' (a JSON object has "
                                  "each key once)");
    // The same key in two objects is fine; a file without duplicates reads as before.
    std::ofstream(file) << minimal_scene().dump();
    const auto s = apps::load_scene(file);
    CHECK(s.task.obstacles.size() == 3);
    check_same_task(s.task, apps::parse_scene(minimal_scene(), file).task);
}

TEST_CASE("scene file: a FIFO, a device or a directory is refused by name, unopened") {
    const auto dir = std::filesystem::temp_directory_path() / "pcaprm_test_scene_fifo";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "meshes");
    const auto fifo = dir / "scene.json";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0); // no writer: opening it would block for ever
    CHECK(load_error(fifo.string()) ==
          "pcaprm: i/o error: " + fifo.string() +
              ": not a regular file (a FIFO): refusing to read the scene file");
    CHECK(load_error("/dev/zero") == "pcaprm: i/o error: /dev/zero: not a regular file (a "
                                     "character device): refusing to read the scene file");
    CHECK(load_error(dir.string()) ==
          "pcaprm: i/o error: " + dir.string() +
              ": not a regular file (a directory): refusing to read the scene file");
    // A mesh file that is a FIFO: named with the obstacle's pointer.
    const auto mesh_fifo = dir / "meshes" / "bowl.obj";
    REQUIRE(::mkfifo(mesh_fifo.c_str(), 0600) == 0);
    auto j = minimal_scene();
    j["obstacles"].push_back({{"name", "bowl"},
                              {"shape", "mesh"},
                              {"file", "meshes/bowl.obj"},
                              {"pose", {{"position", {0.5, 0.5, 0.0}}}}});
    try {
        (void)apps::parse_scene(j, (dir / "s.json").string());
        FAIL("a FIFO mesh was read");
    } catch (const error& e) {
        CHECK(std::string(e.what()) == "pcaprm: invalid parameter: " + (dir / "s.json").string() +
                                           ": /obstacles/3/file: " + mesh_fifo.string() +
                                           ": not a regular file (a FIFO): refusing to read the "
                                           "mesh file");
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("scene file: sizes, radii, positions and scales above 1e6 m are refused by pointer") {
    const std::string bound = " is above 1e6 in absolute value (the bound of lengths [m] and "
                              "scales)";
    auto j = minimal_scene();
    // A box of 1e300 around the robot: the checker's filter overflowed and never tested it.
    j["obstacles"][1]["size"] = {1e300, 1e300, 1e300};
    CHECK(parse_error(j) ==
          "pcaprm: invalid parameter: x.json: /obstacles/1/size/0: 1e+300" + bound);
    j = minimal_scene();
    j["obstacles"][0]["radius"] = 2e6;
    CHECK(parse_error(j) ==
          "pcaprm: invalid parameter: x.json: /obstacles/0/radius: 2e+06" + bound);
    j = minimal_scene();
    j["obstacles"][2]["height"] = 1e7;
    CHECK(parse_error(j) ==
          "pcaprm: invalid parameter: x.json: /obstacles/2/height: 1e+07" + bound);
    j = minimal_scene();
    j["obstacles"][2]["pose"]["position"][1] = -3e6;
    CHECK(parse_error(j) ==
          "pcaprm: invalid parameter: x.json: /obstacles/2/pose/position/1: -3e+06" + bound);
    j = minimal_scene();
    j["robot"]["base"]["position"][2] = 1e9;
    CHECK(parse_error(j) ==
          "pcaprm: invalid parameter: x.json: /robot/base/position/2: 1e+09" + bound);
    j = minimal_scene();
    j["obstacles"].push_back({{"name", "bowl"},
                              {"shape", "mesh"},
                              {"file", "meshes/bowl.obj"},
                              {"scale", {1, 1e7, 1}},
                              {"pose", {{"position", {0.5, 0.5, 0.0}}}}});
    CHECK(parse_error(j) ==
          "pcaprm: invalid parameter: x.json: /obstacles/3/scale/1: 1e+07" + bound);
    // At the bound: read.
    j = minimal_scene();
    j["obstacles"][1]["size"] = {1e6, 1e6, 1e6};
    j["obstacles"][1]["pose"]["position"] = {-1e6, 0, 1e6};
    const auto s = apps::parse_scene(j, "x.json");
    CHECK(s.task.obstacles[1].dims == Eigen::Vector3d::Constant(1e6));
}

TEST_CASE("scene file: a quaternion or an axis scaled by 1e200 is the same rotation") {
    // Their plain norm overflows to inf: the quaternion became zero ("no rotation") and the axis
    // a zero vector.
    const auto rotation_of = [](const nlohmann::json& rotation) {
        auto j = minimal_scene();
        j["obstacles"][1]["pose"]["rotation"] = rotation;
        return apps::parse_scene(j, "x.json").task.obstacles[1].rotation();
    };
    const double h = 0.7071067811865476;
    const Eigen::Matrix3d r = rotation_of({{"quaternion_xyzw", {0, 0, h, h}}});
    for (const double k : {1e200, 1e-200}) {
        CAPTURE(k);
        CHECK((rotation_of({{"quaternion_xyzw", {0, 0, k * h, k * h}}}) - r).norm() < 1e-12);
        CHECK((rotation_of({{"axis", {0, 0, k}}, {"angle_deg", 90}}) - r).norm() < 1e-12);
    }
    CHECK((r * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() < 1e-12);
    auto j = minimal_scene();
    j["obstacles"][1]["pose"]["rotation"] = {{"quaternion_xyzw", {0, 0, 0, 0}}};
    CHECK(parse_error(j) ==
          "pcaprm: invalid parameter: x.json: /obstacles/1/pose/rotation/quaternion_xyzw: must "
          "not be zero");
    j["obstacles"][1]["pose"]["rotation"] = {{"axis", {0, 0, 0}}, {"angle", 1}};
    CHECK(parse_error(j) ==
          "pcaprm: invalid parameter: x.json: /obstacles/1/pose/rotation/axis: must not be zero");
}
