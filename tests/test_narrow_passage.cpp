// The synthetic narrow-passage problem (scenarios/oblique_slot.hpp): over 50 seeds and one
// sample budget, the PCA-based PRM against Gaussian, bridge-test and uniform sampling in the same
// Algorithm 2. Thresholds are explicit; the measured numbers are printed (doctest -s) and
// recorded in docs/narrow_passage.md.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include <pcaprm/pcaprm.hpp>
#include <pcaprm/scenarios/oblique_slot.hpp>

using namespace pcaprm;

namespace {
constexpr int seeds = 50;
constexpr std::size_t budget = 40000; // Table 1's MaxTrials

struct tally {
    int solved = 0;
    double median_samples = 0.0; // unsolved runs count the whole budget
};

template <int D, class Strategy>
tally run(const scenarios::oblique_slot<D>& world, Strategy strategy) {
    using Q = Eigen::Matrix<double, D, 1>;
    const auto space = box_space<D>::unit_cube();
    region_prm_parameters p;
    p.max_samples = budget;
    p.resolution = 0.0025; // a twelfth of the slot width
    std::vector<double> samples;
    tally t;
    for (unsigned seed = 0; seed < seeds; ++seed) {
        region_prm planner(space, world, ball_regions<Q>{}, strategy, p);
        std::mt19937_64 rng(seed);
        const auto r = planner.solve(world.start(), world.goal(), rng);
        t.solved += r.solved();
        samples.push_back(static_cast<double>(r.solved() ? r.samples : budget));
    }
    std::nth_element(samples.begin(), samples.begin() + seeds / 2, samples.end());
    t.median_samples = samples[seeds / 2];
    return t;
}

// ratio: PCA's median samples at least this many times fewer than the uniform and bridge
// baselines' (and gauss_ratio times fewer than the Gaussian's); 0: not asserted.
template <int D>
void compare(int narrow_dims, int min_solved, double ratio, double gauss_ratio) {
    using Q = Eigen::Matrix<double, D, 1>;
    typename scenarios::oblique_slot<D>::options o;
    o.narrow_dims = narrow_dims; // width 0.03, length 0.15: defaults
    const scenarios::oblique_slot<D> world(D, o);
    const Q sigma = Q::Constant(o.width);               // Gaussian / bridge spread: the slot width
    const tally pca = run<D>(world, pca_sampling<D>{}); // defaults: box +-3 sigma
    const tally gauss = run<D>(world, gaussian_sampling<D>{sigma});
    const tally bridge = run<D>(world, bridge_sampling<D>{sigma});
    const tally uni = run<D>(world, growth_region_sampling{});
    std::printf(
        "narrow passage %2d-D (%d narrow dirs): solved/50 pca %d gaussian %d bridge %d uniform %d; "
        "median samples pca %.0f gaussian %.0f bridge %.0f uniform %.0f\n",
        D, narrow_dims, pca.solved, gauss.solved, bridge.solved, uni.solved, pca.median_samples,
        gauss.median_samples, bridge.median_samples, uni.median_samples);
    CHECK(pca.solved >= min_solved);
    if (ratio <= 0.0) return;
    CHECK(gauss_ratio * pca.median_samples <= gauss.median_samples);
    CHECK(ratio * pca.median_samples <= bridge.median_samples);
    CHECK(ratio * pca.median_samples <= uni.median_samples);
}
} // namespace

// The Gaussian baseline draws in G_S of eq. 7 (balls of radius delta_I around the goal's
// component): in 6-D that finds the slot far more often than the old fixed goal ball did, so its
// ratio is asserted at 2x there (measured 2.3x; docs/narrow_passage.md).
TEST_CASE("narrow oblique slot, 6-D: PCA solves >= 95% with >= 3x fewer samples than bridge and "
          "uniform, >= 2x fewer than Gaussian in eq. 7's G_S") {
    compare<6>(5, 48, 3.0, 2.0);
}
TEST_CASE(
    "narrow oblique slot, 11-D: PCA solves >= 95% with >= 3x fewer samples than every baseline") {
    compare<11>(5, 48, 3.0, 3.0);
}
// In 2-D a corridor is found cheaply by every local sampler (the M_S ball around the goal hits it
// often), so the 3x ratio does not hold there and is not asserted; see
// docs/narrow_passage.md for the measured numbers.
TEST_CASE("narrow oblique corridor, 2-D: PCA solves >= 95%") {
    compare<2>(1, 48, 0.0, 0.0);
}
