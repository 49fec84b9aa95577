#pragma once
// Gaussian sampling (Boor, Overmars, van der Stappen 1999): draw c1 in the region and
// c2 = c1 + N(0, diag(sigma^2)); keep the free one if exactly one of the two is free. Concentrates
// samples near obstacle boundaries. Up to 2 checks per attempt; a c2 outside the space bounds
// counts as in collision without a check.
// sigma per coordinate: the authors' hand-arm values are 0.005 on arm controls, 0.1 on hand ones.
#include <optional>
#include <string>

#include <Eigen/Core>

#include "../error.hpp"
#include "sampler.hpp"

namespace pcaprm {

template <int Dim = Eigen::Dynamic>
class gaussian_sampler {
public:
    using vector = Eigen::Matrix<double, Dim, 1>;

    explicit gaussian_sampler(vector sigma) : sigma_(std::move(sigma)) {
        if (!(sigma_.array() > 0.0).all())
            throw error(errc::non_positive_radius, "gaussian_sampler sigma must be > 0");
    }

    template <configuration_space Space, class R, class Checker, random_engine Rng>
    requires validity_predicate<Checker, configuration_t<Space>>
    [[nodiscard]] std::optional<configuration_t<Space>> sample(const R& region, const Space& space,
                                                               Checker& checker, Rng& rng) const {
        auto c1 = draw_in_bounds(region, space, rng);
        if (!c1) return std::nullopt;
        detail::require_dimension(sigma_, c1->size(), "gaussian_sampler sigma");
        configuration_t<Space> c2(c1->size());
        fill_standard_normal(c2, rng);
        c2 = *c1 + sigma_.cwiseProduct(c2);
        const bool free1 = check_validity(checker, *c1);
        const bool free2 = in_bounds(space, c2) && check_validity(checker, c2);
        if (free1 && !free2) return c1;
        if (free2 && !free1) return c2;
        return std::nullopt;
    }

    [[nodiscard]] const vector& sigma() const noexcept { return sigma_; }

private:
    vector sigma_;
};

} // namespace pcaprm
