// Screened and lazy edges (region_prm_parameters::edges, issue 18 item 2): what the roadmap makes,
// that every returned path re-verifies, that the search recovers from edges found in collision,
// determinism, and that screening saves motion checks against the eager planner on the same
// seeds.
#include <doctest/doctest.h>

#include <random>
#include <vector>

#include <pcaprm/pcaprm.hpp>
#include <pcaprm/scenarios/oblique_slot.hpp>

#include "planar_worlds.hpp"

using namespace pcaprm;

namespace {
using pcaprm_test::path_free;

constexpr int slot_dim = 6;
using slot_q = Eigen::Matrix<double, slot_dim, 1>;
scenarios::oblique_slot<slot_dim> slot_world() {
    scenarios::oblique_slot<slot_dim>::options o;
    o.narrow_dims = slot_dim - 1;
    return scenarios::oblique_slot<slot_dim>(slot_dim, o);
}
region_prm_parameters slot_parameters(edge_evaluation edges) {
    region_prm_parameters p;
    p.max_samples = 20000;
    p.resolution = 0.005;
    p.edges = edges;
    return p;
}
} // namespace

TEST_CASE("roadmap: deferred edges are made unchecked and join components; a screen refuses what "
          "it sees") {
    using Q2 = Eigen::Vector2d;
    const auto space = box_space<2>::unit_cube();
    pcaprm_test::wall_with_gap world;
    SUBCASE("deferred: through the wall, unchecked") {
        roadmap<box_space<2>, brute_force_index<Q2>> rm(space, roadmap_parameters{});
        const auto a = rm.add_vertex(Q2(0.2, 0.2));
        deferred_motion deferred;
        const auto b = rm.add(Q2(0.8, 0.2), deferred);
        CHECK(rm.same_component(a, b));
        REQUIRE(rm.num_edges() == 1);
        CHECK_FALSE(rm.edge(a, b).checked);
        CHECK_FALSE(rm.edge(a, b).verified);
    }
    SUBCASE("screened: the wall is 0.1 thick, the screen's step 0.02") {
        roadmap<box_space<2>, brute_force_index<Q2>> rm(space, roadmap_parameters{});
        discrete_motion_validator screen(space, world, 0.02);
        screened_motion<decltype(screen)> screened{&screen};
        const auto a = rm.add_vertex(Q2(0.2, 0.2));
        const auto b = rm.add(Q2(0.8, 0.2), screened);
        CHECK_FALSE(rm.same_component(a, b));
        CHECK(rm.num_edges() == 0);
        CHECK(screen.failed_motions() == 1);
        // c sees a (made, but not fully checked) and not b (through the wall: refused).
        const auto c = rm.add(Q2(0.3, 0.5), screened);
        CHECK(rm.same_component(a, c));
        CHECK_FALSE(rm.same_component(b, c));
        CHECK_FALSE(rm.edge(a, c).checked);
        CHECK(screen.motions() == 3);
        CHECK(screen.failed_motions() == 2);
    }
    SUBCASE("eager edges are checked") {
        roadmap<box_space<2>, brute_force_index<Q2>> rm(space, roadmap_parameters{});
        discrete_motion_validator mv(space, world, 0.005);
        const auto a = rm.add_vertex(Q2(0.2, 0.2));
        const auto c = rm.add(Q2(0.3, 0.5), mv);
        CHECK(rm.edge(a, c).checked);
        CHECK_FALSE(rm.edge(a, c).verified);
    }
}

TEST_CASE("lazy and screened edges: every returned path re-verifies at 10x finer resolution") {
    const auto world = slot_world();
    const auto space = box_space<slot_dim>::unit_cube();
    for (const auto edges : {edge_evaluation::screened, edge_evaluation::lazy}) {
        CAPTURE(static_cast<int>(edges));
        auto p = slot_parameters(edges);
        // Plain lazy edges grow large roadmaps that fail (docs/paper.md, 1b): a smaller budget
        // keeps this test short under the sanitizers (-O0).
        if (edges == edge_evaluation::lazy) p.max_samples = 3000;
        int solved = 0;
        std::size_t lazy_rejected = 0;
        auto check = [&](auto strategy) {
            for (unsigned seed = 0; seed < 5; ++seed) {
                region_prm planner(space, world, ball_regions<slot_q>{}, strategy, p);
                std::mt19937_64 rng(seed);
                const auto r = planner.solve(world.start(), world.goal(), rng);
                lazy_rejected += r.lazy_rejected_edges;
                CHECK(r.lazy_rejected_edges <= r.failed_motions);
                CHECK(r.failed_motion_config_checks <= r.motion_config_checks);
                if (!r.solved()) continue;
                ++solved;
                CHECK(r.path.front() == world.start());
                CHECK(r.path.back() == world.goal());
                auto checker = world;
                CHECK(path_free(space, checker, r.path, p.resolution / 10.0));
            }
        };
        check(pca_sampling<slot_dim>{});
        check(gaussian_sampling<slot_dim>{slot_q::Constant(0.03)});
        check(growth_region_sampling{});
        MESSAGE(static_cast<int>(edges), ": ", solved, " of 15 solved, ", lazy_rejected,
                " lazy edges removed");
        CHECK(solved >= (edges == edge_evaluation::lazy ? 2 : 5));
        // Plain lazy edges run into the wall and are removed; the search goes on around them.
        if (edges == edge_evaluation::lazy) CHECK(lazy_rejected > 0);
    }
}

TEST_CASE("lazy and screened edges: same seed, same result") {
    const auto world = slot_world();
    const auto space = box_space<slot_dim>::unit_cube();
    for (const auto edges : {edge_evaluation::screened, edge_evaluation::lazy}) {
        const auto p = slot_parameters(edges);
        auto run = [&](unsigned seed) {
            region_prm planner(space, world, ball_regions<slot_q>{}, pca_sampling<slot_dim>{}, p);
            std::mt19937_64 rng(seed);
            return planner.solve(world.start(), world.goal(), rng);
        };
        const auto a = run(4), b = run(4);
        CHECK(a.samples == b.samples);
        CHECK(a.motion_config_checks == b.motion_config_checks);
        CHECK(a.lazy_rejected_edges == b.lazy_rejected_edges);
        CHECK(a.path == b.path);
    }
}

TEST_CASE("screened edges check fewer configurations than eager ones on the same seeds, and solve "
          "as often") {
    const auto world = slot_world();
    const auto space = box_space<slot_dim>::unit_cube();
    struct totals {
        int solved = 0;
        std::size_t motion_checks = 0, failed = 0;
    };
    auto run = [&](edge_evaluation edges) {
        totals t;
        const auto p = slot_parameters(edges);
        for (unsigned seed = 0; seed < 10; ++seed) {
            region_prm planner(space, world, ball_regions<slot_q>{}, pca_sampling<slot_dim>{}, p);
            std::mt19937_64 rng(seed);
            const auto r = planner.solve(world.start(), world.goal(), rng);
            t.solved += r.solved();
            t.motion_checks += r.motion_config_checks;
            t.failed += r.failed_motion_config_checks;
        }
        return t;
    };
    const totals eager = run(edge_evaluation::eager), screened = run(edge_evaluation::screened);
    MESSAGE("eager: ", eager.solved, " solved, ", eager.motion_checks, " motion checks (",
            eager.failed, " on failed motions); screened: ", screened.solved, " solved, ",
            screened.motion_checks, " (", screened.failed, ")");
    CHECK(eager.solved >= 8);
    CHECK(screened.solved >= eager.solved - 1);
    CHECK(static_cast<double>(screened.motion_checks) <
          0.8 * static_cast<double>(eager.motion_checks));
}

TEST_CASE("lazy_screen below 1 or not finite is refused by name") {
    region_prm_parameters p;
    p.lazy_screen = 0.5;
    CHECK_THROWS_WITH_AS(p.validate(), "pcaprm: invalid parameter: lazy_screen must be >= 1",
                         pcaprm::error);
    p.lazy_screen = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH_AS(p.validate(),
                         doctest::Contains("lazy_screen must be a finite number > 0, got NaN"),
                         pcaprm::error);
    p.lazy_screen = std::numeric_limits<double>::infinity();
    CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("lazy_screen must be a finite number"),
                         pcaprm::error);
    p.resolution = 10.0;
    p.lazy_screen = 1e308; // finite, but the screen's step 1e308 x 10 is not
    CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("lazy_screen x resolution"),
                         pcaprm::error);
    p.lazy_screen = 1.0;
    CHECK_NOTHROW(p.validate());
    p.resolution = 0.01;
}
