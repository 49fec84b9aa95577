// The parameter profiles of the hand-arm planner (pcaprm/apps/grasp_profiles.hpp), the
// Kautham emulation pieces (joint-radian metric, self-colliding hand redraws) and the strict
// re-check that every profile's paths get.
#include <doctest/doctest.h>

#include <pcaprm/apps/grasp_profiles.hpp>
#include <pcaprm/apps/task_files.hpp>

#include <cstdint>
#include <memory>
#include <random>

using namespace pcaprm::robots;
using namespace pcaprm::apps;
using configuration = tx90_sah::configuration;

namespace {
pcaprm::tasks::task task(const char* name) {
    return pcaprm::apps::load_task(name);
}
} // namespace

TEST_CASE("profiles: names round-trip, the table holds the sources' values") {
    for (auto n : grasp_profile_names)
        CHECK(to_string(*grasp_profile_from_name(n)) == n);
    CHECK_FALSE(grasp_profile_from_name("fast"));

    const auto t = task("t-object"), yc = task("yellow-can");
    // paper: the text's values, nothing the text does not describe, strict checking.
    for (const auto& tk : {t, yc}) {
        const auto o = profile_options(grasp_profile::paper, tk, sampler_kind::pca);
        CHECK(o.prm.delta_r == 0.150);
        CHECK(o.prm.delta_i == 0.050);
        CHECK(o.prm.k_vs == 10);
        CHECK(o.prm.k_ms == 1);
        CHECK(o.prm.max_samples == 40000);
        CHECK(o.prm.interpolated_samples == 0);
        CHECK(o.prm.connect_query_probability == 0.0);
        CHECK(o.prm.resolution == 0.005);
        CHECK(o.prm.verify_factor == 10.0);
        CHECK(o.metric == edge_metric::controls);
        CHECK(o.level == self_collision::full);
    }
    // strict: eq. 7 baselines, checks as the budget, strict edges.
    const auto s = profile_options(grasp_profile::strict, yc, sampler_kind::gaussian);
    CHECK(s.baseline == pcaprm::baseline_region::component_ball);
    CHECK(s.prm.budget == pcaprm::sample_counting::checks);
    CHECK(s.prm.subdivision == pcaprm::motion_subdivision::resolution);
    // strict on yellow-can: no line samples or direct attempts, 40 neighbours, M_S hands near
    // the centre's; on t-object the general rows (20 neighbours, line samples).
    CHECK(s.prm.interpolated_samples == 0);
    CHECK(s.prm.roadmap.neighbors == 40);
    CHECK(s.regions.growth_hand_half_range == 0.5);
    CHECK(profile_options(grasp_profile::strict, yc, sampler_kind::pca).pca_window == 30);
    CHECK(profile_options(grasp_profile::strict, t, sampler_kind::pca).pca_window == 100);
    CHECK(profile_options(grasp_profile::paper, yc, sampler_kind::pca).pca_window == 0);
    CHECK(profile_options(grasp_profile::kautham_2013, yc, sampler_kind::pca).pca_window == 0);
    const auto st = profile_options(grasp_profile::strict, t, sampler_kind::pca);
    CHECK(st.prm.interpolated_samples == 3);
    CHECK(st.prm.roadmap.neighbors == 20);
    CHECK(st.regions.growth_hand_half_range == 0.0);
    // kautham-2013: per-task file values (TX90_RHand_PCA_TableSevenCans.xml: delta_R 250,
    // delta_I 30, 10 neighbours; the t-object PCA files: 20 neighbours; Gaussian files: 40, the
    // t-object one with step 0.2), their local planner and counting.
    const auto kyc = profile_options(grasp_profile::kautham_2013, yc, sampler_kind::pca);
    CHECK(kyc.prm.delta_r == 0.250);
    CHECK(kyc.prm.delta_i == 0.030);
    CHECK(kyc.prm.roadmap.neighbors == 10);
    CHECK(kyc.prm.count_free_vs);
    CHECK(kyc.prm.count_free_ms);
    CHECK(kyc.prm.resolution == 0.5);
    CHECK(kyc.prm.verify_factor == 1.0);
    CHECK(kyc.prm.subdivision == pcaprm::motion_subdivision::power_of_two);
    CHECK(kyc.metric == edge_metric::joint_radians);
    CHECK(kyc.prm.budget == pcaprm::sample_counting::attempts);
    CHECK(kyc.prm.restart == pcaprm::delta_m_restart::goal_region);
    CHECK(kyc.regions.self_collision_redraws == 10);
    CHECK(
        profile_options(grasp_profile::kautham_2013, t, sampler_kind::pca).prm.roadmap.neighbors ==
        20);
    const auto ktg = profile_options(grasp_profile::kautham_2013, t, sampler_kind::gaussian);
    CHECK(ktg.prm.roadmap.neighbors == 40);
    CHECK(ktg.prm.resolution == 0.2);
    CHECK_FALSE(ktg.prm.count_free_vs); // draws for the baselines
    CHECK(ktg.baseline == pcaprm::baseline_region::authors_2013);
    CHECK(ktg.bridge_points == 10);
    CHECK(ktg.gaussian_sigma.head<6>().isConstant(0.005));
    CHECK(ktg.gaussian_sigma.tail<5>().isConstant(0.1));
    CHECK(profile_options(grasp_profile::kautham_2013, yc, sampler_kind::bridge).prm.delta_i ==
          0.050);
}

TEST_CASE("settings override a profile; bad settings name the key and the value") {
    auto o = profile_options(grasp_profile::strict, task("t-object"), sampler_kind::pca);
    apply_setting("neighbours=33", o);
    apply_setting("baseline=fixed_goal_ball", o);
    apply_setting("metric=joint_radians", o);
    apply_setting("half_width_sigmas=4.5", o);
    apply_setting("connect_query_sources=3", o);
    apply_setting("growth_hand_half_range=0.25", o);
    CHECK(o.prm.connect_query_sources == 3);
    CHECK(o.regions.growth_hand_half_range == 0.25);
    CHECK_THROWS_AS(apply_setting("connect_query_sources=8", o), pcaprm::error);
    CHECK_THROWS_AS(apply_setting("growth_hand_half_range=-1", o), pcaprm::error);
    CHECK(o.prm.roadmap.neighbors == 33);
    CHECK(o.baseline == pcaprm::baseline_region::fixed_goal_ball);
    CHECK(o.metric == edge_metric::joint_radians);
    CHECK(o.half_width_sigmas == 4.5);
    CHECK_THROWS_WITH_AS(apply_setting("neighbors=0", o), doctest::Contains("neighbors"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("delta_r=nan", o), doctest::Contains("delta_r"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("k_vs=1.5", o), doctest::Contains("integer"), pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("colour=red", o), doctest::Contains("unknown setting"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("baseline", o), doctest::Contains("key=value"),
                         pcaprm::error);
    CHECK_THROWS_WITH_AS(apply_setting("restart=sometimes", o), doctest::Contains("restart"),
                         pcaprm::error);
}

TEST_CASE("joint-radian metric: arm joints scale by their range, hand joints through the PMDs") {
    const auto t = task("t-object");
    configuration a = t.goal, b = t.goal;
    b(0) += 0.01; // joint 1: range 360 deg
    CHECK(joint_distance(a, b) == doctest::Approx(0.01 * 2.0 * std::numbers::pi));
    b = a;
    b(7) += 0.1; // the first PMD moves several hand joints
    const double d = joint_distance(a, b);
    CHECK(d > 0.0);
    CHECK(d == doctest::Approx((tx90_sah::hand_joints(a) - tx90_sah::hand_joints(b)).norm()));
    const auto space = pcaprm::box_space<11>::unit_cube();
    const tx90_sah_edge_metric controls{edge_metric::controls}, joints{edge_metric::joint_radians};
    CHECK(controls(space, a, b) == doctest::Approx(0.1));
    CHECK(joints(space, a, b) == doctest::Approx(d));
}

TEST_CASE("self-colliding hand redraws (authors' code): far fewer self-colliding hands drawn") {
    const auto t = task("t-object");
    const tx90_sah model = make_tx90_sah(t);
    auto self = make_tx90_sah_hand_self_checker(model);
    auto share = [&](int redraws) {
        hand_arm_region_options ro;
        ro.self_collision_redraws = redraws;
        const auto regions = make_hand_arm_regions(
            model, t.goal, ro,
            std::make_shared<tx90_sah_checker>(make_tx90_sah_hand_self_checker(model)));
        std::mt19937_64 rng(4);
        int lifted = 0, colliding = 0;
        for (int i = 0; i < 400; ++i) {
            const auto q = regions.growth_region(t.goal, 0.05).sample(rng);
            if (!q) continue;
            ++lifted;
            colliding += self.is_valid(*q) ? 0 : 1;
        }
        REQUIRE(lifted > 200);
        return static_cast<double>(colliding) / lifted;
    };
    const double without = share(0), with = share(10);
    MESSAGE("self-colliding hands: " << without << " without redraws, " << with << " with 10");
    CHECK(without > 0.3);
    CHECK(with < 0.05);
    // Redraws need the predicate that judges them.
    hand_arm_region_options ro;
    ro.self_collision_redraws = 10;
    CHECK_THROWS_WITH_AS((void)make_hand_arm_regions(model, t.goal, ro),
                         doctest::Contains("needs a hand self-collision predicate"), pcaprm::error);
}

TEST_CASE("strict profile: every solved t-object path is collision-free under the strict "
          "re-check; kautham-2013 reports its paths as solved, verified or not") {
    const auto t = task("t-object");
    int strict_solved = 0, kautham_solved = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        CAPTURE(seed);
        const auto o = profile_options(grasp_profile::strict, t, sampler_kind::pca);
        const auto r = plan_grasp(t, sampler_kind::pca, seed, o);
        if (r.solved()) {
            ++strict_solved;
            CHECK(
                verify_path(t, self_collision::full, r.path, strict_verification_resolution).valid);
            CHECK(r.attempts == r.samples); // one check per PCA, M_S or line draw
        }
        const auto k = profile_options(grasp_profile::kautham_2013, t, sampler_kind::pca);
        const auto rk = plan_grasp(t, sampler_kind::pca, seed, k);
        if (rk.solved()) {
            ++kautham_solved;
            CHECK(rk.path.front() == t.init);
            CHECK(rk.path.back() == t.goal);
            // The coarse local planner needs far fewer checks per edge than the strict one.
            CHECK(rk.motion_config_checks < 20 * rk.motion_checks);
        }
    }
    CHECK(strict_solved >= 5);
    CHECK(kautham_solved >= 5);
}
