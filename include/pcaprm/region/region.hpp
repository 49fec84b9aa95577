#pragma once
// Concepts: a region of configuration space, and one that can be sampled.
//
// A region answers contains(q). A samplable region draws a configuration with the caller's engine;
// the draw is std::optional because some regions are defined through a projection and map a point
// back by a lift (inverse kinematics for the hand-arm) that may fail. A draw may fall outside the
// space bounds: samplers reject those without collision-checking them.
//
// Smallest models:
//   struct everywhere { bool contains(const Eigen::Vector2d&) const { return true; } };
//   struct dot { std::optional<Eigen::Vector2d> sample(auto&) const { return Eigen::Vector2d(0.5,
//   0.5); }
//                bool contains(const Eigen::Vector2d& q) const { return q == Eigen::Vector2d(0.5,
//                0.5); } };
#include <concepts>
#include <optional>
#include <random>

#include "../random.hpp"

namespace pcaprm {

template <class R, class Q>
concept region = requires(const R& r, const Q& q) {
    { r.contains(q) } -> std::convertible_to<bool>;
};

// Checked with std::mt19937_64 as the archetype engine; models are templates over the engine.
template <class R, class Q, class Rng = std::mt19937_64>
concept samplable_region = region<R, Q> && random_engine<Rng> && requires(const R& r, Rng& rng) {
    { r.sample(rng) } -> std::same_as<std::optional<Q>>;
};

} // namespace pcaprm
