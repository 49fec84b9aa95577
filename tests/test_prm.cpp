// Roadmap components and A*, the planner on simple worlds, path validity, determinism, Algorithm 1.
#include <doctest/doctest.h>

#include <random>
#include <vector>

#include <pcaprm/pcaprm.hpp>
#include <pcaprm/scenarios/oblique_slot.hpp>

#include "planar_worlds.hpp"

using namespace pcaprm;

namespace {
using Q2 = Eigen::Vector2d;
struct free_everywhere {
    bool is_valid(const Q2&) const { return true; }
};
using pcaprm_test::wall_with_gap;

using pcaprm_test::path_free;
} // namespace

TEST_CASE("roadmap: PRM-ADD connects free neighbours, components merge, A* finds the path") {
    const auto space = box_space<2>::unit_cube();
    wall_with_gap world;
    roadmap<box_space<2>, brute_force_index<Q2>> rm(space, roadmap_parameters{});
    discrete_motion_validator mv(space, world, 0.005);
    const auto a = rm.add_vertex(Q2(0.2, 0.2));
    const auto b = rm.add(Q2(0.8, 0.2), mv); // blocked by the wall
    CHECK_FALSE(rm.same_component(a, b));
    CHECK(rm.num_edges() == 0);
    const auto c = rm.add(Q2(0.3, 0.5), mv); // sees a
    CHECK(rm.same_component(a, c));
    CHECK_FALSE(rm.solve(a, b).has_value());
    const auto d = rm.add(Q2(0.7, 0.5), mv); // through the gap to c, and to b
    CHECK(rm.same_component(a, b));
    CHECK(rm.same_component(d, b));
    CHECK(rm.component_members(a).size() == 4);
    const auto vertices = rm.solve(a, b);
    REQUIRE(vertices.has_value());
    const auto path = std::optional(rm.configurations(*vertices));
    CHECK(path->front() == Q2(0.2, 0.2));
    CHECK(path->back() == Q2(0.8, 0.2));
    CHECK(path_free(space, world, *path, 0.0005));
}

TEST_CASE("planner: a free world is solved by the direct segment, with zero samples") {
    const auto space = box_space<2>::unit_cube();
    free_everywhere world;
    region_prm planner(space, world, ball_regions<Q2>{}, pca_sampling<2>{});
    std::mt19937_64 rng(1);
    const auto r = planner.solve(Q2(0.1, 0.1), Q2(0.9, 0.9), rng);
    CHECK(r.solved());
    CHECK(r.samples == 0);
    CHECK(r.path.size() == 2);
    CHECK(r.nodes == 2);
    CHECK(r.edges == 1);
}

TEST_CASE("every path returned re-verifies at 10x finer resolution, for every sampler") {
    constexpr int D = 6;
    using Q = Eigen::Matrix<double, D, 1>;
    scenarios::oblique_slot<D>::options o;
    o.narrow_dims = D - 1;
    const scenarios::oblique_slot<D> world(D, o);
    const auto space = box_space<D>::unit_cube();
    region_prm_parameters p;
    p.max_samples = 20000;
    p.resolution = 0.005;
    int solved = 0;
    auto check = [&](auto strategy) {
        for (unsigned seed = 0; seed < 5; ++seed) {
            region_prm planner(space, world, ball_regions<Q>{}, strategy, p);
            std::mt19937_64 rng(seed);
            const auto r = planner.solve(world.start(), world.goal(), rng);
            if (!r.solved()) continue;
            ++solved;
            CHECK(r.path.front() == world.start());
            CHECK(r.path.back() == world.goal());
            auto checker = world;
            CHECK(path_free(space, checker, r.path, p.resolution / 10.0));
            CHECK(r.collision_checks >= r.samples + r.motion_config_checks);
            CHECK(r.nodes == r.free_samples + 2);
        }
    };
    check(pca_sampling<D>{});
    check(gaussian_sampling<D>{Q::Constant(0.03)});
    check(bridge_sampling<D>{Q::Constant(0.03)});
    check(growth_region_sampling{});
    // The fixed goal ball (not the paper's G_S) and the authors' variant of eq. 7.
    check(gaussian_sampling<D>{Q::Constant(0.03), baseline_region::authors_2013});
    check(bridge_sampling<D>{Q::Constant(0.03), 1, baseline_region::authors_2013});
    check(gaussian_sampling<D>{Q::Constant(0.03), baseline_region::fixed_goal_ball});
    CHECK(solved >= 5); // at least the PCA runs
}

TEST_CASE("same seed, same result; another seed, another roadmap") {
    constexpr int D = 6;
    using Q = Eigen::Matrix<double, D, 1>;
    scenarios::oblique_slot<D>::options o;
    o.narrow_dims = D - 1;
    const scenarios::oblique_slot<D> world(D, o);
    const auto space = box_space<D>::unit_cube();
    region_prm_parameters p;
    p.resolution = 0.005;
    auto run = [&](unsigned seed) {
        region_prm planner(space, world, ball_regions<Q>{}, pca_sampling<D>{}, p);
        std::mt19937_64 rng(seed);
        return planner.solve(world.start(), world.goal(), rng);
    };
    const auto a = run(4), b = run(4), c = run(5);
    CHECK(a.solved());
    CHECK(a.samples == b.samples);
    CHECK(a.edges == b.edges);
    CHECK(a.path == b.path);
    CHECK((a.samples != c.samples || a.path != c.path));
}

TEST_CASE("Algorithm 1: V_S aligns with an oblique corridor and samples it far better than its "
          "bounding ball") {
    // 3-D corridor narrow in 2 directions along axis u; S starts with a few free points near the
    // goal.
    constexpr int D = 3;
    using Q = Eigen::Vector3d;
    scenarios::oblique_slot<D>::options o;
    o.narrow_dims = 2;
    o.length = 0.4;
    const scenarios::oblique_slot<D> world(D, o);
    const auto space = box_space<D>::unit_cube();
    std::mt19937_64 rng(8);
    auto checker = world;
    std::size_t checks = 0, ball_checks = 0;
    counted_checker<scenarios::oblique_slot<D>> counted(checker, checks);
    adaptive_pca_sampler<D> vs(D, {3.0, 1e-3});
    const projected_ball<Q> ball(world.goal(), 0.1);
    counted_checker<scenarios::oblique_slot<D>> ball_counted(checker, ball_checks);
    while (vs.set_size() < 4)
        if (auto q = uniform_sampler{}.sample(ball, space, ball_counted, rng)) vs.add(*q);
    const double ball_free_rate = double(vs.set_size()) / double(ball_checks);
    const auto free = pca_based_sampling(vs, space, counted, rng, 2000);
    const double vs_free_rate = double(free.size()) / double(checks);
    MESSAGE("free rate: V_S " << vs_free_rate << ", ball around the goal " << ball_free_rate);
    CHECK(vs_free_rate > 3.0 * ball_free_rate);
    CHECK(std::abs(vs.box().axes().col(0).dot(world.axis())) > 0.95);
    CHECK(vs.set_size() == 4 + free.size());
    CHECK(vs.recomputations() > 10);
}
