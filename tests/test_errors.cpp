// Bad input gets a clear error naming the problem; one test per error.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <pcaprm/pcaprm.hpp>

using namespace pcaprm;

namespace {
using Q2 = Eigen::Vector2d;
struct disc_obstacle { // collides within 0.1 of (0.5, 0.5)
    bool is_valid(const Q2& q) const { return (q - Q2(0.5, 0.5)).norm() > 0.1; }
};
template <class F>
void expect_error(F&& f, errc code, const std::string& words) {
    try {
        f();
        FAIL("no error thrown, expected: " << words);
    } catch (const pcaprm::error& e) {
        CHECK(e.code() == code);
        CHECK_MESSAGE(std::string(e.what()).find(words) != std::string::npos, e.what());
    }
}
using planner_t = region_prm<box_space<2>, disc_obstacle, ball_regions<Q2>, pca_sampling<2>>;
} // namespace

TEST_CASE("dimension mismatch") {
    const box_space<> space = box_space<>::unit_cube(3);
    expect_error([&] { space.validate(Eigen::VectorXd::Zero(2), "start"); },
                 errc::dimension_mismatch, "start has dimension 2, expected 3");
    incremental_covariance<> acc(3);
    expect_error([&] { acc.add(Eigen::VectorXd::Zero(4)); }, errc::dimension_mismatch,
                 "dimension 4");
}

TEST_CASE("NaN or Inf in a configuration") {
    const auto space = box_space<2>::unit_cube();
    disc_obstacle w;
    planner_t planner(space, w, {}, pca_sampling<2>{});
    std::mt19937_64 rng(1);
    expect_error([&] { (void)planner.solve(Q2(std::nan(""), 0.1), Q2(0.9, 0.9), rng); },
                 errc::not_finite, "start configuration contains NaN");
    incremental_covariance<2> acc;
    expect_error([&] { acc.add(Q2(std::numeric_limits<double>::infinity(), 0)); }, errc::not_finite,
                 "NaN or Inf");
}

TEST_CASE("out-of-bounds start or goal") {
    const auto space = box_space<2>::unit_cube();
    disc_obstacle w;
    planner_t planner(space, w, {}, pca_sampling<2>{});
    std::mt19937_64 rng(1);
    expect_error([&] { (void)planner.solve(Q2(0.1, 0.1), Q2(1.2, 0.9), rng); }, errc::out_of_bounds,
                 "goal configuration is outside the space bounds");
}

TEST_CASE("colliding start or goal is reported in the result") {
    const auto space = box_space<2>::unit_cube();
    disc_obstacle w;
    planner_t planner(space, w, {}, pca_sampling<2>{});
    std::mt19937_64 rng(1);
    auto r = planner.solve(Q2(0.5, 0.5), Q2(0.9, 0.9), rng);
    CHECK(r.status == plan_status::invalid_start);
    CHECK(r.message.find("start") != std::string::npos);
    r = planner.solve(Q2(0.1, 0.1), Q2(0.55, 0.5), rng);
    CHECK(r.status == plan_status::invalid_goal);
    CHECK_FALSE(r.solved());
    CHECK(r.samples == 0);
}

TEST_CASE("too few samples for PCA") {
    std::vector<Eigen::Vector3d> two{Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()};
    expect_error([&] { (void)pca(two); }, errc::too_few_samples, "needs at least 3 samples, got 2");
    adaptive_pca_sampler<3> vs;
    expect_error([&] { (void)vs.box(); }, errc::too_few_samples, "needs at least 3");
    const auto space = box_space<3>::unit_cube();
    struct all_free {
        bool is_valid(const Eigen::Vector3d&) const { return true; }
    } w;
    std::size_t n = 0;
    counted_checker<all_free> c(w, n);
    std::mt19937_64 rng(1);
    expect_error([&] { (void)pca_based_sampling(vs, space, c, rng, 10); }, errc::too_few_samples,
                 "initial set S");
    expect_error([] { adaptive_pca_sampler<3>(3, {}, 2); }, errc::too_few_samples, "min_samples 2");
}

TEST_CASE("non-positive radii, widths and resolutions") {
    expect_error([] { projected_ball<Q2>(Q2(0.5, 0.5), 0.0); }, errc::non_positive_radius,
                 "ball radius");
    expect_error([] { projected_ball<Q2>(Q2(0.5, 0.5), -1.0); }, errc::non_positive_radius,
                 "got -1");
    region_prm_parameters p;
    p.delta_r = 0.0;
    expect_error([&] { p.validate(); }, errc::non_positive_radius, "delta_R");
    p = {};
    p.delta_i = -0.1;
    expect_error([&] { p.validate(); }, errc::non_positive_radius, "delta_I");
    p = {};
    p.resolution = 0.0;
    expect_error([&] { p.validate(); }, errc::non_positive_radius, "motion resolution");
    expect_error([] { pca_box<2>(Q2::Zero(), Eigen::Matrix2d::Identity(), Q2(0.1, 0.0)); },
                 errc::non_positive_radius, "half-widths");
    expect_error([] { gaussian_sampler<2>(Q2(0.1, -0.1)); }, errc::non_positive_radius, "sigma");
    expect_error(
        [] {
            pca_box<2>(pca(std::vector<Q2>{Q2(0, 0), Q2(1, 1)}), {0.0, 1e-3});
        },
        errc::non_positive_radius, "half_width_sigmas");
}

TEST_CASE("other invalid parameters") {
    region_prm_parameters p;
    p.k_vs = 0;
    p.k_ms = 0;
    expect_error([&] { p.validate(); }, errc::invalid_parameter, "k_VS and k_MS");
    p = {};
    p.goal_bias = 1.5;
    expect_error([&] { p.validate(); }, errc::invalid_parameter, "goal_bias");
    p = {};
    p.max_samples = 0;
    expect_error([&] { p.validate(); }, errc::invalid_parameter, "max_samples");
    expect_error([] { box_space<2>(Q2(0, 0), Q2(1, 0)); }, errc::invalid_parameter,
                 "lower < upper");
    const auto space = box_space<2>::unit_cube();
    disc_obstacle w;
    p = {};
    p.roadmap.neighbors = 0;
    expect_error([&] { planner_t(space, w, {}, pca_sampling<2>{}, p); }, errc::invalid_parameter,
                 "neighbours");
}

namespace {
struct never {
    template <class G>
    std::optional<Q2> operator()(const Q2&, const Q2&, G&) const {
        return std::nullopt;
    }
};
} // namespace

TEST_CASE("a lift that always fails stops with sampling_stalled instead of hanging") {
    using regions = ball_regions<Q2, identity_projection, never>;
    const auto space = box_space<2>::unit_cube();
    disc_obstacle w;
    region_prm_parameters p;
    p.max_dry_attempts = 50;
    region_prm planner(space, w, regions{}, pca_sampling<2>{}, p);
    std::mt19937_64 rng(1);
    const auto r = planner.solve(Q2(0.1, 0.5), Q2(0.9, 0.5), rng);
    CHECK(r.status == plan_status::sampling_stalled);
    CHECK(r.samples == 0);
    CHECK(r.message.find("lifts failing") != std::string::npos);
}

TEST_CASE("infinite or NaN numbers are refused by name, not taken as 'positive'") {
    constexpr double inf = std::numeric_limits<double>::infinity();
    region_prm_parameters p;
    p.resolution = inf; // would check no interior point of any edge
    expect_error([&] { p.validate(); }, errc::not_finite, "motion resolution must be a finite");
    p = {};
    p.delta_g = std::nan("");
    expect_error([&] { p.validate(); }, errc::non_positive_radius, "delta_G");
    p = {};
    p.delta_r = inf;
    expect_error([&] { p.validate(); }, errc::not_finite, "delta_R");
    p = {};
    p.verify_factor = inf;
    expect_error([&] { p.validate(); }, errc::not_finite, "verify_factor");
    p = {};
    p.goal_bias = std::nan("");
    expect_error([&] { p.validate(); }, errc::not_finite, "goal_bias");
    expect_error([] { projected_ball<Q2>(Q2(0.5, 0.5), inf); }, errc::not_finite, "ball radius");
    const auto space = box_space<2>::unit_cube();
    disc_obstacle w;
    expect_error([&] { discrete_motion_validator(space, w, inf); }, errc::not_finite,
                 "motion check resolution");
}

TEST_CASE("counts that set the work per round have an upper bound") {
    region_prm_parameters p;
    p.k_vs = region_prm_parameters::max_k + 1;
    expect_error([&] { p.validate(); }, errc::invalid_parameter, "k_VS must be in [0, 1000000]");
    p = {};
    p.draws_per_free = std::numeric_limits<std::size_t>::max(); // a wrapped -1
    expect_error([&] { p.validate(); }, errc::invalid_parameter, "draws_per_free");
    p = {};
    p.interpolated_samples = 5000;
    expect_error([&] { p.validate(); }, errc::invalid_parameter, "interpolated_samples");
}

TEST_CASE("library checks run before Eigen's assertions and before overflow") {
    expect_error([] { incremental_covariance<3>(4); }, errc::dimension_mismatch,
                 "incremental_covariance(4) for dimension 3");
    // 0-D draws used to loop for ever.
    std::mt19937_64 rng(1);
    Eigen::VectorXd empty(0);
    expect_error([&] { fill_uniform_in_unit_ball(empty, rng); }, errc::dimension_mismatch, "0-D");
    // Finite samples whose sums overflow: an error, not a mean of -inf.
    std::vector<Q2> huge{Q2(-1e308, 1e308), Q2(-1e308, 1e308), Q2(1e308, -1e308)};
    expect_error([&] { (void)pca(huge); }, errc::not_finite, "overflowed");
    incremental_covariance<2> acc;
    for (const auto& q : huge)
        acc.add(q);
    expect_error([&] { (void)pca(acc); }, errc::not_finite, "overflowed");
    expect_error([] { box_region<2>(Q2(-1e308, 0), Q2(1e308, 1)); }, errc::not_finite, "too wide");
    expect_error([] { box_space<2>(Q2(-1e308, 0), Q2(1e308, 1)); }, errc::not_finite, "too wide");
    expect_error([] { pca_box<2>(Q2::Zero(), Eigen::Matrix2d::Identity(), Q2(1e308, 1)); },
                 errc::not_finite, "not finite");
}

TEST_CASE("values whose squares overflow are refused where they enter (found by fuzzing)") {
    // Neighbour indices: coordinates above 1e150 would give inf distances, on which nanoflann
    // and brute force disagree.
    nanoflann_index<Q2> kd;
    brute_force_index<Q2> bf;
    expect_error([&] { (void)kd.add(Q2(1e200, 0.0)); }, errc::out_of_bounds, "above 1e150");
    expect_error([&] { (void)bf.add(Q2(1e200, 0.0)); }, errc::out_of_bounds, "above 1e150");
    kd.add(Q2(1.5, 0.0));
    std::vector<neighbor> out;
    expect_error([&] { kd.k_nearest(Q2(-1e154, -4.0), 1, out); }, errc::out_of_bounds,
                 "k_nearest query");
    // A ball whose draws or distances would overflow.
    expect_error([] { projected_ball<Q2>(Q2(1e308, 0.0), 1e308); }, errc::out_of_bounds,
                 "above 1e150");
    expect_error([] { projected_ball<Q2>(Q2(0.0, 0.0), 1e200); }, errc::out_of_bounds,
                 "above 1e150");
    // pca_box::contains inverts the axes by transposing them: they must be orthonormal.
    Eigen::Matrix2d singular;
    singular << -1, -1, -1, -1;
    expect_error([&] { pca_box<2>(Q2(0.36, 0.5), singular, Q2(0.001, 0.001)); },
                 errc::invalid_parameter, "orthonormal");
    // A box whose two checked corners c +- A h are finite, but whose corner c + A (h, -h) is
    // not: the draws near it overflowed (fuzz_regions, CI of stop 30).
    const double s = std::sqrt(0.5);
    Eigen::Matrix2d turned;
    turned << s, -s, s, s;
    const Q2 c(7e307, 0.0), h(8.5e307, 8.5e307);
    REQUIRE((c + turned * h).allFinite());
    REQUIRE((c - turned * h).allFinite());
    REQUIRE_FALSE((c + turned * Q2(h[0], -h[1])).allFinite());
    expect_error([&] { pca_box<2>(c, turned, h); }, errc::not_finite, "not finite");
}
