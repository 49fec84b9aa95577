// Compile-time composition of strategies: mixture and filtered, with a user-written strategy.
#include <doctest/doctest.h>

#include <cmath>
#include <optional>
#include <random>
#include <type_traits>

#include <pcaprm/pcaprm.hpp>
#include <pcaprm/scenarios/oblique_slot.hpp>

using namespace pcaprm;

namespace {
using Q2 = Eigen::Vector2d;

// The least a strategy needs to be driven: a context with a configuration type.
struct fake_context {
    using configuration = Q2;
};
// A user strategy that returns a fixed point and counts what it is told.
struct tagged {
    double tag;
    int resets = 0, observed = 0, draws = 0;
    template <class Ctx>
    void reset(Ctx&) {
        ++resets;
    }
    template <class Ctx, class Rng>
    std::optional<typename Ctx::configuration> sample(Ctx&, Rng&) {
        ++draws;
        return Q2(tag, tag);
    }
    template <class Ctx>
    void observe(Ctx&, const typename Ctx::configuration&, bool) {
        ++observed;
    }
};

// A user strategy on the planner's real context: uniform draws in a box of side 0.2 around the
// goal (a "look near the goal" heuristic the library does not ship).
struct near_goal_box {
    template <class Ctx>
    void reset(Ctx&) {}
    template <class Ctx, random_engine Rng>
    std::optional<typename Ctx::configuration> sample(Ctx& ctx, Rng& rng) {
        const auto& g = ctx.goal();
        using C = typename Ctx::configuration;
        const box_region<C::RowsAtCompileTime> box(g.array() - 0.1, g.array() + 0.1);
        return uniform_sampler{}.sample(box, ctx.space(), ctx.checker(), rng);
    }
    template <class Ctx>
    void observe(Ctx&, const typename Ctx::configuration&, bool) {}
};
} // namespace

// No virtual call anywhere in a composed strategy.
static_assert(!std::is_polymorphic_v<mixture<pca_sampling<2>, near_goal_box>>);
static_assert(!std::is_polymorphic_v<filtered<pca_sampling<2>, bool (*)(const Q2&)>>);
static_assert(!std::is_polymorphic_v<mixture<mixture<pca_sampling<2>, growth_region_sampling>, tagged>>);

TEST_CASE("mixture: draws split by the weight; both parts see every reset and observe") {
    mixture m(tagged{1.0}, tagged{2.0}, 0.3);
    fake_context ctx;
    std::mt19937_64 rng(11);
    m.reset(ctx);
    const int n = 20000;
    int ones = 0;
    for (int i = 0; i < n; ++i) {
        const auto q = m.sample(ctx, rng);
        REQUIRE(q);
        ones += (*q)[0] == 1.0;
        m.observe(ctx, *q, false);
    }
    // Binomial(20000, 0.3): sd 0.0032; the bound is 4.6 sd.
    CHECK(std::abs(static_cast<double>(ones) / n - 0.3) < 0.015);
    CHECK(m.first().draws == ones);
    CHECK(m.second().draws == n - ones);
    CHECK(m.draws_first() == static_cast<std::size_t>(ones));
    CHECK(m.first().resets == 1);
    CHECK(m.second().resets == 1);
    CHECK(m.first().observed == n);
    CHECK(m.second().observed == n);
    CHECK_THROWS_AS(mixture(tagged{1.0}, tagged{2.0}, 1.5), pcaprm::error);
    CHECK_THROWS_AS(mixture(tagged{1.0}, tagged{2.0}, std::nan("")), pcaprm::error);
}

TEST_CASE("filtered: only samples the predicate keeps come out") {
    fake_context ctx;
    std::mt19937_64 rng(2);
    filtered f(mixture(tagged{0.1}, tagged{0.9}, 0.5), [](const Q2& q) { return q.x() > 0.5; });
    int kept = 0;
    for (int i = 0; i < 1000; ++i)
        if (const auto q = f.sample(ctx, rng)) {
            CHECK(q->x() == 0.9);
            ++kept;
        }
    CHECK(kept + static_cast<int>(f.rejected()) == 1000);
    CHECK(kept > 400);
    CHECK(kept < 600);
}

TEST_CASE("a mixture of the PCA strategy and a user strategy plans the 6-D oblique slot") {
    constexpr int D = 6;
    using Q = Eigen::Matrix<double, D, 1>;
    const auto space = box_space<D>::unit_cube();
    scenarios::oblique_slot<D> world(D, {.narrow_dims = D - 1});
    region_prm_parameters params;
    params.resolution = 0.005;
    params.max_samples = 40000;
    int solved = 0;
    std::size_t user_draws = 0, pca_draws = 0;
    for (unsigned seed = 1; seed <= 5; ++seed) {
        region_prm planner(space, world, ball_regions<Q>{},
                           mixture(pca_sampling<D>{}, near_goal_box{}, 0.8), params);
        std::mt19937_64 rng(seed);
        const auto r = planner.solve(world.start(), world.goal(), rng);
        if (r.solved()) {
            ++solved;
            CHECK(r.path.front() == world.start());
            CHECK(r.path.back() == world.goal());
        }
        pca_draws += planner.strategy().draws_first();
        user_draws += planner.strategy().draws_second();
    }
    CHECK(solved >= 4);
    // 80 / 20 between the parts (hundreds of draws per run).
    const double share =
        static_cast<double>(user_draws) / static_cast<double>(user_draws + pca_draws);
    CHECK(share > 0.15);
    CHECK(share < 0.25);
}
