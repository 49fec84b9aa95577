// The FCL checker's broad phase (issue 19, item 6): the static AABB tree over the obstacles
// yields exactly the boxes a linear scan finds, and is_valid (through the tree) gives the verdict
// of is_valid_brute_force (every robot-obstacle pair) on scenes of 0 to 1,000 obstacles, near
// and far, touching, containing the robot, with exclusions; far obstacles change nothing.
#include "checker_threads.hpp"

#include <doctest/doctest.h>

#include "pcaprm/apps/task_files.hpp"
#include "pcaprm/apps/tx90_sah_checker.hpp"
#include "pcaprm/collision/fcl_checker.hpp"
#include "pcaprm/collision/robot_checker.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace pcaprm;

namespace {

struct box3 {
    Eigen::Vector3d lo, hi;
};

[[nodiscard]] bool overlap(const box3& a, const box3& b) {
    return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
}

[[nodiscard]] box3 random_box(std::mt19937_64& rng, double spread, double max_side) {
    std::uniform_real_distribution<double> c(-spread, spread), s(0.0, max_side);
    const Eigen::Vector3d centre(c(rng), c(rng), c(rng));
    const Eigen::Vector3d half(s(rng), s(rng), s(rng));
    return {centre - half, centre + half};
}

// The planar 2R arm of test_collision.cpp: link 0 turns about z at the origin and carries a
// capsule along x (0 to 1, radius 0.05), link 1 turns about z at (1, 0, 0) and carries a sphere
// of radius 0.1 at (0.6, 0, 0).
struct planar_2r {
    using configuration = Eigen::Vector2d;
    static constexpr std::size_t link_count = 2;
    using frames_type = std::array<Eigen::Isometry3d, 2>;

    void link_frames(const configuration& q, frames_type& out) const noexcept {
        out[0] = Eigen::Isometry3d(Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitZ()));
        out[1] = out[0] * Eigen::Translation3d(1.0, 0.0, 0.0) *
                 Eigen::AngleAxisd(q(1), Eigen::Vector3d::UnitZ());
    }
};

constexpr double tip_r = 0.1;

[[nodiscard]] Eigen::Vector3d tip_of(const Eigen::Vector2d& q) {
    return Eigen::Vector3d(std::cos(q(0)), std::sin(q(0)), 0.0) +
           0.6 * Eigen::Vector3d(std::cos(q(0) + q(1)), std::sin(q(0) + q(1)), 0.0);
}

using checker_2r = collision::fcl_checker<planar_2r>;

[[nodiscard]] checker_2r make_2r(const std::vector<geometry::primitive>& scene,
                                 const std::vector<geometry::obstacle_exclusion>& ex = {}) {
    Eigen::Isometry3d along_x = Eigen::Isometry3d::Identity();
    along_x.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
    along_x.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).matrix();
    std::vector<geometry::link_shape> shapes{
        {0, geometry::primitive::capsule(0.05, 1.0, along_x, "capsule")},
        {1, geometry::primitive::sphere(tip_r, Eigen::Vector3d(0.6, 0.0, 0.0), "tip")},
    };
    return {planar_2r{}, shapes, scene, {{0, 1}}, ex};
}

[[nodiscard]] Eigen::Isometry3d random_pose(std::mt19937_64& rng, const Eigen::Vector3d& centre,
                                            double spread) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().matrix();
    t.translation() = centre + spread * Eigen::Vector3d(u(rng), u(rng), 0.2 * u(rng));
    return t;
}

// n random obstacles (boxes, spheres, cylinders, capsules; half-sizes in [0.01, max_half])
// around `centre`.
[[nodiscard]] std::vector<geometry::primitive> random_obstacles(std::size_t n,
                                                                const Eigen::Vector3d& centre,
                                                                double spread, std::uint64_t seed,
                                                                double max_half = 0.1) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> s(0.01, max_half);
    std::vector<geometry::primitive> out;
    for (std::size_t k = 0; k < n; ++k) {
        const auto pose = random_pose(rng, centre, spread);
        std::string name = "o"; // piece by piece: GCC 12's -Wrestrict false positive
        name += std::to_string(k);
        switch (k % 4) {
        case 0:
            out.push_back(geometry::primitive::box(
                Eigen::Vector3d(2 * s(rng), 2 * s(rng), 2 * s(rng)), pose, name));
            break;
        case 1:
            out.push_back(geometry::primitive::sphere(s(rng), pose.translation(), name));
            break;
        case 2:
            out.push_back(geometry::primitive::cylinder(s(rng), 2 * s(rng), pose, name));
            break;
        default:
            out.push_back(geometry::primitive::capsule(s(rng), 2 * s(rng), pose, name));
            break;
        }
    }
    return out;
}

struct verdicts {
    int n = 0, colliding = 0, disagree = 0;
};

// is_valid against is_valid_brute_force, each on its own copy (so neither's memo helps the
// other), on n random 2R configurations.
[[nodiscard]] verdicts compare_2r(const checker_2r& prototype, int n, std::uint64_t seed) {
    auto broad = prototype, brute = prototype;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
    verdicts v;
    for (int k = 0; k < n; ++k) {
        const Eigen::Vector2d q(angle(rng), angle(rng));
        const bool a = broad.is_valid(q), b = brute.is_valid_brute_force(q);
        v.disagree += a != b;
        v.colliding += !b;
        ++v.n;
    }
    CHECK(broad.checks() == static_cast<std::size_t>(n));
    CHECK(brute.checks() == static_cast<std::size_t>(n));
    return v;
}

} // namespace

// ---------------------------------------------------------------------------------------------

TEST_CASE("static_aabb_tree: a query yields exactly the boxes a linear scan finds, touching ones "
          "included") {
    using tree = collision::fcl_detail::static_aabb_tree;
    std::mt19937_64 rng(190601);
    for (const std::size_t n : {0U, 1U, 10U, 1000U, 5000U}) {
        CAPTURE(n);
        std::vector<box3> boxes;
        for (std::size_t k = 0; k < n; ++k)
            boxes.push_back(random_box(rng, 5.0, 0.5));
        // Duplicates and boxes with one shared centre: the split must still terminate.
        if (n >= 10) {
            boxes[1] = boxes[0];
            boxes[2] = boxes[0];
        }
        // Centres at 2^-k: a middle split peels off one box per level, down to max_depth.
        if (n == 1000)
            for (std::size_t k = 0; k < 200; ++k) {
                const Eigen::Vector3d c(std::ldexp(1.0, -static_cast<int>(k)), 0.0, 0.0);
                boxes[k] = {c - Eigen::Vector3d::Constant(1e-3),
                            c + Eigen::Vector3d::Constant(1e-3)};
            }
        const tree t(boxes);
        CHECK(t.size() == n);
        CHECK(t.empty() == (n == 0));
        int queries = 0, hits = 0, touching = 0;
        std::vector<std::uint32_t> found;
        for (int q = 0; q < 20000; ++q) {
            box3 query = random_box(rng, 5.5, 1.0);
            // Every 4th query touches a box exactly: its lower corner is the box's upper one on
            // one axis (or the other way round).
            if (n > 0 && q % 4 == 0) {
                const auto& b = boxes[static_cast<std::size_t>(q) % n];
                const int axis = q % 3;
                if (q % 8 == 0) {
                    query.lo(axis) = b.hi(axis);
                    query.hi(axis) = b.hi(axis) + 0.3;
                } else {
                    query.hi(axis) = b.lo(axis);
                    query.lo(axis) = b.lo(axis) - 0.3;
                }
                for (int other = 0; other < 3; ++other)
                    if (other != axis) {
                        query.lo(other) = b.lo(other) - 0.1;
                        query.hi(other) = b.hi(other) + 0.1;
                    }
                ++touching;
            }
            found.clear();
            const auto none = t.find(query.lo, query.hi, [&](std::uint32_t k) {
                found.push_back(k);
                return false;
            });
            CHECK(none == tree::none);
            std::sort(found.begin(), found.end());
            std::vector<std::uint32_t> expected;
            for (std::size_t k = 0; k < n; ++k)
                if (overlap(query, boxes[k])) expected.push_back(static_cast<std::uint32_t>(k));
            CHECK(found == expected);
            hits += !expected.empty();
            ++queries;
        }
        MESSAGE(n << " boxes: " << hits << " of " << queries << " queries overlap some box ("
                  << touching << " touching one exactly)");
        if (n >= 10) {
            // Both outcomes are exercised.
            CHECK(hits > queries / 10);
            CHECK(hits < queries);
        }
    }
}

TEST_CASE("static_aabb_tree: find stops at the first box f accepts; NaN boxes overlap nothing") {
    using tree = collision::fcl_detail::static_aabb_tree;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<box3> boxes{{{0, 0, 0}, {1, 1, 1}},
                            {{nan, 0, 0}, {1, 1, 1}},
                            {{0.5, 0.5, 0.5}, {2, 2, 2}},
                            {{5, 5, 5}, {6, 6, 6}}};
    const tree t(boxes);
    CHECK(t.size() == 3); // the NaN box is left out: no comparison with it is ever true
    int calls = 0;
    const auto k = t.find(Eigen::Vector3d(0.6, 0.6, 0.6), Eigen::Vector3d(0.7, 0.7, 0.7),
                          [&](std::uint32_t) { return ++calls, true; });
    CHECK(calls == 1);
    CHECK((k == 0 || k == 2));
    CHECK(t.find(Eigen::Vector3d(3, 3, 3), Eigen::Vector3d(4, 4, 4),
                 [](std::uint32_t) { return true; }) == tree::none);
    CHECK(t.find(Eigen::Vector3d::Constant(nan), Eigen::Vector3d::Constant(nan),
                 [](std::uint32_t) { return true; }) == tree::none);
}

TEST_CASE("broad phase: the 2R verdict equals brute force on 0, 1, 10 and 1,000 obstacles, near "
          "and far (20,000 configurations each)") {
    constexpr int n = 20000;
    const Eigen::Vector3d here(0.0, 0.0, 0.0), far(50.0, 0.0, 0.0);
    struct scene_case {
        const char* name;
        std::vector<geometry::primitive> scene;
        bool expect_collisions;
    };
    std::vector<scene_case> cases;
    cases.push_back({"no obstacles", {}, false});
    cases.push_back({"1 near", {geometry::primitive::sphere(0.3, {0.0, 1.2, 0.0}, "b")}, true});
    cases.push_back({"10 near", random_obstacles(10, here, 1.6, 1), true});
    cases.push_back({"1000 near", random_obstacles(1000, here, 4.0, 2, 0.03), true});
    cases.push_back({"1 far", random_obstacles(1, far, 5.0, 3), false});
    cases.push_back({"1000 far", random_obstacles(1000, far, 5.0, 4), false});
    auto mixed = random_obstacles(10, here, 1.6, 1);
    for (auto& p : random_obstacles(1000, far, 5.0, 4))
        mixed.push_back(std::move(p));
    cases.push_back({"10 near + 1000 far", mixed, true});
    std::uint64_t seed = 100;
    for (const auto& c : cases) {
        CAPTURE(c.name);
        const auto checker = make_2r(c.scene);
        CHECK(checker.obstacle_count() == c.scene.size());
        CHECK(checker.pair_count() == 2 * c.scene.size() + 1);
        const auto v = compare_2r(checker, n, ++seed);
        MESSAGE(std::string(c.name) << ": " << v.colliding << " of " << v.n << " colliding, "
                                    << v.disagree << " disagreements");
        CHECK(v.disagree == 0);
        if (c.expect_collisions) {
            // A good fraction each way, so an always-true or always-false broad phase fails.
            CHECK(v.colliding > n / 20);
            CHECK(v.colliding < n - n / 20);
        } else {
            // Only the self pair (the tip folded onto the capsule) can collide.
            CHECK(v.colliding < n / 4);
        }
    }
}

TEST_CASE("broad phase: obstacles exactly touching the robot give the brute-force verdict") {
    // Spheres at exactly tip_r + r from the tip at 64 random configurations, and boxes whose
    // faces lie on the capsule's AABB at q = 0; configurations at and within 1e-6 rad of those.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi),
        dir(-1.0, 1.0), tiny(-1e-6, 1e-6);
    std::vector<geometry::primitive> scene;
    std::vector<Eigen::Vector2d> at;
    for (int k = 0; k < 64; ++k) {
        const Eigen::Vector2d q(angle(rng), angle(rng));
        Eigen::Vector3d u(dir(rng), dir(rng), dir(rng));
        u.normalize();
        const double r = 0.02 + 0.001 * k;
        scene.push_back(geometry::primitive::sphere(r, tip_of(q) + (tip_r + r) * u, "touching"));
        at.push_back(q);
    }
    for (const double y : {0.1, -0.1}) { // the capsule spans y in [-0.05, 0.05] at q = 0
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translation() = Eigen::Vector3d(0.5, y, 0.0);
        scene.push_back(geometry::primitive::box(Eigen::Vector3d(0.2, 0.1, 0.1), t, "face"));
    }
    at.push_back(Eigen::Vector2d(0.0, 0.0));
    auto broad = make_2r(scene), brute = broad;
    int n = 0, colliding = 0, disagree = 0;
    for (int k = 0; k < 20000; ++k) {
        Eigen::Vector2d q = at[static_cast<std::size_t>(k) % at.size()];
        if (k >= static_cast<int>(at.size())) q += Eigen::Vector2d(tiny(rng), tiny(rng));
        const bool a = broad.is_valid(q), b = brute.is_valid_brute_force(q);
        disagree += a != b;
        colliding += !b;
        ++n;
    }
    MESSAGE("touching: " << colliding << " of " << n << " colliding");
    CHECK(disagree == 0);
    // At the touching configurations both sides of contact occur.
    CHECK(colliding > 0);
    CHECK(colliding < n);
}

TEST_CASE("broad phase: one huge obstacle containing the robot collides everywhere, as brute "
          "force says; an excluded one nowhere") {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    const std::vector<geometry::primitive> scene{
        geometry::primitive::box(Eigen::Vector3d::Constant(100.0), t, "huge")};
    const auto v = compare_2r(make_2r(scene), 20000, 5);
    CHECK(v.disagree == 0);
    CHECK(v.colliding == v.n);
    // Excluded from both links: the only collisions left are the self pair's.
    const auto ex = make_2r(scene, {{0, 0}, {1, 0}, {1, 0}});
    CHECK(ex.pair_count() == 1);
    const auto w = compare_2r(ex, 20000, 6);
    CHECK(w.disagree == 0);
    CHECK(w.colliding < w.n / 4);
    // Excluded from the tip's link only: the capsule still hits it.
    const auto half = make_2r(scene, {{1, 0}});
    CHECK(half.pair_count() == 2);
    const auto h = compare_2r(half, 20000, 7);
    CHECK(h.disagree == 0);
    CHECK(h.colliding == h.n);
}

TEST_CASE("broad phase: the TX90 + SAH in t-object with 1,000 extra obstacles near and far "
          "agrees with brute force on 20,000 configurations") {
    const auto t = apps::load_task("t-object");
    const auto model = apps::make_tx90_sah(t);
    auto scene = tasks::scene_primitives(t.obstacles);
    auto plain = collision::make_robot_checker(model, scene, robots::tx90_sah_self_pairs());
    // Around the robot's workspace (its base at (-0.32, 0.43, 0)) and 50 m away.
    for (auto& p : random_obstacles(250, Eigen::Vector3d(-0.4, 0.8, 0.8), 2.5, 11, 0.02))
        scene.push_back(std::move(p));
    for (auto& p : random_obstacles(750, Eigen::Vector3d(50.0, 0.0, 0.0), 5.0, 12))
        scene.push_back(std::move(p));
    const auto prototype =
        collision::make_robot_checker(model, scene, robots::tx90_sah_self_pairs());
    auto broad = prototype, brute = prototype;
    std::mt19937_64 rng(190602);
    std::uniform_real_distribution<double> u(0.0, 1.0), du(-0.02, 0.02), dv(-0.1, 0.1);
    int n = 0, colliding = 0, disagree = 0, added = 0;
    for (int k = 0; k < 20000; ++k) {
        // Uniform, near the goal, near the start (where the planner spends its checks).
        robots::tx90_sah::configuration c;
        for (Eigen::Index i = 0; i < c.size(); ++i)
            c(i) = k % 3 == 0   ? u(rng)
                   : k % 3 == 1 ? std::clamp(t.goal(i) + du(rng), 0.0, 1.0)
                                : std::clamp(t.init(i) + dv(rng), 0.0, 1.0);
        const bool a = broad.is_valid(c), b = brute.is_valid_brute_force(c);
        disagree += a != b;
        colliding += !b;
        added += !b && plain.is_valid(c); // hits only the added obstacles
        ++n;
    }
    MESSAGE("t-object + 1000: " << colliding << " of " << n << " colliding, " << added
                                << " only with the added obstacles");
    CHECK(disagree == 0);
    CHECK(colliding > n / 10);
    CHECK(colliding < n - n / 20);
    CHECK(added > n / 100);
}

TEST_CASE("broad phase: 5,000 far obstacles change no verdict and no closest pair of t-object") {
    const auto t = apps::load_task("t-object");
    const auto model = apps::make_tx90_sah(t);
    auto scene = tasks::scene_primitives(t.obstacles);
    auto plain = collision::make_robot_checker(model, scene, robots::tx90_sah_self_pairs());
    for (auto& p : random_obstacles(5000, Eigen::Vector3d(50.0, 0.0, 0.0), 5.0, 13))
        scene.push_back(std::move(p));
    const auto prototype =
        collision::make_robot_checker(model, scene, robots::tx90_sah_self_pairs());
    CHECK(prototype.obstacle_count() == plain.obstacle_count() + 5000);
    CHECK(prototype.pair_count() == plain.pair_count() + 5000 * prototype.robot_shape_count());
    // Copies on two threads, against the plain scene's serial answers.
    std::vector<robots::tx90_sah::configuration> cs(20000);
    std::mt19937_64 rng(190603);
    std::uniform_real_distribution<double> u(0.0, 1.0), du(-0.05, 0.05);
    for (std::size_t k = 0; k < cs.size(); ++k)
        for (Eigen::Index i = 0; i < cs[k].size(); ++i)
            cs[k](i) = k % 2 == 0 ? u(rng) : std::clamp(t.goal(i) + du(rng), 0.0, 1.0);
    std::vector<char> expected(cs.size());
    int colliding = 0;
    for (std::size_t k = 0; k < cs.size(); ++k) {
        expected[k] = plain.is_valid(cs[k]);
        colliding += !expected[k];
    }
    const auto got = pcaprm_test::verdicts_on_two_threads(prototype, cs);
    CHECK(got[0] == expected);
    CHECK(got[1] == expected);
    CHECK(colliding > 2000);
    CHECK(colliding < 18000);
    auto far = prototype;
    for (const auto& c : {t.init, t.goal, cs[1], cs[3]}) {
        const auto a = plain.closest(c), b = far.closest(c);
        CHECK(a.distance == b.distance);
        CHECK(a.robot_shape == b.robot_shape);
        CHECK(a.other_shape == b.other_shape);
        CHECK(a.self == b.self);
    }
}
