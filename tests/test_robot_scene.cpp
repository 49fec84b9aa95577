// Scene files of URDF robots through the application layer (apps/robot_scene.hpp): the scene's
// allowed collisions (MoveIt's allowed collision matrix) and the writer's round trip, on the
// planar arm of tests/data/urdf and on the shipped Panda; the narrowness knob (apps/narrowing.hpp)
// on the planar arm, the Panda and the TX90 + SAH.
#include <doctest/doctest.h>

#include <fcl/narrowphase/distance.h>

#include "pcaprm/apps/narrowing.hpp"
#include "pcaprm/apps/robot_planning.hpp"
#include "pcaprm/apps/robot_scene.hpp"
#include "pcaprm/apps/scene_file.hpp"
#include "scene_compare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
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

// ---------------------------------------------------------------------------------------------
// The narrowness knob (issue 29)

namespace {

// What every narrowed scene must satisfy: the measured clearance in [c, c + tolerance]; growing
// once more by 2 tolerances brings it below c (the growth is the largest, not merely one that
// works); every grown obstacle is the original grown by the growth, every other one unchanged;
// the file's text reads back to the same text and the same record, and its numbers give the
// recorded clearance (obstacle_clearances: robot-obstacle pairs, FCL's exact tests).
void check_narrowed(const apps::scene_file& in, const apps::narrowed_scene& n, double c) {
    const auto& r = n.result;
    const apps::narrowing_options o{.clearance = c};
    CHECK(r.original > c);
    CHECK(r.clearance >= c);
    CHECK(r.clearance - c <= o.tolerance);
    CHECK(r.growth > 0.0);
    CHECK(r.growth <= r.original - c + 1e-9);
    REQUIRE(!r.grown.empty());
    const std::string text = apps::scene_text(n.scene);
    const auto back = apps::parse_scene(nlohmann::json::parse(text), in.file);
    CHECK(apps::scene_text(back) == text);
    CHECK(back.narrowing == n.scene.narrowing);
    CHECK(back.narrowing.at("clearance").get<double>() == r.clearance);
    CHECK(back.narrowing.at("target").get<double>() == c);
    const auto again = apps::obstacle_clearances(back);
    CHECK(std::abs(again.goal - r.clearance) <= 1e-12);
    CHECK(again.init > 0.0);
    CHECK(std::abs(apps::obstacle_clearances(in).goal - r.original) <= 1e-12);
    auto more = back;
    for (std::size_t k = 0; k < more.task.obstacles.size(); ++k) {
        const auto& name = in.task.obstacles[k].name;
        const bool grown = std::find(r.grown.begin(), r.grown.end(), name) != r.grown.end();
        CAPTURE(name);
        const auto expect =
            grown ? apps::grown_obstacle(in.task.obstacles[k], r.growth) : in.task.obstacles[k];
        CHECK((n.scene.task.obstacles[k].dims - expect.dims).norm() == 0.0);
        CHECK(n.scene.task.obstacles[k].centre == in.task.obstacles[k].centre);
        if (grown)
            more.task.obstacles[k] =
                apps::grown_obstacle(in.task.obstacles[k], r.growth + 2 * o.tolerance);
    }
    CHECK(apps::obstacle_clearances(more).goal < c);
}

std::string narrowing_error(const apps::scene_file& s, const apps::narrowing_options& o) {
    try {
        (void)apps::narrow_scene(s, o, s.file);
    } catch (const pcaprm::error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST_CASE("narrowing: the goal's clearance becomes the target on the planar arm and the Panda "
          "(URDF robots), the largest growth that keeps it") {
    for (const auto& fc : {std::pair{"tests/data/scenes/planar-arm-slot.json", 0.01},
                           std::pair{"tests/data/scenes/planar-arm-slot.json", 0.002},
                           std::pair{"data/mbm/panda/cage-0001.json", 0.002},
                           std::pair{"data/mbm/panda/bookshelf_thin-0002.json", 0.0005}}) {
        const std::string file = fc.first; // not a structured binding: CAPTURE's lambda
        const double c = fc.second;        // cannot capture one in clang 14
        CAPTURE(file);
        CAPTURE(c);
        const auto s = apps::load_scene((source_dir / file).string());
        const auto n = apps::narrow_scene(s, {.clearance = c}, file);
        check_narrowed(s, n, c);
        const auto t = apps::load_robot_task(n.scene);
        // The planner's strict checker (every self pair too) still calls both ends free.
        auto strict = apps::make_robot_task_checker(t, pcaprm::collision::narrow_phase::fcl);
        CHECK(strict.is_valid(t.init));
        CHECK(strict.is_valid(t.goal));
    }
    // A narrower target grows more.
    const auto s =
        apps::load_scene((source_dir / "tests/data/scenes/planar-arm-slot.json").string());
    CHECK(apps::narrow_scene(s, {.clearance = 0.002}, "x").result.growth >
          apps::narrow_scene(s, {.clearance = 0.01}, "x").result.growth);
}

TEST_CASE("narrowing: a shipped TX90 + SAH task's grasp pocket, to 1 mm") {
    const auto s = apps::load_scene((source_dir / "data/tasks/t-object.json").string());
    const auto n = apps::narrow_scene(s, {.clearance = 0.001}, "task t-object");
    check_narrowed(s, n, 0.001);
    CHECK(n.scene.task.name == "t-object-c1mm");
}

TEST_CASE("narrowing: a grown obstacle holds the original's points within d (its Minkowski sum "
          "with a ball), so the clearance falls at least as fast as the growth") {
    using pcaprm::geometry::shape_kind;
    using pcaprm::tasks::obstacle;
    std::mt19937_64 rng(29);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto point = std::make_shared<fcl::Sphered>(1e-9);
    int tested = 0;
    for (const auto kind :
         {shape_kind::box, shape_kind::cylinder, shape_kind::capsule, shape_kind::sphere}) {
        obstacle o;
        o.kind = kind;
        o.dims = Eigen::Vector3d(0.1, 0.2, 0.3);
        o.centre = Eigen::Vector3d(0.05, -0.02, 0.1);
        o.axis = Eigen::Vector3d(1, 2, 3).normalized();
        o.angle = 0.7;
        for (const double d : {0.001, 0.02, 0.1}) {
            const auto g = apps::grown_obstacle(o, d);
            const auto a = pcaprm::tasks::scene_primitives({o}).front();
            const auto b = pcaprm::tasks::scene_primitives({g}).front();
            const auto ga = pcaprm::collision::fcl_detail::make_geometry(a);
            const auto gb = pcaprm::collision::fcl_detail::make_geometry(b);
            for (int i = 0; i < 200; ++i) {
                fcl::Transform3d at = fcl::Transform3d::Identity();
                at.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.6;
                fcl::DistanceRequestd req;
                fcl::DistanceResultd ra, rb;
                const double x = fcl::distance(point.get(), at, ga.get(), a.pose, req, ra);
                const double y = fcl::distance(point.get(), at, gb.get(), b.pose, req, rb);
                if (x < d) continue; // inside the grown shape: nothing to compare
                CAPTURE(static_cast<int>(kind));
                CAPTURE(d);
                CHECK(y <= x - d + 1e-6);
                ++tested;
            }
        }
    }
    CHECK(tested > 1000);
}

TEST_CASE("narrowing: bad input is refused by name (docs/errors.md w1-w6)") {
    const auto slot =
        apps::load_scene((source_dir / "tests/data/scenes/planar-arm-slot.json").string());
    CHECK(narrowing_error(slot, {.clearance = -0.001})
              .find("--clearance: must be a finite number > 0") != std::string::npos);
    CHECK(narrowing_error(slot, {.clearance = std::numeric_limits<double>::quiet_NaN()})
              .find("--clearance: must be a finite number > 0") != std::string::npos);
    CHECK(narrowing_error(slot, {.clearance = 0.0}).find("--clearance: must be") !=
          std::string::npos);
    CHECK(narrowing_error(slot, {.clearance = 0.03})
              .find("--clearance: 0.03 m is larger than the goal's clearance in") !=
          std::string::npos);
    CHECK(narrowing_error(slot, {.clearance = 0.005, .near = 0.001})
              .find("no obstacle to grow within --near 0.001 m of the robot at the goal (its "
                    "clearance is 0.02 m)") != std::string::npos);
    auto empty = slot;
    empty.task.obstacles.clear();
    CHECK(narrowing_error(empty, {.clearance = 0.005})
              .find("/obstacles: no obstacle near the goal") != std::string::npos);
    const auto by_slot = apps::load_scene(
        (source_dir / "tests/data/scenes/narrowing/planar-arm-start-by-slot.json").string());
    CHECK(narrowing_error(by_slot, {.clearance = 0.001})
              .find("/query/init: in collision after growing the obstacles near the goal by "
                    "0.019 m (to a goal clearance of 0.001 m): robot body 'link3' with obstacle "
                    "'block-above-slot'") != std::string::npos);
}
