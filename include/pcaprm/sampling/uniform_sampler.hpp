#pragma once
// Uniform sampling: one draw from the region, kept if free (1 check per attempt).
#include <optional>

#include "sampler.hpp"

namespace pcaprm {

struct uniform_sampler {
    template <configuration_space Space, class R, class Checker, random_engine Rng>
    [[nodiscard]] std::optional<configuration_t<Space>>
    sample(const R& region, const Space& space, counted_checker<Checker>& checker, Rng& rng) const {
        auto q = draw_in_bounds(region, space, rng);
        if (q && checker.is_valid(*q)) return q;
        return std::nullopt;
    }
};

} // namespace pcaprm
