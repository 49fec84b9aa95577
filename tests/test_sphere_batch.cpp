// The lanes tier (collision/sphere_batch.hpp) and the batched FK (robots/frame_lanes.hpp): the
// FK of 4 configurations at once is the scalar FK within 1e-12 m (the Panda, the mixed-joints
// arm with its prismatic and mimic joints, the TX90 + SAH through the generic fallback);
// valid_lanes and all_valid give is_valid's verdicts on random cluttered scenes (the Panda, the
// mixed-joints arm, and the TX90 + SAH with the tier forced on); the batched motion validator
// gives the scalar one's verdicts; bad batches are refused by name; a NaN lane is not free.
#include <doctest/doctest.h>

#include "pcaprm/collision/robot_checker.hpp"
#include "pcaprm/collision/sphere_batch.hpp"
#include "pcaprm/error.hpp"
#include "pcaprm/robots/frame_lanes.hpp"
#include "pcaprm/robots/tx90_sah/model.hpp"
#include "pcaprm/space/box_space.hpp"
#include "pcaprm/urdf/urdf_robot.hpp"
#include "pcaprm/validity/motion_validator.hpp"

#include "cluttered_scenes.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace pcaprm;
using geometry::primitive;

namespace {

using pcaprm_test::clutter;
using pcaprm_test::mixed_arm;
using pcaprm_test::panda;

template <class Robot>
typename Robot::configuration random_configuration(const Robot& r, std::mt19937_64& rng) {
    typename Robot::configuration q(r.lower());
    for (Eigen::Index j = 0; j < q.size(); ++j)
        q[j] = std::uniform_real_distribution<double>(r.lower()[j], r.upper()[j])(rng);
    return q;
}

// The largest difference between the lanes FK and link_frames over 4 x n configurations.
template <class Robot>
double fk_difference(const Robot& r, int n) {
    std::mt19937_64 rng(5);
    std::vector<robots::frame_lanes<4>> lanes;
    typename Robot::frames_type scratch{}, ref{};
    if constexpr (requires { ref.resize(1); }) {
        ref.resize(r.link_count());
        scratch.resize(r.link_count());
    }
    double worst = 0.0;
    for (int k = 0; k < n; ++k) {
        std::array<typename Robot::configuration, 4> q;
        std::array<const typename Robot::configuration*, 4> p{};
        for (std::size_t l = 0; l < 4; ++l) {
            q[l] = random_configuration(r, rng);
            p[l] = &q[l];
        }
        robots::link_frames_lanes<4>(r, p.data(), lanes, scratch);
        for (std::size_t l = 0; l < 4; ++l) {
            r.link_frames(q[l], ref);
            REQUIRE(lanes.size() == static_cast<std::size_t>(ref.size()));
            for (std::size_t i = 0; i < lanes.size(); ++i)
                worst = std::max(
                    worst, (lanes[i].get(l).matrix() - ref[i].matrix()).cwiseAbs().maxCoeff());
        }
    }
    return worst;
}

struct lanes_report {
    int configurations = 0, colliding = 0, disagree = 0, all_disagree = 0;
    std::size_t lanes_free = 0;
};

// valid_lanes and all_valid of one checker against is_valid of another, on batches of 4 nearby
// configurations (a motion's spacing: a random one and three within 0.05 of it) and of 1 .. 3.
template <class Checker, class Robot>
lanes_report compare_lanes(Checker lanes, Checker scalar, const Robot& r, int batches) {
    lanes_report out;
    Checker batch = lanes; // all_valid on a copy: lanes_free counts valid_lanes alone
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n01;
    for (int k = 0; k < batches; ++k) {
        const std::size_t n = k % 8 == 7 ? 1 + static_cast<std::size_t>(k / 8) % 3 : 4;
        std::array<typename Robot::configuration, 4> q;
        std::array<const typename Robot::configuration*, 4> p{};
        q[0] = random_configuration(r, rng);
        for (std::size_t l = 0; l < n; ++l) {
            if (l > 0) {
                q[l] = q[0];
                for (Eigen::Index j = 0; j < q[l].size(); ++j)
                    q[l][j] += 0.05 * n01(rng);
                q[l] = q[l].cwiseMax(r.lower()).cwiseMin(r.upper());
            }
            p[l] = &q[l];
        }
        const unsigned got = lanes.valid_lanes(p.data(), n);
        bool all = true;
        for (std::size_t l = 0; l < n; ++l) {
            const bool ref = scalar.is_valid(q[l]);
            all = all && ref;
            ++out.configurations;
            out.colliding += !ref;
            out.disagree += ((got >> l & 1u) != 0) != ref;
        }
        CHECK((got >> n) == 0u); // no bit beyond the batch
        out.all_disagree += batch.all_valid(p.data(), n) != all;
    }
    out.lanes_free = lanes.lanes_free();
    return out;
}

template <class Robot>
void differential(const Robot& r, double reach, double size, const char* name) {
    auto lanes = collision::make_robot_checker(r, clutter(reach, size, 21));
    auto scalar = lanes;
    REQUIRE(lanes.lanes_tier()); // the default for a robot with meshes
    const auto rep = compare_lanes(lanes, scalar, r, 1500);
    MESSAGE(std::string(name) << ": " << rep.configurations << " configurations, " << rep.colliding
                              << " colliding; the lanes tier alone proved " << rep.lanes_free
                              << " free");
    CHECK(rep.disagree == 0);
    CHECK(rep.all_disagree == 0);
    CHECK(rep.colliding > rep.configurations / 100); // cluttered enough for both verdicts
    CHECK(rep.colliding < rep.configurations * 19 / 20);
    // The lanes decide most free configurations by themselves (measured: 0.6-0.9 of them).
    CHECK(rep.lanes_free * 5 > static_cast<std::size_t>(rep.configurations - rep.colliding));
}

} // namespace

TEST_CASE("batched FK: 4 configurations at once are link_frames within 1e-12 m (Panda, "
          "mixed-joints arm with prismatic and mimic joints, TX90 + SAH by the fallback)") {
    CHECK(fk_difference(panda(), 300) < 1e-12);
    CHECK(fk_difference(mixed_arm(), 300) < 1e-12);
    CHECK(fk_difference(robots::tx90_sah{}, 100) == 0.0); // the same scalar calls, transposed
}

TEST_CASE("the lanes tier gives is_valid's verdicts (cluttered random scenes: the Panda and the "
          "mixed-joints arm; the TX90 + SAH with the tier forced on)") {
    differential(panda(), 0.8, 0.3, "panda");
    differential(mixed_arm(), 0.9, 0.3, "mixed_joints");
    // A robot of primitives: the tier is off by default (the analytic narrow phase is faster)
    // and gives the same verdicts when forced on (its bodies tested by their root spheres).
    const robots::tx90_sah tx90;
    auto lanes = collision::make_robot_checker(tx90, clutter(0.9, 0.25, 22));
    CHECK_FALSE(lanes.lanes_tier());
    lanes.set_lanes_tier(true);
    auto scalar = lanes;
    const auto rep = compare_lanes(lanes, scalar, tx90, 600);
    MESSAGE("tx90_sah: " << rep.configurations << " configurations, " << rep.colliding
                         << " colliding, " << rep.lanes_free << " proved free by the lanes");
    CHECK(rep.disagree == 0);
    CHECK(rep.all_disagree == 0);
    CHECK(rep.colliding > 0);
}

TEST_CASE("batched motion checks: the same verdicts as one configuration at a time") {
    const auto r = panda();
    auto checker = collision::make_robot_checker(r, clutter(0.8, 0.3, 23));
    auto scalar_checker = checker;
    scalar_checker.set_lanes_tier(false);
    const box_space<> space(r.lower(), r.upper());
    discrete_motion_validator batched(space, checker, 0.01);
    discrete_motion_validator one(space, scalar_checker, 0.01);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> n01;
    int motions = 0, free = 0, disagree = 0;
    while (motions < 400) {
        const Eigen::VectorXd a = random_configuration(r, rng);
        Eigen::VectorXd b = a;
        for (Eigen::Index j = 0; j < b.size(); ++j)
            b[j] += 0.3 * n01(rng);
        b = r.clamp(b);
        if (!scalar_checker.is_valid(a) || !scalar_checker.is_valid(b)) continue;
        ++motions;
        const bool x = batched.is_valid(a, b), y = one.is_valid(a, b);
        free += y;
        disagree += x != y;
    }
    MESSAGE(motions << " motions, " << free << " free; checks batched " << batched.checks()
                    << ", one at a time " << one.checks());
    CHECK(disagree == 0);
    CHECK(free > 20);
    CHECK(free < motions);
    // A batch of 4 checks at most 3 configurations past the first collision.
    CHECK(batched.checks() <= one.checks() + 3 * static_cast<std::size_t>(motions - free));
    CHECK(batched.checks() >= one.checks());
}

TEST_CASE("bad batches: 0 or more than batch_lanes configurations refused by name; a NaN lane "
          "is not free, the others keep their verdicts") {
    const auto r = panda();
    auto c = collision::make_robot_checker(r, clutter(0.8, 0.3, 24));
    std::mt19937_64 rng(9);
    std::array<Eigen::VectorXd, 5> q;
    std::array<const Eigen::VectorXd*, 5> p{};
    for (std::size_t l = 0; l < 5; ++l) {
        q[l] = random_configuration(r, rng);
        p[l] = &q[l];
    }
    CHECK_THROWS_WITH_AS((void)c.valid_lanes(p.data(), 0),
                         doctest::Contains("valid_lanes: a batch of 0 configurations (1 .. 4)"),
                         error);
    CHECK_THROWS_WITH_AS((void)c.valid_lanes(p.data(), 5),
                         doctest::Contains("a batch of 5 configurations"), error);
    CHECK_THROWS_AS((void)c.all_valid(p.data(), 0), error);
    auto ref = c;
    ref.set_lanes_tier(false);
    q[1][2] = std::numeric_limits<double>::quiet_NaN();
    q[3][0] = std::numeric_limits<double>::infinity();
    const unsigned got = c.valid_lanes(p.data(), 4);
    CHECK((got >> 1 & 1u) == 0u);
    CHECK((got >> 3 & 1u) == 0u);
    CHECK(((got >> 0 & 1u) != 0) == ref.is_valid(q[0]));
    CHECK(((got >> 2 & 1u) != 0) == ref.is_valid(q[2]));
    CHECK_FALSE(c.all_valid(p.data(), 4));
    // All lanes NaN: none free, nothing tested.
    for (std::size_t l = 0; l < 4; ++l)
        q[l][0] = std::numeric_limits<double>::quiet_NaN();
    CHECK(c.valid_lanes(p.data(), 4) == 0u);
}

TEST_CASE("sphere_batch_model refuses bad input by name") {
    using collision::sphere_batch_model;
    const auto cover = std::make_shared<const geometry::sphere_cover>(
        geometry::cover(primitive::sphere(0.1, Eigen::Vector3d::Zero(), "s")));
    sphere_batch_model::body b;
    b.cover = cover;
    b.obstacles = {0};
    sphere_batch_model::obstacle o;
    o.size = Eigen::Vector3d::Ones();
    CHECK_NOTHROW(sphere_batch_model({b}, {o}, {}));
    CHECK_THROWS_WITH_AS(sphere_batch_model({b}, {}, {}),
                         doctest::Contains("sphere batch: obstacle out of range"), error);
    CHECK_THROWS_WITH_AS(sphere_batch_model({b}, {o}, {{0, 1}}),
                         doctest::Contains("sphere batch: self pair out of range"), error);
    CHECK_THROWS_WITH_AS(sphere_batch_model({b}, {o}, {}, 0),
                         doctest::Contains("sphere batch: depth must be 1 .. 16"), error);
    sphere_batch_model::body empty;
    CHECK_THROWS_WITH_AS(sphere_batch_model({empty}, {}, {}),
                         doctest::Contains("sphere batch: a body without a cover"), error);
    sphere_batch_model::obstacle mesh;
    mesh.kind = geometry::shape_kind::mesh;
    CHECK_THROWS_WITH_AS(sphere_batch_model({}, {mesh}, {}),
                         doctest::Contains("a mesh obstacle without a cover"), error);
}
