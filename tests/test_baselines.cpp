// The baselines' region G_S (eq. 7 and the authors' variant), both sample counts, Kautham's
// power-of-two edge subdivision, and the parameters that select them.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include <pcaprm/pcaprm.hpp>

#include "planar_worlds.hpp"

using namespace pcaprm;

namespace {
using Q2 = Eigen::Vector2d;
using pcaprm_test::wall_with_gap;

// A strategy that draws from one of the context's baseline regions and records, for every
// draw, whether its centre is a node of the goal's component, whether it is the goal itself,
// and its radius.
struct probe {
    baseline_region where = baseline_region::component_ball;
    std::size_t draws = 0, centre_in_component = 0, centre_is_goal = 0, component_size_sum = 0;
    std::vector<double> radii{};
    template <class Ctx>
    void reset(Ctx&) {}
    template <class Ctx, class Rng>
    std::optional<typename Ctx::configuration> sample(Ctx& ctx, Rng& rng) {
        auto record = [&](const auto& region) {
            ++draws;
            radii.push_back(region.radius());
            const auto& c = region.centre_configuration();
            const auto& members = ctx.graph().component_members(ctx.goal_vertex());
            component_size_sum += members.size();
            for (auto v : members)
                if (ctx.graph()[v] == c) {
                    ++centre_in_component;
                    break;
                }
            if (c == ctx.goal()) ++centre_is_goal;
            return uniform_sampler{}.sample(region, ctx.space(), ctx.checker(), rng);
        };
        if (where == baseline_region::component_ball) return record(ctx.component_region(rng));
        if (where == baseline_region::authors_2013)
            return record(ctx.authors_component_region(rng));
        return record(ctx.goal_region());
    }
    template <class Ctx>
    void observe(Ctx&, const typename Ctx::configuration&, bool) {}
};
} // namespace

TEST_CASE("G_S of eq. 7: centred on a node of the goal's component, radius delta_I") {
    const auto space = box_space<2>::unit_cube();
    wall_with_gap world;
    region_prm_parameters p;
    p.delta_i = 0.05;
    p.delta_r = 0.2;
    p.max_samples = 3000;
    p.interpolated_samples = 0;
    p.connect_query_probability = 0.0;
    region_prm planner(space, world, ball_regions<Q2>{}, probe{baseline_region::component_ball}, p);
    std::mt19937_64 rng(3);
    (void)planner.solve(Q2(0.1, 0.2), Q2(0.9, 0.2), rng); // through the wall, not the gap
    const probe& pr = planner.strategy();
    REQUIRE(pr.draws > 100);
    CHECK(pr.centre_in_component == pr.draws);
    for (double r : pr.radii)
        CHECK(r == p.delta_i);
    // The component grows beyond the goal, and centres spread over it: the goal is drawn about
    // 1/|component| of the time, far less than the authors' 20% goal bias.
    CHECK(pr.component_size_sum > 2 * pr.draws);
    CHECK(static_cast<double>(pr.centre_is_goal) < 0.5 * static_cast<double>(pr.draws));
}

TEST_CASE("the authors' G_S: goal with probability goal_bias, radius delta_I times U(0, 1]") {
    const auto space = box_space<2>::unit_cube();
    wall_with_gap world;
    region_prm_parameters p;
    p.delta_i = 0.05;
    p.max_samples = 4000;
    p.goal_bias = 0.2;
    p.interpolated_samples = 0;
    region_prm planner(space, world, ball_regions<Q2>{}, probe{baseline_region::authors_2013}, p);
    std::mt19937_64 rng(5);
    (void)planner.solve(Q2(0.1, 0.2), Q2(0.9, 0.2), rng); // through the wall, not the gap
    const probe& pr = planner.strategy();
    REQUIRE(pr.draws > 500);
    CHECK(pr.centre_in_component == pr.draws);
    const double goal_share = static_cast<double>(pr.centre_is_goal) / pr.draws;
    CHECK(goal_share > 0.15); // 20% by the bias plus its turn among the nodes, minus noise
    CHECK(goal_share < 0.5);
    double mean = 0.0;
    for (double r : pr.radii) {
        CHECK(r > 0.0);
        CHECK(r <= p.delta_i);
        mean += r;
    }
    mean /= static_cast<double>(pr.radii.size());
    CHECK(mean == doctest::Approx(0.5 * p.delta_i).epsilon(0.1)); // E[U(0, 1]] = 1/2
}

TEST_CASE("the fixed goal ball (not the paper's): centre the goal, radius delta_G or delta_R") {
    const auto space = box_space<2>::unit_cube();
    wall_with_gap world;
    region_prm_parameters p;
    p.delta_r = 0.2;
    p.max_samples = 500;
    region_prm planner(space, world, ball_regions<Q2>{}, probe{baseline_region::fixed_goal_ball},
                       p);
    std::mt19937_64 rng(7);
    (void)planner.solve(Q2(0.1, 0.2), Q2(0.9, 0.2), rng); // through the wall, not the gap
    const probe& pr = planner.strategy();
    REQUIRE(pr.draws > 50);
    CHECK(pr.centre_is_goal == pr.draws);
    for (double r : pr.radii)
        CHECK(r == p.delta_r);
}

TEST_CASE("both sample counts: checks (the caption) and attempts (the authors'), either one as "
          "the budget") {
    const auto space = box_space<2>::unit_cube();
    // Never solvable: a closed wall, so the budget ends every run.
    struct closed_wall {
        bool is_valid(const Q2& q) const { return !(q.x() >= 0.45 && q.x() <= 0.55); }
    } world;
    region_prm_parameters p;
    p.max_samples = 2000;
    for (const auto budget : {sample_counting::checks, sample_counting::attempts}) {
        CAPTURE(static_cast<int>(budget));
        p.budget = budget;
        region_prm planner(space, world, ball_regions<Q2>{},
                           gaussian_sampling<2>{Q2::Constant(0.03)}, p);
        std::mt19937_64 rng(2);
        const auto r = planner.solve(Q2(0.1, 0.1), Q2(0.9, 0.9), rng);
        CHECK(r.status == plan_status::budget_exhausted);
        // A Gaussian attempt checks 1 or 2 configurations; M_S and line samples check 1.
        CHECK(r.attempts < r.samples);
        CHECK(r.samples <= 2 * r.attempts);
        const std::size_t used = budget == sample_counting::checks ? r.samples : r.attempts;
        CHECK(used >= p.max_samples);
        CHECK(used <= p.max_samples + 1);
    }
}

namespace {
// Counts its calls; one checked uniform draw each.
struct counting_strategy {
    std::size_t calls = 0;
    template <class Ctx>
    void reset(Ctx&) {}
    template <class Ctx, class Rng>
    std::optional<typename Ctx::configuration> sample(Ctx& ctx, Rng& rng) {
        ++calls;
        const Q2 q(uniform01(rng), uniform01(rng));
        if (ctx.checker().is_valid(q)) return q;
        return std::nullopt;
    }
    template <class Ctx>
    void observe(Ctx&, const typename Ctx::configuration&, bool) {}
};
} // namespace

TEST_CASE("k_VS and k_MS count draws, or free samples (at most draws_per_free per sample)") {
    // Only the start and the goal are free: every draw collides, so a round makes k draws, or
    // k * draws_per_free when k counts free samples.
    struct only_ends {
        bool is_valid(const Q2& q) const {
            return (q - Q2(0.1, 0.2)).norm() < 1e-12 || (q - Q2(0.9, 0.2)).norm() < 1e-12;
        }
    } world;
    const auto space = box_space<2>::unit_cube();
    region_prm_parameters p;
    p.max_samples = 900;
    p.interpolated_samples = 0;
    p.k_vs = 2;
    p.k_ms = 1;
    p.draws_per_free = 4;
    const auto share = [&](bool free_vs, bool free_ms) {
        p.count_free_vs = free_vs;
        p.count_free_ms = free_ms;
        region_prm planner(space, world, ball_regions<Q2>{}, counting_strategy{}, p);
        std::mt19937_64 rng(9);
        const auto r = planner.solve(Q2(0.1, 0.2), Q2(0.9, 0.2), rng);
        CHECK(r.status == plan_status::budget_exhausted);
        return static_cast<double>(planner.strategy().calls) / static_cast<double>(r.samples);
    };
    CHECK(share(false, false) == doctest::Approx(2.0 / 3.0).epsilon(0.01)); // 2 + 1 per round
    CHECK(share(true, false) == doctest::Approx(8.0 / 9.0).epsilon(0.01));  // 8 + 1
    CHECK(share(false, true) == doctest::Approx(2.0 / 6.0).epsilon(0.01));  // 2 + 4
    CHECK(share(true, true) == doctest::Approx(8.0 / 12.0).epsilon(0.01));  // 8 + 4
    p.count_free_vs = true;
    p.draws_per_free = 0;
    CHECK_THROWS_AS(p.validate(), error);
}

TEST_CASE("edge subdivision: resolution (ceil(d/step) parts) and Kautham's power of two") {
    using enum motion_subdivision;
    const std::uint64_t cap = default_max_checks_per_motion;
    CHECK(motion_parts(0.0, 0.1, resolution, cap) == 0);
    CHECK(motion_parts(0.25, 0.1, resolution, cap) == 3);
    CHECK(motion_parts(1.0, 0.1, resolution, cap) == 10);
    // Kautham: N = 2^ceil(log2(floor(d / step) + 2)) points r = k / N, k = 0 .. N-1.
    CHECK(motion_parts(0.0, 0.5, power_of_two, cap) == 2);
    CHECK(motion_parts(0.3, 0.5, power_of_two, cap) == 2);  // floor 0 + 2 = 2
    CHECK(motion_parts(0.5, 0.5, power_of_two, cap) == 4);  // 1 + 2 = 3 -> 4
    CHECK(motion_parts(1.2, 0.5, power_of_two, cap) == 4);  // 2 + 2 = 4
    CHECK(motion_parts(3.4, 0.5, power_of_two, cap) == 8);  // 6 + 2 = 8
    CHECK(motion_parts(3.5, 0.5, power_of_two, cap) == 16); // 7 + 2 = 9 -> 16
    // Work that would grow without bound is refused with an error naming the cap.
    CHECK_THROWS_AS((void)motion_parts(1.0, 1e-20, resolution, cap), error);
    CHECK_THROWS_AS((void)motion_parts(std::nan(""), 0.1, resolution, cap), error);
    CHECK_THROWS_AS((void)motion_parts(1e300, 1e-300, power_of_two, cap), error);

    // The validator checks the N - 1 interior points, measured in its own metric.
    const auto space = box_space<2>::unit_cube();
    struct counting {
        std::size_t n = 0;
        bool is_valid(const Q2&) {
            ++n;
            return true;
        }
    } checker;
    struct doubled { // a metric twice the space's
        double operator()(const box_space<2>& s, const Q2& a, const Q2& b) const {
            return 2.0 * s.distance(a, b);
        }
    };
    discrete_motion_validator mv(space, checker, 0.5, power_of_two, doubled{});
    CHECK(mv.is_valid(Q2(0.0, 0.0), Q2(0.6, 0.0))); // d = 1.2: N = 4, 3 interior points
    CHECK(checker.n == 3);
    discrete_motion_validator fine(space, checker, 0.01);
    checker.n = 0;
    CHECK(fine.is_valid(Q2(0.0, 0.0), Q2(0.6, 0.0))); // 60 parts, 59 interior points
    CHECK(checker.n == 59);
    CHECK_THROWS_AS(discrete_motion_validator(space, checker, INFINITY), error);
}

TEST_CASE("parameters: non-finite radii and resolutions are refused by name") {
    region_prm_parameters p;
    p.resolution = INFINITY;
    CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("motion resolution"), error);
    p = {};
    p.delta_g = NAN;
    CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("delta_G"), error);
    p = {};
    p.delta_r = INFINITY;
    CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("delta_R"), error);
    p = {};
    p.max_checks_per_motion = 0;
    CHECK_THROWS_AS(p.validate(), error);
}
