#pragma once
// Axis-aligned box region [lower, upper], sampled uniformly.
#include <optional>

#include <Eigen/Core>

#include "../error.hpp"
#include "../random.hpp"
#include "region.hpp"

namespace pcaprm {

template <int Dim = Eigen::Dynamic>
class box_region {
public:
    using configuration = Eigen::Matrix<double, Dim, 1>;

    box_region(configuration lower, configuration upper)
        : lower_(std::move(lower)), upper_(std::move(upper)) {
        detail::require_dimension(upper_, lower_.size(), "box_region upper corner");
        detail::require_finite(lower_, "box_region lower corner");
        detail::require_finite(upper_, "box_region upper corner");
        if (!(upper_.array() >= lower_.array()).all())
            throw error(errc::invalid_parameter, "box_region needs lower <= upper");
        if (!(upper_ - lower_).allFinite()) // U(lower, upper) needs a finite width
            throw error(errc::not_finite, "box_region is too wide (upper - lower overflows)");
    }

    [[nodiscard]] bool contains(const configuration& q) const noexcept {
        return (q.array() >= lower_.array()).all() && (q.array() <= upper_.array()).all();
    }

    template <random_engine Rng>
    [[nodiscard]] std::optional<configuration> sample(Rng& rng) const {
        configuration q(lower_.size());
        for (Eigen::Index i = 0; i < q.size(); ++i)
            q[i] = uniform(rng, lower_[i], upper_[i]);
        return q;
    }

    [[nodiscard]] const configuration& lower() const noexcept { return lower_; }
    [[nodiscard]] const configuration& upper() const noexcept { return upper_; }

private:
    configuration lower_, upper_;
};

static_assert(samplable_region<box_region<3>, Eigen::Vector3d>);

} // namespace pcaprm
