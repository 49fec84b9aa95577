// Concept conformance: every component models its concept, and near-misses do not.
#include <doctest/doctest.h>

#include <pcaprm/pcaprm.hpp>
#include <pcaprm/scenarios/oblique_slot.hpp>

using namespace pcaprm;

namespace {
using Q2 = Eigen::Vector2d;

// The smallest configuration space, as documented in space/configuration_space.hpp.
struct line {
    using configuration = Eigen::Matrix<double, 1, 1>;
    static constexpr int dimension = 1;
    std::size_t dim() const { return 1; }
    configuration lower() const { return configuration::Zero(); }
    configuration upper() const { return configuration::Ones(); }
    double distance(const configuration& a, const configuration& b) const { return (a - b).norm(); }
    configuration interpolate(const configuration& a, const configuration& b, double t) const {
        return a + t * (b - a);
    }
};
struct line_without_distance {
    using configuration = Eigen::Matrix<double, 1, 1>;
    static constexpr int dimension = 1;
    std::size_t dim() const { return 1; }
    configuration lower() const { return configuration::Zero(); }
    configuration upper() const { return configuration::Ones(); }
    configuration interpolate(const configuration& a, const configuration&, double) const {
        return a;
    }
};
struct float_space : line {
    using configuration = Eigen::Matrix<float, 1, 1>; // not double: rejected
};
struct free_everywhere {
    bool is_valid(const Q2&) { return true; }
};
struct no_check {};
struct dot_region {
    bool contains(const Q2& q) const { return q == Q2(0.5, 0.5); }
    template <class G>
    std::optional<Q2> sample(G&) const {
        return Q2(0.5, 0.5);
    }
};
struct contains_only {
    bool contains(const Q2&) const { return true; }
};
struct always_free_strategy_missing_observe {
    template <class C>
    void reset(C&) {}
    template <class C, class G>
    std::optional<Q2> sample(C&, G&) {
        return std::nullopt;
    }
};
} // namespace

TEST_CASE("configuration_space accepts the documented minimal model and box_space") {
    static_assert(configuration_space<line>);
    static_assert(configuration_space<box_space<2>>);
    static_assert(configuration_space<box_space<11>>);
    static_assert(configuration_space<box_space<Eigen::Dynamic>>);
    static_assert(!configuration_space<line_without_distance>);
    static_assert(!configuration_space<float_space>);
    static_assert(!configuration_space<int>);
    CHECK(in_bounds(line{}, line::configuration::Constant(0.5)));
    CHECK_FALSE(in_bounds(line{}, line::configuration::Constant(1.5)));
}

TEST_CASE("regions, checkers, samplers and indices model their concepts") {
    static_assert(region<contains_only, Q2>);
    static_assert(!samplable_region<contains_only, Q2>);
    static_assert(samplable_region<dot_region, Q2>);
    static_assert(samplable_region<box_region<2>, Q2>);
    static_assert(samplable_region<pca_box<2>, Q2>);
    static_assert(samplable_region<projected_ball<Q2>, Q2>);
    static_assert(region_family<ball_regions<Q2>, Q2>);

    static_assert(state_validity_checker<free_everywhere, Q2>);
    static_assert(!state_validity_checker<no_check, Q2>);
    static_assert(state_validity_checker<scenarios::oblique_slot<2>, Q2>);
    static_assert(motion_validator<discrete_motion_validator<box_space<2>, free_everywhere>, Q2>);

    static_assert(region_sampler<uniform_sampler, box_region<2>, box_space<2>, free_everywhere>);
    static_assert(
        region_sampler<gaussian_sampler<2>, box_region<2>, box_space<2>, free_everywhere>);
    static_assert(region_sampler<bridge_sampler<2>, pca_box<2>, box_space<2>, free_everywhere>);

    static_assert(neighbor_index<nanoflann_index<Q2>, Q2>);
    static_assert(neighbor_index<brute_force_index<Q2>, Q2>);
    static_assert(!neighbor_index<std::vector<Q2>, Q2>);

    using planner = region_prm<box_space<2>, free_everywhere, ball_regions<Q2>, pca_sampling<2>>;
    static_assert(search_context<planner::context>);
    static_assert(goal_sampling_strategy<pca_sampling<2>, planner::context>);
    static_assert(goal_sampling_strategy<gaussian_sampling<2>, planner::context>);
    static_assert(goal_sampling_strategy<bridge_sampling<2>, planner::context>);
    static_assert(goal_sampling_strategy<growth_region_sampling, planner::context>);
    static_assert(!goal_sampling_strategy<always_free_strategy_missing_observe, planner::context>);
    CHECK(true); // the assertions above are compile-time
}
