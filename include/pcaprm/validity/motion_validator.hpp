#pragma once
// Concept: a motion validator for the straight segment between two valid configurations, and
// the discrete one that checks interior points at a resolution in bisection order.
//
// Bisection order (as MPT and OMPL do) checks the midpoint first, then the quarter points, ...:
// a collision anywhere along the segment is found after few checks on average, which is where
// PRM spends most of its time. The order is generated from the index grid with no allocation.
#include <bit>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>

#include "../error.hpp"
#include "../space/configuration_space.hpp"
#include "state_validity_checker.hpp"

namespace pcaprm {

template <class M, class Q>
concept motion_validator = requires(M& m, const Q& a, const Q& b) {
    { m.is_valid(a, b) } -> std::convertible_to<bool>;
};

// Calls f(i) for i = 1 .. n-1 in bisection order of the grid i/n (midpoint first, then the
// quarter points, ...); stops when f returns false and then returns false. Each index is visited
// once: the power-of-two grid j/N (N = bit_ceil(n)) is walked in bisection order and each j maps
// to i = floor(j n / N); i is taken by the first j that maps to it (the map is monotone with
// steps <= 1, so every i has exactly one such j). At most 2n cheap integer steps, no allocation.
template <class F>
bool for_each_bisection_index(std::uint64_t n, F&& f) {
    if (n < 2) return true;
    const std::uint64_t top = std::bit_ceil(n);
    const auto grid = [&](std::uint64_t j) { return j * n / top; };
    for (std::uint64_t step = top / 2; step >= 1; step /= 2) {
        for (std::uint64_t j = step; j < top; j += 2 * step) {
            const std::uint64_t i = grid(j);
            if (i == 0 || i == grid(j - 1)) continue; // owned by a smaller j
            if (!f(i)) return false;
        }
    }
    return true;
}

template <configuration_space Space, state_validity_checker<configuration_t<Space>> Checker>
class discrete_motion_validator {
public:
    using configuration = configuration_t<Space>;

    // resolution: the largest distance (in the space's metric) between checked points.
    discrete_motion_validator(const Space& space, Checker& checker, double resolution)
        : space_(&space), checker_(&checker), resolution_(resolution) {
        detail::require_positive(resolution, "motion check resolution");
    }

    // The endpoints are assumed valid (both are roadmap nodes); only interior points are checked.
    [[nodiscard]] bool is_valid(const configuration& a, const configuration& b) {
        ++motions_;
        const double d = space_->distance(a, b);
        const auto n = static_cast<std::uint64_t>(std::ceil(d / resolution_));
        const double inv = n > 0 ? 1.0 / static_cast<double>(n) : 0.0;
        return for_each_bisection_index(n, [&](std::uint64_t i) {
            ++checks_;
            scratch_ = space_->interpolate(a, b, static_cast<double>(i) * inv);
            return static_cast<bool>(checker_->is_valid(scratch_));
        });
    }

    [[nodiscard]] double resolution() const noexcept { return resolution_; }
    [[nodiscard]] std::size_t motions() const noexcept { return motions_; }
    // Configurations checked while validating motions.
    [[nodiscard]] std::size_t checks() const noexcept { return checks_; }

private:
    const Space* space_;
    Checker* checker_;
    double resolution_;
    std::size_t motions_ = 0, checks_ = 0;
    configuration scratch_;
};

} // namespace pcaprm
