#pragma once
// Bridge-test sampling (Hsu, Jiang, Reif, Sun 2003): draw c1 in the region; if it collides, draw
// c2 = c1 + N(0, diag(sigma^2)); if that collides too, the "bridge" c1-c2 crosses a narrow
// passage when a point between them is free. Hsu's test checks the midpoint (bridge_points = 1);
// the authors' code checks up to 10 random points on the segment and keeps the first free one.
// Out-of-bounds endpoints count as obstacles without a check.
#include <optional>

#include <Eigen/Core>

#include "../error.hpp"
#include "sampler.hpp"

namespace pcaprm {

template <int Dim = Eigen::Dynamic>
class bridge_sampler {
public:
    using vector = Eigen::Matrix<double, Dim, 1>;

    explicit bridge_sampler(vector sigma, int bridge_points = 1)
        : sigma_(std::move(sigma)), points_(bridge_points) {
        if (!(sigma_.array() > 0.0).all())
            throw error(errc::non_positive_radius, "bridge_sampler sigma must be > 0");
        if (points_ < 1)
            throw error(errc::invalid_parameter, "bridge_sampler needs >= 1 bridge point");
    }

    template <configuration_space Space, class R, class Checker, random_engine Rng>
    requires validity_predicate<Checker, configuration_t<Space>>
    [[nodiscard]] std::optional<configuration_t<Space>> sample(const R& region, const Space& space,
                                                               Checker& checker, Rng& rng) const {
        auto c1 = draw_in_bounds(region, space, rng);
        if (!c1 || check_validity(checker, *c1)) return std::nullopt;
        detail::require_dimension(sigma_, c1->size(), "bridge_sampler sigma");
        configuration_t<Space> c2(c1->size());
        fill_standard_normal(c2, rng);
        c2 = *c1 + sigma_.cwiseProduct(c2);
        if (in_bounds(space, c2) && check_validity(checker, c2)) return std::nullopt;
        for (int i = 0; i < points_; ++i) {
            const double t = points_ == 1 ? 0.5 : uniform01(rng);
            configuration_t<Space> m = space.interpolate(*c1, c2, t);
            if (in_bounds(space, m) && check_validity(checker, m)) return m;
        }
        return std::nullopt;
    }

    [[nodiscard]] const vector& sigma() const noexcept { return sigma_; }
    [[nodiscard]] int bridge_points() const noexcept { return points_; }

private:
    vector sigma_;
    int points_;
};

} // namespace pcaprm
