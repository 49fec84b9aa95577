// Scene and query files (pcaprm/apps/scene_file.hpp, docs/scene-format.md): the shipped task files
// are the built-in tasks bit for bit, a written task reads back as itself, and the forms the
// format allows (degrees, quaternions, joint angles) mean what they say.
#include <doctest/doctest.h>

#include <pcaprm/apps/scene_file.hpp>

#include <numbers>
#include <string>

using namespace pcaprm;

namespace {
void check_same_task(const tasks::task& a, const tasks::task& b) {
    CHECK(a.name == b.name);
    CHECK(a.base.position == b.base.position);
    CHECK(a.base.yaw == b.base.yaw);
    CHECK(a.init == b.init);
    CHECK(a.goal == b.goal);
    REQUIRE(a.obstacles.size() == b.obstacles.size());
    for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
        const auto &x = a.obstacles[i], &y = b.obstacles[i];
        CAPTURE(x.name);
        CHECK(x.name == y.name);
        CHECK(x.kind == y.kind);
        CHECK(x.dims == y.dims);
        CHECK(x.centre == y.centre);
        CHECK(x.axis == y.axis);
        CHECK(x.angle == y.angle);
        CHECK(x.pose().matrix() == y.pose().matrix()); // bit for bit, so FCL sees the same scene
    }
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

TEST_CASE("the shipped task files are the built-in tasks, bit for bit") {
    for (const auto name : tasks::task_names) {
        CAPTURE(std::string(name));
        const auto file =
            std::string(PCAPRM_SOURCE_DIR) + "/data/tasks/" + std::string(name) + ".json";
        const auto scene = apps::load_scene(file);
        check_same_task(scene.task, *tasks::task_by_name(name));
        CHECK_FALSE(scene.profile);
        CHECK(scene.settings.empty());
    }
}

TEST_CASE("a task written as a scene file reads back as itself") {
    for (const auto name : tasks::task_names) {
        CAPTURE(std::string(name));
        const auto t = *tasks::task_by_name(name);
        const auto text = apps::scene_text(t);
        check_same_task(apps::parse_scene(nlohmann::json::parse(text), "written").task, t);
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
    auto o = apps::options_with_settings(apps::grasp_profile::paper, s.task,
                                         apps::sampler_kind::pca, s.settings);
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
}
