#pragma once
// Uniform sampling: one draw from the region, kept if free (1 check per attempt).
#include <optional>

#include "sampler.hpp"

namespace pcaprm {

struct uniform_sampler {
    template <configuration_space Space, class R, class Checker, random_engine Rng>
    requires validity_predicate<Checker, configuration_t<Space>>
    [[nodiscard]] std::optional<configuration_t<Space>> sample(const R& region, const Space& space,
                                                               Checker& checker, Rng& rng) const {
        auto q = draw_in_bounds(region, space, rng);
        if (q && check_validity(checker, *q)) return q;
        return std::nullopt;
    }
};

} // namespace pcaprm
