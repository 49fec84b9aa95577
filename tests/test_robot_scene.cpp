// Scene files of URDF robots through the application layer (apps/robot_scene.hpp): the scene's
// allowed collisions (MoveIt's allowed collision matrix) and the writer's round trip, on the
// planar arm of tests/data/urdf and on the shipped Panda.
#include <doctest/doctest.h>

#include "pcaprm/apps/robot_planning.hpp"
#include "pcaprm/apps/robot_scene.hpp"
#include "pcaprm/apps/scene_file.hpp"
#include "scene_compare.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace apps = pcaprm::apps;
namespace fs = std::filesystem;
const fs::path source_dir = PCAPRM_SOURCE_DIR;

// A scene file's JSON, read as if it were the file `name` in `folder` (its relative paths start
// there).
apps::scene_file scene_in(const fs::path& folder, const nlohmann::json& j,
                          const std::string& name = "test-scene.json") {
    return apps::parse_scene(j, (folder / name).string());
}

nlohmann::json json_of(const fs::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

std::string message_of(const apps::scene_file& s) {
    try {
        (void)apps::load_robot_task(s);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

// The planar arm's start in collision with "hanging-block" (tests/data/bad_scenes).
nlohmann::json planar_start_in_collision() {
    return json_of(source_dir / "tests/data/bad_scenes/urdf_start_in_collision.json");
}

const fs::path bad_scenes = source_dir / "tests/data/bad_scenes";

// A JSON array of [name, name] pairs (a braced list of two-string lists would be a JSON object).
nlohmann::json pairs(const std::vector<std::array<std::string, 2>>& list) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& [x, y] : list)
        a.push_back(nlohmann::json::array({x, y}));
    return a;
}

// The link that carries the robot body named `shape`.
std::string link_of_shape(const pcaprm::robots::urdf_robot& r, std::string_view shape) {
    for (const auto& b : r.collision_bodies())
        if (b.shape.name == shape) return r.link_names()[b.link];
    FAIL("no body named " << shape);
    return {};
}

} // namespace

TEST_CASE("allowed collisions: a link with an obstacle is not tested, every other pair is "
          "(planar arm)") {
    auto j = planar_start_in_collision();
    {
        const auto task = apps::load_robot_task(scene_in(bad_scenes, j));
        auto checker = apps::make_robot_task_checker(task);
        REQUIRE_FALSE(checker.is_valid(task.init));
        const auto hit = checker.closest(task.init);
        CHECK_FALSE(hit.self);
        CHECK(hit.other_shape == "hanging-block");
    }
    // Allow every link with the block the start touches: the start is free.
    j["robot"]["allowed_collisions"] =
        pairs({{"link1", "hanging-block"}, {"hanging-block", "link2"}, {"link3", "hanging-block"}});
    const auto task = apps::load_robot_task(scene_in(bad_scenes, j));
    CHECK(task.allowed_obstacles.size() == 3);
    CHECK(task.allowed_self_pairs.empty());
    auto checker = apps::make_robot_task_checker(task);
    CHECK(checker.is_valid(task.init));
    // The other obstacles are still tested: the arm stretched into block-above-slot collides.
    auto plain = apps::make_robot_task_checker(
        apps::load_robot_task(scene_in(bad_scenes, planar_start_in_collision())));
    std::mt19937_64 rng(3);
    int compared = 0, colliding_elsewhere = 0;
    for (int k = 0; k < 2000; ++k) {
        Eigen::VectorXd q(3);
        for (Eigen::Index i = 0; i < 3; ++i)
            q[i] = std::uniform_real_distribution<double>(task.robot->lower()[i],
                                                          task.robot->upper()[i])(rng);
        const bool allowed_free = checker.is_valid(q);
        if (plain.is_valid(q)) {
            CHECK(allowed_free); // allowing pairs never makes a free configuration collide
            continue;
        }
        const auto hit = plain.closest(q);
        if (hit.self || hit.other_shape == "hanging-block") continue;
        ++compared;
        // A collision with another obstacle is still a collision.
        if (!allowed_free) ++colliding_elsewhere;
    }
    CHECK(compared > 50);
    CHECK(colliding_elsewhere == compared);
}

TEST_CASE("allowed collisions: a link pair drops that self pair only (Panda, folded arm)") {
    const fs::path examples = source_dir / "data/examples";
    auto j = json_of(examples / "panda-bookshelf.json");
    j["obstacles"] = nlohmann::json::array();
    const Eigen::VectorXd folded =
        (Eigen::VectorXd(7) << 0.0, 0.0, 0.0, -3.0, 0.0, 0.0, 0.0).finished();
    auto task = apps::load_robot_task(scene_in(examples, j));
    const std::size_t all = task.robot->self_collision_pairs().size();
    auto checker = apps::make_robot_task_checker(task);
    REQUIRE_FALSE(checker.is_valid(folded));
    // Allow the colliding pair, one at a time, until the folded arm is free: each allowed pair
    // removes exactly one self pair, and the pairs found are distinct.
    std::set<std::pair<std::string, std::string>> allowed;
    nlohmann::json list = nlohmann::json::array();
    for (int round = 0; round < 10 && !checker.is_valid(folded); ++round) {
        const auto hit = checker.closest(folded);
        REQUIRE(hit.self);
        const auto a = link_of_shape(*task.robot, hit.robot_shape);
        const auto b = link_of_shape(*task.robot, hit.other_shape);
        CHECK(allowed.insert(std::minmax(a, b)).second);
        list.push_back(nlohmann::json::array({a, b}));
        j["robot"]["allowed_collisions"] = list;
        task = apps::load_robot_task(scene_in(examples, j));
        CHECK(task.allowed_self_pairs.size() == allowed.size());
        CHECK(apps::checked_self_pairs(task).size() == all - allowed.size());
        checker = apps::make_robot_task_checker(task);
    }
    CHECK(checker.is_valid(folded));
    CHECK_FALSE(allowed.empty());
    CHECK(allowed.size() < all);
    // A link pair the robot does not check (adjacent links) changes nothing.
    j["robot"]["allowed_collisions"] = pairs({{"panda_link0", "panda_link1"}});
    task = apps::load_robot_task(scene_in(examples, j));
    CHECK(apps::checked_self_pairs(task).size() == all);
}

TEST_CASE("allowed collisions: bad pairs are refused by their JSON pointer") {
    const auto refused = [&](const nlohmann::json& allowed, const std::string& expected) {
        auto j = planar_start_in_collision();
        j["robot"]["allowed_collisions"] = allowed;
        std::string what;
        try {
            what = message_of(scene_in(bad_scenes, j, "bad.json"));
        } catch (const std::exception& e) { // refused while reading
            what = e.what();
        }
        CAPTURE(what);
        CHECK(what.find("bad.json: " + expected) != std::string::npos);
    };
    refused(pairs({{"link1", "no-such-thing"}}),
            "/robot/allowed_collisions/0/1: 'no-such-thing' is neither a link of the robot "
            "'planar_arm' nor an obstacle of the scene");
    refused(pairs({{"link1", "link2"}, {"slot-back", "hanging-block"}}),
            "/robot/allowed_collisions/1: two obstacles ('slot-back', 'hanging-block'): obstacles "
            "are never tested against each other");
    refused(pairs({{"link1", "link1"}}), "/robot/allowed_collisions/0: names 'link1' twice");
    refused(nlohmann::json::array({nlohmann::json::array({"link1"})}),
            "/robot/allowed_collisions/0: expected a pair [name, name]");
    refused(pairs({{"link1", ""}}), "/robot/allowed_collisions/0/1: must not be empty");
    refused(nlohmann::json::array({nlohmann::json::array({"link1", 3})}),
            "/robot/allowed_collisions/0/1: ");
    refused("link1", "/robot/allowed_collisions: expected an array of [name, name] pairs");
    // A name that is both a link and an obstacle is ambiguous.
    auto j = planar_start_in_collision();
    j["obstacles"][0]["name"] = "link3";
    j["robot"]["allowed_collisions"] = pairs({{"link1", "link3"}});
    CHECK(message_of(scene_in(bad_scenes, j, "bad.json"))
              .find("bad.json: /robot/allowed_collisions/0/1: 'link3' names both a link of the "
                    "robot and an obstacle") != std::string::npos);
}

TEST_CASE("scene writer: write -> read -> write is the same text and the same task, for every "
          "shipped scene (TX90 + SAH and URDF robots)") {
    std::vector<fs::path> files;
    for (const char* folder :
         {"data/tasks", "data/examples", "data/mbm/panda", "tests/data/scenes"})
        for (const auto& e : fs::directory_iterator(source_dir / folder))
            if (e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 30);
    int urdf = 0;
    for (const auto& f : files) {
        CAPTURE(f.string());
        const auto first = apps::load_scene(f.string());
        const std::string once = apps::scene_text(first);
        const auto name = f.filename().string();
        const auto back = scene_in(f.parent_path(), nlohmann::json::parse(once), name);
        const std::string twice = apps::scene_text(back);
        CHECK(twice == once);
        const auto again =
            apps::scene_text(scene_in(f.parent_path(), nlohmann::json::parse(twice), name));
        CHECK(again == twice);
        CHECK(back.urdf.has_value() == first.urdf.has_value());
        pcaprm::test::check_same_obstacles(first.task.obstacles, back.task.obstacles);
        if (!first.urdf) {
            CHECK(back.task.init == first.task.init);
            CHECK(back.task.goal == first.task.goal);
            continue;
        }
        ++urdf;
        CHECK(once.find("tx90-sah") == std::string::npos);
        const auto ta = apps::load_robot_task(first), tb = apps::load_robot_task(back);
        CHECK(ta.robot->name() == tb.robot->name());
        CHECK(ta.init == tb.init);
        CHECK(ta.goal == tb.goal);
        CHECK(ta.allowed_obstacles.size() == tb.allowed_obstacles.size());
        CHECK(ta.allowed_self_pairs.size() == tb.allowed_self_pairs.size());
        CHECK(back.settings == first.settings);
    }
    CHECK(urdf >= 20);
}

TEST_CASE("a URDF robot names the mesh files it read, each once (the inputs no output may "
          "overwrite)") {
    const fs::path examples = source_dir / "data/examples";
    const auto task =
        apps::load_robot_task(scene_in(examples, json_of(examples / "panda-bookshelf.json")));
    const auto& files = task.robot->mesh_files();
    std::set<const pcaprm::geometry::triangle_mesh*> meshes;
    for (const auto& b : task.robot->collision_bodies())
        if (b.shape.mesh) meshes.insert(b.shape.mesh.get());
    CHECK(files.size() == meshes.size()); // the fingers share one mesh
    CHECK(files.size() >= 9);
    std::set<fs::path> distinct;
    for (const auto& f : files) {
        CAPTURE(f.string());
        CHECK(fs::is_regular_file(f));
        CHECK(f.extension() == ".obj");
        distinct.insert(fs::weakly_canonical(f));
    }
    CHECK(distinct.size() == files.size());
    // A robot of primitives reads no mesh.
    CHECK(apps::load_robot_task(scene_in(bad_scenes, planar_start_in_collision(), "x.json"))
              .robot->mesh_files()
              .empty());
}
