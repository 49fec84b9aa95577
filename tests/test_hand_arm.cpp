// The hand-arm regions of Section 4.2 (pcaprm/robots/tx90_sah/regions.hpp) and the acceptance
// test of the flagship setup: PCA-based PRM on the t-object task.
#include <doctest/doctest.h>

#include <pcaprm/apps/grasp.hpp>
#include <pcaprm/apps/task_files.hpp>
#include <pcaprm/robots/tx90_sah/regions.hpp>

#include <cstdint>
#include <random>

using namespace pcaprm::robots;
using namespace pcaprm::apps;
using configuration = tx90_sah::configuration;

static_assert(pcaprm::region_family<hand_arm_regions<>, configuration>);
static_assert(pcaprm::lift<hand_arm_lift<>, flange_projection, configuration>);

TEST_CASE("Kuffner coordinates round-trip a rotation (up to the quaternion sign)") {
    std::mt19937_64 rng(3);
    for (int i = 0; i < 200; ++i) {
        const Eigen::Quaterniond q = Eigen::Quaterniond::UnitRandom();
        const Eigen::Quaterniond back = from_kuffner(to_kuffner(q));
        CHECK(q.angularDistance(back) < 1e-9);
    }
    // A zero perturbation is the identity; a small one is a small rotation.
    const Eigen::Matrix3d r = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    CHECK((perturb_orientation(r, 0.0, rng) - r).norm() == 0.0);
    for (int i = 0; i < 200; ++i) {
        const Eigen::Quaterniond a(r), b(perturb_orientation(r, 0.02, rng));
        CHECK(a.angularDistance(b) < 0.6); // < 2 * 2 pi * 0.02 * sqrt(3) plus the s stretch
    }
}

TEST_CASE("hand-arm lifts: wrist on the sampled point, goal branch, hand ranges") {
    for (const char* name : {"t-object", "yellow-can"}) {
        CAPTURE(name);
        const auto t = pcaprm::apps::load_task(name);
        const tx90_sah model = make_tx90_sah(t);
        const auto regions = make_hand_arm_regions(model, t.goal);
        const auto goal_branch = model.branch_of(t.goal);
        std::mt19937_64 rng(11);
        int lifted_initial = 0, lifted_growth = 0;
        for (int i = 0; i < 500; ++i) {
            const auto is = regions.initial_region(t.goal, 0.05);
            const auto ms = regions.growth_region(t.goal, 0.15);
            Eigen::Vector3d p = is.centre();
            Eigen::Vector3d d;
            pcaprm::fill_uniform_in_unit_ball(d, rng);
            p += 0.05 * d;
            if (const auto c = hand_arm_lift{model, goal_branch}(p, t.goal, rng)) {
                ++lifted_initial;
                CHECK((model.flange_position(*c) - p).norm() < 1e-9);
                CHECK(model.branch_of(*c) == goal_branch);
                CHECK(((c->array() >= 0.0) && (c->array() <= 1.0)).all());
                for (Eigen::Index k = tx90_sah::arm_dimension; k < tx90_sah::dimension; ++k)
                    CHECK(std::abs((*c)(k)-t.goal(k)) <= 0.5 + 1e-12);
            }
            if (const auto c = is.sample(rng)) {
                CHECK(is.contains(*c));
                CHECK(model.branch_of(*c) == goal_branch);
                for (Eigen::Index k = tx90_sah::arm_dimension; k < tx90_sah::dimension; ++k)
                    CHECK(std::abs((*c)(k)-t.goal(k)) <= 0.5 + 1e-12);
            }
            if (const auto c = ms.sample(rng)) {
                ++lifted_growth;
                CHECK(ms.contains(*c));
                CHECK(model.branch_of(*c) == goal_branch);
                CHECK(((c->array() >= 0.0) && (c->array() <= 1.0)).all());
            }
        }
        CHECK(lifted_initial > 400); // near the goal the goal branch is reachable
        CHECK(lifted_growth > 300);
    }
}

TEST_CASE("hand-arm lift: the hand range is a parameter; IK failure gives nullopt") {
    const auto t = pcaprm::apps::load_task("t-object");
    const tx90_sah model = make_tx90_sah(t);
    std::mt19937_64 rng(5);
    const hand_arm_lift narrow{model, model.branch_of(t.goal), 0.02, hand_sampling::around_centre,
                               0.1};
    const Eigen::Vector3d p = model.flange_position(t.goal);
    for (int i = 0; i < 100; ++i) {
        const auto c = narrow(p, t.goal, rng);
        REQUIRE(c);
        CHECK((c->tail<5>() - t.goal.tail<5>()).cwiseAbs().maxCoeff() <= 0.1 + 1e-12);
    }
    // Far outside the reach of the arm (base at z = 0, reach ~1.1 m).
    CHECK_FALSE(narrow(Eigen::Vector3d(0.0, 0.0, 5.0), t.goal, rng));
}

TEST_CASE("baseline sigma: the authors' values") {
    const configuration s = default_baseline_sigma();
    CHECK(s.head<6>().isConstant(0.005));
    CHECK(s.tail<5>().isConstant(0.1));
}

TEST_CASE("acceptance: PCA-based PRM solves t-object for >= 9 of 10 seeds, paths re-verify") {
    const auto t = pcaprm::apps::load_task("t-object");
    const grasp_options o = grasp_options_for(t);
    REQUIRE(o.prm.max_samples == 40000);
    int solved = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        CAPTURE(seed);
        const auto r = plan_grasp(t, sampler_kind::pca, seed, o);
        if (!r.solved()) continue;
        ++solved;
        CHECK(r.samples <= 40000);
        REQUIRE(r.path.size() >= 2);
        CHECK(r.path.front() == t.init);
        CHECK(r.path.back() == t.goal);
        const auto v = verify_path(t, o.level, r.path, o.prm.resolution / 10.0);
        CHECK(v.valid);
    }
    CHECK(solved >= 9);
}
