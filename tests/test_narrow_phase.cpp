// The analytic narrow phase (geometry/narrow_phase.hpp, issue 18 item 1) against FCL 0.7 on the
// same pairs: every pair of kinds among box, capsule, cylinder and sphere, 20,000 random
// placements each (sizes and rotations random, centres close enough that about half touch), and
// the distances it is built on against brute-force minima. FCL is the reference: every
// disagreement is a pair within FCL's own tolerance of touching (by FCL's other GJK), both
// verdicts are frequent, and almost nothing is left undecided.
#include "narrow_phase_diff.hpp"

#include <doctest/doctest.h>

#include "pcaprm/apps/task_files.hpp"
#include "pcaprm/collision/fcl_checker.hpp"
#include "pcaprm/collision/robot_checker.hpp"
#include "pcaprm/geometry/narrow_phase.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <string>

using namespace pcaprm;
using geometry::shape_kind;
namespace narrow = geometry::narrow;

namespace {

[[nodiscard]] geometry::primitive make(shape_kind k, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> size(0.01, 0.2), u(-1.0, 1.0), c(-0.12, 0.12);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().matrix();
    pose.translation() = Eigen::Vector3d(c(rng), c(rng), c(rng));
    switch (k) {
    case shape_kind::box:
        return geometry::primitive::box(Eigen::Vector3d(size(rng), size(rng), size(rng)), pose);
    case shape_kind::capsule:
        return geometry::primitive::capsule(0.5 * size(rng), size(rng), pose);
    case shape_kind::cylinder:
        return geometry::primitive::cylinder(0.5 * size(rng), size(rng), pose);
    default:
        return geometry::primitive::sphere(0.5 * size(rng), pose.translation());
    }
}

[[nodiscard]] bool fcl_touch(const geometry::primitive& a, const geometry::primitive& b) {
    const auto ga = collision::fcl_detail::make_geometry(a);
    const auto gb = collision::fcl_detail::make_geometry(b);
    fcl::CollisionRequestd req;
    fcl::CollisionResultd res;
    return fcl::collide(ga.get(), a.pose, gb.get(), b.pose, req, res) > 0;
}

// How far the two are from the verdict's boundary, by FCL's other GJK (GST_INDEP: its own GJK and
// EPA, not libccd's): the penetration depth when it finds contact, else the distance.
[[nodiscard]] double referee_gap(const geometry::primitive& a, const geometry::primitive& b) {
    const auto ga = collision::fcl_detail::make_geometry(a);
    const auto gb = collision::fcl_detail::make_geometry(b);
    fcl::CollisionRequestd req(1, true);
    req.gjk_solver_type = fcl::GST_INDEP;
    fcl::CollisionResultd res;
    if (fcl::collide(ga.get(), a.pose, gb.get(), b.pose, req, res) > 0)
        return res.numContacts() > 0 ? res.getContact(0).penetration_depth : 0.0;
    fcl::DistanceRequestd dreq;
    dreq.gjk_solver_type = fcl::GST_INDEP;
    fcl::DistanceResultd dres;
    return std::abs(fcl::distance(ga.get(), a.pose, gb.get(), b.pose, dreq, dres));
}

[[nodiscard]] narrow::verdict ours(const geometry::primitive& a, const geometry::primitive& b) {
    return narrow::intersect({a.kind, a.size, a.pose}, {b.kind, b.size, b.pose});
}

constexpr std::array<shape_kind, 4> kinds{shape_kind::sphere, shape_kind::capsule, shape_kind::box,
                                          shape_kind::cylinder};

} // namespace

TEST_CASE("narrow phase: the verdict of FCL on 20,000 random pairs of every two kinds") {
    std::mt19937_64 rng(1801);
    for (std::size_t i = 0; i < kinds.size(); ++i)
        for (std::size_t j = i; j < kinds.size(); ++j) {
            CAPTURE(std::string(geometry::to_string(kinds[i])) + "-" +
                    geometry::to_string(kinds[j]));
            std::size_t agree = 0, disagree = 0, undecided = 0, touching = 0, symmetric = 0;
            constexpr std::size_t n = 20000;
            for (std::size_t k = 0; k < n; ++k) {
                const auto a = make(kinds[i], rng), b = make(kinds[j], rng);
                const auto v = ours(a, b);
                symmetric += ours(b, a) == v ? 1 : 0;
                if (v == narrow::verdict::undecided) {
                    ++undecided;
                    continue;
                }
                const bool want = fcl_touch(a, b);
                touching += want ? 1 : 0;
                if ((v == narrow::verdict::touching) == want) {
                    ++agree;
                    continue;
                }
                // FCL's libccd GJK decides within its tolerance (1e-6 m, GJKSolver_libccd's
                // collision_tolerance): a disagreement must be a pair closer than that to
                // touching, by the referee.
                ++disagree;
                const double gap = referee_gap(a, b);
                CAPTURE(gap);
                CHECK(gap <= 1e-6);
            }
            CHECK(disagree <= n / 2000);
            CHECK(symmetric == n);
            CHECK(undecided <= n / 1000);
            // Both verdicts are frequent: the placements test the boundary, not only the easy
            // cases.
            CHECK(touching >= n / 5);
            CHECK(agree + disagree - touching >= n / 5);
        }
}

TEST_CASE("narrow phase: segment-box and point-cylinder distances against dense sampling") {
    std::mt19937_64 rng(1802);
    std::uniform_real_distribution<double> u(-1.0, 1.0), h(0.05, 0.5);
    for (int n = 0; n < 2000; ++n) {
        const Eigen::Vector3d half(h(rng), h(rng), h(rng));
        const Eigen::Vector3d p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng));
        const double got = narrow::segment_box_distance2(p0, p1, half);
        // The minimum over 4,001 points of the segment is an upper bound, close to the minimum.
        double sampled = 1e300;
        for (int k = 0; k <= 4000; ++k)
            sampled =
                std::min(sampled, narrow::point_box_distance2(p0 + (k / 4000.0) * (p1 - p0), half));
        CHECK(got <= sampled + 1e-15);
        CHECK(std::sqrt(sampled) - std::sqrt(got) <= (p1 - p0).norm() / 4000.0 + 1e-12);
    }
    // Point-cylinder: on the axis, beside it, beyond a cap, beyond the rim.
    CHECK(narrow::point_cylinder_distance2({0.0, 0.0, 0.0}, 0.1, 0.2) == 0.0);
    CHECK(narrow::point_cylinder_distance2({0.3, 0.0, 0.1}, 0.1, 0.2) == doctest::Approx(0.04));
    CHECK(narrow::point_cylinder_distance2({0.0, 0.05, 0.5}, 0.1, 0.2) == doctest::Approx(0.09));
    CHECK(narrow::point_cylinder_distance2({0.0, 0.4, 0.6}, 0.1, 0.2) ==
          doctest::Approx(0.09 + 0.16));
}

TEST_CASE("narrow phase: touching, containment and meshes") {
    const Eigen::Isometry3d id = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d moved = id;
    // Two unit boxes sharing a face: touching counts as intersecting, as in FCL.
    moved.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
    const auto b1 = geometry::primitive::box(Eigen::Vector3d::Ones(), id);
    const auto b2 = geometry::primitive::box(Eigen::Vector3d::Ones(), moved);
    CHECK(ours(b1, b2) == narrow::verdict::touching);
    moved.translation() = Eigen::Vector3d(1.0 + 1e-9, 0.0, 0.0);
    CHECK(ours(b1, geometry::primitive::box(Eigen::Vector3d::Ones(), moved)) ==
          narrow::verdict::apart);
    // A small cylinder inside a big box, a capsule through a cylinder: touching.
    const auto big = geometry::primitive::box(Eigen::Vector3d::Constant(10.0), id);
    const auto cyl = geometry::primitive::cylinder(0.1, 0.2, id);
    CHECK(ours(big, cyl) == narrow::verdict::touching);
    CHECK(ours(cyl, geometry::primitive::capsule(0.01, 5.0, id)) == narrow::verdict::touching);
    // A mesh is left to the caller.
    auto mesh = std::make_shared<geometry::triangle_mesh>();
    mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh->triangles = {{0, 1, 2}};
    CHECK(ours(geometry::primitive::triangles(mesh, id), b1) == narrow::verdict::undecided);
}

// The short version of the checker-level differential test (the long one: tests/tools/
// narrow_phase_diff, 10^6 configurations and more, docs/benchmarks.md).
TEST_CASE("analytic narrow phase: the FCL checker's verdicts on every shipped task") {
    for (const auto& name : apps::shipped_task_names()) {
        CAPTURE(name);
        const auto t = apps::load_task(name);
        testing::checker_pair checkers(t);
        testing::narrow_phase_counts n;
        for (const auto& c : testing::planner_like_configurations(t, 2000, 18))
            checkers.compare(c, n);
        CAPTURE(n.disagree);
        CAPTURE(n.largest_disagreeing_gap);
        CHECK(n.configurations == 10000);
        CHECK(n.disagree_outside_band == 0);
        CHECK(n.disagree <= n.configurations / 1000);
        CHECK(n.free >= n.configurations / 10);
        CHECK(n.colliding >= n.configurations / 10);
        // The analytic tests settle most pairs that used to reach FCL.
        CHECK(n.fcl_calls_analytic * 5 < n.fcl_calls_fcl);
    }
}

// Bad input (docs/errors.md g7, g8): a NaN rotation made every bound of the shape NaN, so it was
// never tested; a NaN configuration made every robot bound NaN, so it was collision-free.
TEST_CASE("the FCL checker refuses a NaN rotation and finds a NaN configuration not free") {
    auto t = apps::load_task("t-object");
    for (const auto narrow : {collision::narrow_phase::fcl, collision::narrow_phase::analytic}) {
        auto checker = apps::make_tx90_sah_checker(t, robots::self_collision::full, narrow);
        REQUIRE(checker.is_valid(t.goal));
        auto c = t.goal;
        c(3) = std::numeric_limits<double>::quiet_NaN();
        CHECK_FALSE(checker.is_valid(c));
        c(3) = std::numeric_limits<double>::infinity();
        CHECK_FALSE(checker.is_valid_brute_force(c));
    }
    auto scene = tasks::scene_primitives(t.obstacles);
    scene.back().pose.linear()(0, 0) = std::numeric_limits<double>::quiet_NaN();
    std::string what = "no error";
    try {
        (void)collision::make_robot_checker(apps::make_tx90_sah(t), scene);
    } catch (const pcaprm::error& e) {
        what = e.what();
    }
    CHECK(what == "pcaprm: not finite: collision shape '" + scene.back().name +
                      "' has a NaN or Inf rotation");
}
