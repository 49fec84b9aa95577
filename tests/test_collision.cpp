// The FCL checker (generic, on a synthetic sphere/capsule model with analytic distances), the
// TX90 + SAH primitives and the paper's task scenes.
#include "checker_threads.hpp"

#include <doctest/doctest.h>

#include "pcaprm/apps/task_files.hpp"
#include "pcaprm/apps/tx90_sah_checker.hpp"
#include "pcaprm/collision/fcl_checker.hpp"
#include "pcaprm/tasks/task.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace pcaprm;
using robots::tx90_sah;
using config = tx90_sah::configuration;

namespace {

// ---------------------------------------------------------------------------------------------
// A planar 2R arm: link 0 turns about z at the origin, link 1 about z at (l0, 0, 0) of link 0.
// Link 0 carries a capsule along its x axis from 0 to l0, link 1 a sphere at (l1, 0, 0).
struct planar_2r {
    using configuration = Eigen::Vector2d;
    static constexpr std::size_t link_count = 2;
    using frames_type = std::array<Eigen::Isometry3d, 2>;
    double l0 = 1.0;

    void link_frames(const configuration& q, frames_type& out) const noexcept {
        out[0] = Eigen::Isometry3d(Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitZ()));
        out[1] = out[0] * Eigen::Translation3d(l0, 0.0, 0.0) *
                 Eigen::AngleAxisd(q(1), Eigen::Vector3d::UnitZ());
    }
};

static_assert(collision::link_model<planar_2r>);
static_assert(collision::link_model<tx90_sah>);
static_assert(!collision::link_model<int>);
struct no_frames {
    using configuration = Eigen::Vector2d;
    static constexpr std::size_t link_count = 2;
    using frames_type = std::array<Eigen::Isometry3d, 2>;
};
static_assert(robots::has_link_count<no_frames> && !robots::has_link_frames<no_frames>);
static_assert(!collision::link_model<no_frames>);

constexpr double l1 = 0.6, capsule_r = 0.05, tip_r = 0.1;

struct ball {
    Eigen::Vector3d c;
    double r;
};

[[nodiscard]] double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& b) {
    const Eigen::Vector3d d = b - a;
    const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (p - (a + t * d)).norm();
}

[[nodiscard]] collision::fcl_checker<planar_2r> make_2r(const std::vector<ball>& obstacles) {
    Eigen::Isometry3d along_x = Eigen::Isometry3d::Identity();
    along_x.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
    along_x.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).matrix();
    std::vector<geometry::link_shape> shapes{
        {0, geometry::primitive::capsule(capsule_r, 1.0, along_x, "capsule")},
        {1, geometry::primitive::sphere(tip_r, Eigen::Vector3d(l1, 0.0, 0.0), "tip")},
    };
    std::vector<geometry::primitive> scene;
    for (const auto& b : obstacles)
        scene.push_back(geometry::primitive::sphere(b.r, b.c, "ball"));
    // Self pair: the tip can fold back onto the first link's capsule.
    return {planar_2r{}, shapes, scene, {{0, 1}}};
}

// Analytic clearance of the 2R model: capsule and tip vs balls, and tip vs capsule.
[[nodiscard]] double analytic_clearance(const Eigen::Vector2d& q, const std::vector<ball>& obs) {
    const Eigen::Vector3d elbow(std::cos(q(0)), std::sin(q(0)), 0.0);
    const Eigen::Vector3d tip =
        elbow + l1 * Eigen::Vector3d(std::cos(q(0) + q(1)), std::sin(q(0) + q(1)), 0.0);
    double d = point_segment_distance(tip, Eigen::Vector3d::Zero(), elbow) - capsule_r - tip_r;
    for (const auto& b : obs) {
        d = std::min(d,
                     point_segment_distance(b.c, Eigen::Vector3d::Zero(), elbow) - capsule_r - b.r);
        d = std::min(d, (tip - b.c).norm() - tip_r - b.r);
    }
    return d;
}

[[nodiscard]] config arm_straight_up() {
    // Controls of joint values 0 (q = lower + c (upper - lower)), neutral hand.
    config c;
    c << 0.5, 130.0 / 277.5, 0.5, 0.5, 115.0 / 255.0, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5;
    return c;
}

} // namespace

// ---------------------------------------------------------------------------------------------

TEST_CASE("generic checker agrees with analytic distances on a 2R sphere/capsule model") {
    const std::vector<ball> obs{{{0.0, 1.2, 0.0}, 0.25},
                                {{1.3, -0.4, 0.0}, 0.2},
                                {{-0.9, -0.9, 0.05}, 0.3},
                                {{0.4, 0.3, 0.12}, 0.05}};
    auto checker = make_2r(obs);
    CHECK(checker.robot_shape_count() == 2);
    CHECK(checker.obstacle_count() == 4);
    std::mt19937_64 rng(20130101);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
    int agree = 0, free = 0, n = 3000;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d q(angle(rng), angle(rng));
        const double d = analytic_clearance(q, obs);
        if (std::abs(d) < 1e-7) continue; // touching: either answer is right
        const bool valid = checker.is_valid(q);
        agree += (valid == (d > 0.0));
        free += valid;
        if (d > 0.0) {
            CHECK(checker.clearance(q) == doctest::Approx(d).epsilon(1e-6));
        } else {
            CHECK(checker.clearance(q) <= 1e-9);
        }
    }
    CHECK(agree == static_cast<int>(checker.checks()));
    MESSAGE("2R model: " << free << " free of " << checker.checks() << " checked");
    CHECK(free > 100);
    CHECK(static_cast<int>(checker.checks()) - free > 100);
}

TEST_CASE("checks() counts is_valid calls only; copies count on their own") {
    auto checker = make_2r({{{0.0, 1.2, 0.0}, 0.25}});
    CHECK(checker.checks() == 0);
    (void)checker.is_valid(Eigen::Vector2d(0.0, 0.0));
    (void)checker.is_valid(Eigen::Vector2d(std::numbers::pi / 2, 0.0));
    (void)checker.clearance(Eigen::Vector2d(0.0, 0.0));
    CHECK(checker.checks() == 2);
    auto copy = checker;
    (void)copy.is_valid(Eigen::Vector2d(0.0, 0.0));
    CHECK(copy.checks() == 3);
    CHECK(checker.checks() == 2);
    checker.reset_checks();
    CHECK(checker.checks() == 0);
}

TEST_CASE("checker rejects bad construction input") {
    using C = collision::fcl_checker<planar_2r>;
    const auto s = geometry::primitive::sphere(0.1, Eigen::Vector3d::Zero());
    // pcaprm::error like the rest of the library (it derives from std::invalid_argument).
    CHECK_THROWS_WITH_AS(C(planar_2r{}, {{2, s}}, {}, {}), doctest::Contains("link out of range"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(C(planar_2r{}, {{0, s}}, {}, {{1, 1}}),
                         doctest::Contains("bad self-collision link pair (1, 1)"), pcaprm::error);
    CHECK_THROWS_WITH_AS(C(planar_2r{}, {{0, s}}, {s}, {}, {{0, 1}}),
                         doctest::Contains("obstacle exclusion"), pcaprm::error);
    CHECK_THROWS_WITH_AS(
        C(planar_2r{}, {{0, geometry::primitive::sphere(-1.0, {0, 0, 0})}}, {}, {}),
        doctest::Contains("negative size"), pcaprm::error);
}

// ---------------------------------------------------------------------------------------------

TEST_CASE("load_task: the shipped task files by name, a clear error for any other name") {
    const auto names = apps::shipped_task_names();
    for (const char* paper : {"t-object", "t-object-three-cans", "yellow-can"})
        CHECK(std::find(names.begin(), names.end(), paper) != names.end());
    for (const auto& name : names)
        CHECK(apps::load_task(name).name == name);
    for (const char* bad : {"t_object", "", "yellow-can ", "../tasks/t-object", "T-OBJECT"}) {
        std::string message;
        try {
            (void)apps::load_task(bad);
        } catch (const pcaprm::error& e) {
            message = e.what();
        }
        CAPTURE(message);
        CHECK(message.find("unknown task '" + std::string(bad) + "'") != std::string::npos);
        CHECK(message.find("(shipped: t-object, ") != std::string::npos);
    }
}

TEST_CASE("task scenes match the Kautham files") {
    const auto find = [](const tasks::task& t, std::string_view n) {
        const auto it = std::find_if(t.obstacles.begin(), t.obstacles.end(),
                                     [&](const tasks::obstacle& o) { return o.name == n; });
        REQUIRE(it != t.obstacles.end());
        return *it;
    };
    const auto t = apps::load_task("t-object");
    CHECK(t.obstacles.size() == 12);
    CHECK(apps::load_task("t-object-three-cans").obstacles.size() == 13);
    const auto stem = find(t, "t-stem"), bar = find(t, "t-bar"), board = find(t, "shelf-board-1");
    CHECK(stem.kind == tasks::obstacle_kind::cylinder);
    // The stem (z 520..820) reaches into the bar (z 790..830) and stands on board 1 (top 517.5).
    CHECK(stem.centre.z() + stem.dims.z() / 2 == doctest::Approx(0.820));
    CHECK(bar.centre.z() - bar.dims.z() / 2 == doctest::Approx(0.790));
    CHECK(board.centre.z() + board.dims.z() / 2 == doctest::Approx(0.5175));
    // The shelf front (y = 1160 at its right corner x = -50) turns with the file's -1.03 deg yaw.
    const Eigen::Vector3d corner = board.pose() * (0.5 * Eigen::Vector3d(1.05, -0.38, 0.0));
    CHECK(corner.x() == doctest::Approx(-0.050).epsilon(1e-3));
    CHECK(corner.y() == doctest::Approx(1.160).epsilon(1e-3));
    const auto y = apps::load_task("yellow-can");
    CHECK(y.obstacles.size() == 10);
    CHECK(find(y, "stick").angle == doctest::Approx(35.0 * std::numbers::pi / 180.0));
    CHECK(find(y, "stick").axis == Eigen::Vector3d::UnitZ());
    CHECK(find(y, "table").centre.z() + find(y, "table").dims.z() / 2 == doctest::Approx(0.5));
    CHECK(find(y, "yellow-can").dims.x() == doctest::Approx(0.0317));
    CHECK(y.paper.delta_r == doctest::Approx(0.150));
    CHECK(y.original_file.delta_r == doctest::Approx(0.250));
}

TEST_CASE("task flange positions agree with the kinematic model (0.1 mm)") {
    for (const auto& name : apps::shipped_task_names()) {
        const auto t = apps::load_task(name);
        CAPTURE(name);
        const bool paper =
            name == "t-object" || name == "t-object-three-cans" || name == "yellow-can";
        if (!paper && t.goal_flange.isZero()) continue; // a file without reference wrists
        const auto robot = apps::make_tx90_sah(t);
        CHECK((robot.flange_position(t.init) - t.init_flange).norm() < 1e-4);
        CHECK((robot.flange_position(t.goal) - t.goal_flange).norm() < 1e-4);
    }
}

TEST_CASE("reference init and goal are free; the goal has a low clearance") {
    for (const auto& name : apps::shipped_task_names()) {
        const auto t = apps::load_task(name);
        auto checker = apps::make_tx90_sah_checker(t);
        CAPTURE(name);
        CHECK(checker.is_valid(t.init));
        CHECK(checker.is_valid(t.goal));
        const auto ci = checker.closest(t.init), cg = checker.closest(t.goal);
        MESSAGE(name << ": init clearance " << ci.distance * 1e3 << " mm (" << ci.robot_shape
                     << " - " << ci.other_shape << "), goal clearance " << cg.distance * 1e3
                     << " mm (" << cg.robot_shape << " - " << cg.other_shape << ")");
        CHECK(ci.distance > 0.005);
        CHECK(cg.distance > 0.001);
        CHECK(cg.distance < 0.025);
        // The goal's tightest spot is the grasp: hand vs the object, not the arm or self.
        CHECK_FALSE(cg.self);
        // Free under the lighter self-collision levels too.
        for (auto level : {robots::self_collision::arm_only, robots::self_collision::none}) {
            auto light = apps::make_tx90_sah_checker(t, level);
            CHECK(light.is_valid(t.init));
            CHECK(light.is_valid(t.goal));
        }
    }
}

TEST_CASE("obvious collisions with the scene are found") {
    const auto t = apps::load_task("t-object");
    auto checker = apps::make_tx90_sah_checker(t);
    // The hand closed further around the T: PMD C1 (control 7) to 1 drives the fingers into the
    // stem; PMD C3 (control 9) to 0 swings the thumb into it.
    config closed = t.goal;
    closed(7) = 1.0;
    CHECK_FALSE(checker.is_valid(closed));
    auto cp = checker.closest(closed);
    CHECK(cp.other_shape == "t-stem");
    CHECK(cp.distance <= 0.0);
    config thumb_in = t.goal;
    thumb_in(9) = 0.0;
    CHECK_FALSE(checker.is_valid(thumb_in));
    CHECK(checker.closest(thumb_in).other_shape == "t-stem");
    // The wrist pushed 3 cm further into the shelf, along the palm axis (same IK branch).
    Eigen::Isometry3d deeper = apps::make_tx90_sah(t).flange_pose(t.goal);
    deeper.translation() += 0.03 * deeper.linear().col(2);
    const auto robot = apps::make_tx90_sah(t);
    const auto pushed = robot.with_flange_pose(deeper, robot.branch_of(t.goal), t.goal);
    REQUIRE(pushed.has_value());
    CHECK_FALSE(checker.is_valid(*pushed));
    CHECK(checker.clearance(*pushed) <= 0.0);
    // The upper arm tipped forward and down (joint 2 at its limit): the arm goes into the floor.
    config down = t.init;
    down(1) = 1.0;
    down(2) = 0.5;
    CHECK_FALSE(checker.is_valid(down));
    cp = checker.closest(down);
    CHECK_FALSE(cp.self);
    CHECK(cp.distance < 0.0);
}

TEST_CASE("self-collisions are found: hand folded onto the forearm, thumb into the fingers") {
    auto checker = apps::make_tx90_sah_checker(apps::load_task("t-object"));
    config up = arm_straight_up();
    up.tail<5>() << 0.708, 0.5, 0.0, 0.5, 0.5; // the t-object init hand: free
    REQUIRE(checker.is_valid(up));
    CHECK(checker.clearance(up) > 0.0);
    // Wrist (joint 5) at either limit folds the hand back onto the forearm.
    for (double w : {0.0, 1.0}) {
        config folded = up;
        folded(4) = w;
        CAPTURE(w);
        CHECK_FALSE(checker.is_valid(folded));
        const auto cp = checker.closest(folded);
        CHECK(cp.self);
        CHECK(std::string(cp.other_shape).find("forearm") == 0);
        // Without hand-hand pairs the fold is still a self-collision (hand vs arm)...
        auto arm_only = apps::make_tx90_sah_checker(apps::load_task("t-object"),
                                                    robots::self_collision::arm_only);
        CHECK_FALSE(arm_only.is_valid(folded));
        // ...and without self pairs it is not a collision at all.
        auto none =
            apps::make_tx90_sah_checker(apps::load_task("t-object"), robots::self_collision::none);
        CHECK(none.is_valid(folded));
    }
    // All PMDs at 0 with the thumb fully opposed: thumb through the index finger.
    config fist = up;
    fist.tail<5>() << 1.0, 0.0, 0.0, 0.0, 0.0;
    CHECK_FALSE(checker.is_valid(fist));
    const auto cp = checker.closest(fist);
    CHECK(cp.self);
    CHECK(std::string(cp.robot_shape).find("thumb") == 0);
    auto none =
        apps::make_tx90_sah_checker(apps::load_task("t-object"), robots::self_collision::none);
    CHECK(none.is_valid(fist));
}

TEST_CASE("clearance sign matches is_valid on random configurations") {
    const auto t = apps::load_task("yellow-can");
    auto checker = apps::make_tx90_sah_checker(t);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int free = 0;
    for (int i = 0; i < 300; ++i) {
        config c;
        for (Eigen::Index k = 0; k < 11; ++k)
            c(k) = u(rng);
        const bool valid = checker.is_valid(c);
        const double d = checker.clearance(c);
        CAPTURE(i);
        if (valid) {
            CHECK(d > 0.0);
        } else {
            CHECK(d <= 0.0);
        }
        free += valid;
    }
    CHECK(checker.checks() == 300);
    MESSAGE("yellow-can: " << free << " of 300 uniform configurations free");
    CHECK(free > 10);
    CHECK(free < 290);
}

TEST_CASE("copies of the checker give the same answers on their own threads") {
    const auto t = apps::load_task("t-object");
    const auto prototype = apps::make_tx90_sah_checker(t);
    std::vector<config> cs(400);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0), du(-0.02, 0.02);
    for (auto& c : cs)
        for (Eigen::Index k = 0; k < 11; ++k)
            c(k) = std::clamp(t.goal(k) + du(rng), 0.0, 1.0);
    for (std::size_t i = 0; i < cs.size(); i += 2)
        for (Eigen::Index k = 0; k < 11; ++k)
            cs[i](k) = u(rng);
    auto serial_checker = prototype;
    std::vector<char> serial(cs.size());
    for (std::size_t i = 0; i < cs.size(); ++i)
        serial[i] = serial_checker.is_valid(cs[i]);
    const auto par = pcaprm_test::verdicts_on_two_threads(prototype, cs);
    CHECK(par[0] == serial);
    CHECK(par[1] == serial);
}
