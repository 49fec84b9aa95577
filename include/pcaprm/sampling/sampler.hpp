#pragma once
// Concept: a sampler that yields a free configuration from a region, or nothing.
//
// A sampler draws from a samplable_region and tests its draws with any validity_predicate (a
// checker with is_valid, or a callable). The planner passes a counted_checker, so every
// configuration checked is counted (the paper's "Samples"); a sampler does no counting of its own.
// Draws outside the space bounds, and lifts that fail, are rejected before any check.
//
// Smallest model:
//   struct first_draw { template <class R, class S, class C, class G>
//     std::optional<typename S::configuration> sample(const R& r, const S& s, C& c, G& g) const {
//       auto q = draw_in_bounds(r, s, g); if (q && c.is_valid(*q)) return q; return std::nullopt; }
//       };
#include <concepts>
#include <cstddef>
#include <optional>
#include <random>

#include "../region/region.hpp"
#include "../space/configuration_space.hpp"
#include "../validity/state_validity_checker.hpp"

namespace pcaprm {

template <class S, class R, class Space, class Checker, class Rng = std::mt19937_64>
concept region_sampler = configuration_space<Space> &&
    samplable_region<R, configuration_t<Space>, Rng> &&
    validity_predicate<Checker, configuration_t<Space>> &&
    requires(const S& s, const R& r, const Space& space, Checker& c, Rng& rng) {
    { s.sample(r, space, c, rng) } -> std::same_as<std::optional<configuration_t<Space>>>;
};

// How many region draws a sampler may reject (out of bounds, failed lift) before giving up.
inline constexpr std::size_t default_max_draws = 100;

// A draw from r inside the space bounds, or nothing after max_draws rejected draws.
template <configuration_space Space, class R, random_engine Rng>
requires samplable_region<R, configuration_t<Space>, Rng>
[[nodiscard]] std::optional<configuration_t<Space>>
draw_in_bounds(const R& r, const Space& space, Rng& rng,
               std::size_t max_draws = default_max_draws) {
    for (std::size_t i = 0; i < max_draws; ++i) {
        auto q = r.sample(rng);
        if (q && q->allFinite() && in_bounds(space, *q)) return q;
    }
    return std::nullopt;
}

} // namespace pcaprm
