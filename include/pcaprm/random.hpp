#pragma once
// Random draws. Every draw in pcaprm comes from an engine the caller owns and seeds; nothing here
// keeps state. Distributions are constructed per call: std::*_distribution objects are cheap, and
// this keeps samplers copyable and const-callable.
#include <cmath>
#include <concepts>
#include <random>
#include <type_traits>

#include <Eigen/Core>

#include "error.hpp"

namespace pcaprm {

template <class G>
concept random_engine = std::uniform_random_bit_generator<std::remove_reference_t<G>>;

template <random_engine Rng>
[[nodiscard]] double uniform01(Rng& rng) {
    return std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}
template <random_engine Rng>
[[nodiscard]] double uniform(Rng& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}
template <random_engine Rng>
[[nodiscard]] double standard_normal(Rng& rng) {
    return std::normal_distribution<double>(0.0, 1.0)(rng);
}

// Fill v (already sized) with i.i.d. N(0,1).
template <class Vec, random_engine Rng>
void fill_standard_normal(Eigen::MatrixBase<Vec>& v, Rng& rng) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
        v[i] = standard_normal(rng);
}

// Uniform point in the unit ball of v.size() dimensions: Gaussian direction, radius u^(1/k).
template <class Vec, random_engine Rng>
void fill_uniform_in_unit_ball(Eigen::MatrixBase<Vec>& v, Rng& rng) {
    // A 0-D ball has no direction to draw: refuse it instead of looping for ever.
    if (v.size() == 0) throw error(errc::dimension_mismatch, "uniform draw in a 0-D ball");
    double n2 = 0.0;
    do {
        fill_standard_normal(v, rng);
        n2 = v.squaredNorm();
    } while (n2 == 0.0);
    const double r = std::pow(uniform01(rng), 1.0 / static_cast<double>(v.size()));
    v *= r / std::sqrt(n2);
}

} // namespace pcaprm
