#pragma once
// A bounded box of R^n with the Euclidean metric and straight-line interpolation. Models
// configuration_space. The hand-arm planning space of the paper is box_space<11> over [0,1]^11
// controls; a point robot in a unit cube is box_space<D>::unit_cube().
#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "../error.hpp"
#include "configuration_space.hpp"

namespace pcaprm {

template <int Dim = Eigen::Dynamic>
class box_space {
public:
    using configuration = Eigen::Matrix<double, Dim, 1>;
    static constexpr int dimension = Dim;

    box_space(configuration lower, configuration upper)
        : lower_(std::move(lower)), upper_(std::move(upper)) {
        detail::require_dimension(upper_, lower_.size(), "box_space upper bound");
        if (Dim != Eigen::Dynamic) detail::require_dimension(lower_, Dim, "box_space lower bound");
        if (lower_.size() == 0) throw error(errc::invalid_parameter, "box_space of dimension 0");
        detail::require_finite(lower_, "box_space lower bound");
        detail::require_finite(upper_, "box_space upper bound");
        if (!(upper_ - lower_).allFinite())
            throw error(errc::not_finite, "box_space is too wide (upper - lower overflows)");
        if (!(upper_.array() > lower_.array()).all())
            throw error(errc::invalid_parameter,
                        "box_space needs lower < upper in every coordinate");
    }

    // [0,1]^dim; dim defaults to Dim for fixed-size spaces.
    [[nodiscard]] static box_space unit_cube(std::size_t dim = Dim == Eigen::Dynamic ? 0 : Dim) {
        if (Dim != Eigen::Dynamic && static_cast<int>(dim) != Dim)
            throw error(errc::dimension_mismatch, "unit_cube(" + std::to_string(dim) +
                                                      ") for a space of dimension " +
                                                      std::to_string(Dim));
        return box_space(configuration::Zero(static_cast<Eigen::Index>(dim)),
                         configuration::Ones(static_cast<Eigen::Index>(dim)));
    }

    [[nodiscard]] std::size_t dim() const noexcept {
        return static_cast<std::size_t>(lower_.size());
    }
    [[nodiscard]] const configuration& lower() const noexcept { return lower_; }
    [[nodiscard]] const configuration& upper() const noexcept { return upper_; }

    [[nodiscard]] double distance(const configuration& a, const configuration& b) const noexcept {
        return (a - b).norm();
    }
    [[nodiscard]] configuration interpolate(const configuration& a, const configuration& b,
                                            double t) const noexcept {
        return a + t * (b - a);
    }

    // Throws with a message naming the problem when q cannot be used as a configuration.
    void validate(const configuration& q, const char* what) const {
        detail::require_dimension(q, lower_.size(), what);
        detail::require_finite(q, what);
        if (!in_bounds(*this, q))
            throw error(errc::out_of_bounds, std::string(what) + " is outside the space bounds");
    }

private:
    configuration lower_, upper_;
};

static_assert(configuration_space<box_space<2>>);
static_assert(configuration_space<box_space<>>);

} // namespace pcaprm
