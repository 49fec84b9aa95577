#pragma once
// Concept: a motion validator for the straight segment between two valid configurations, and
// the discrete one that checks interior points at a resolution in bisection order.
//
// Bisection order (as MPT and OMPL do) checks the midpoint first, then the quarter points, ...:
// a collision anywhere along the segment is found after few checks on average, which is where
// PRM spends most of its time. The order is generated from the index grid with no allocation.
#include <array>
#include <bit>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "../error.hpp"
#include "../settings/enum_names.hpp"
#include "../space/configuration_space.hpp"
#include "state_validity_checker.hpp"

namespace pcaprm {

template <class M, class Q>
concept motion_validator = requires(M& m, const Q& a, const Q& b) {
    { m.is_valid(a, b) } -> std::convertible_to<bool>;
};

// A checker that can prove a straight motion free as a whole (collision::fcl_checker of a robot
// with a kinematic tree: collision/certified_motion.hpp): true only when it is proved free.
template <class C, class Q>
concept motion_certifying = requires(C& c, const Q& a, const Q& b) {
    { c.motion_certified(a, b) } -> std::convertible_to<bool>;
};

// A checker that checks several configurations at once (collision::fcl_checker): all_valid(qs, n)
// is true when the n <= C::batch_lanes configurations *qs[0 .. n-1] are all valid; lanes_tier()
// says whether batches pay (else the validator checks one configuration at a time).
template <class C, class Q>
concept batch_checking = requires(C& c, const Q* const* qs, std::size_t n) {
    { c.all_valid(qs, n) } -> std::convertible_to<bool>;
    { c.lanes_tier() } -> std::convertible_to<bool>;
    requires std::remove_cvref_t<C>::batch_lanes >= 1 && std::remove_cvref_t<C>::batch_lanes <= 32;
};

// Calls f(i) for i = 1 .. n-1 in bisection order of the grid i/n (midpoint first, then the
// quarter points, ...); stops when f returns false and then returns false. Each index is visited
// once: the power-of-two grid j/N (N = bit_ceil(n)) is walked in bisection order and each j maps
// to i = floor(j n / N); i is taken by the first j that maps to it (the map is monotone with
// steps <= 1, so every i has exactly one such j). At most 2n cheap integer steps, no allocation.
template <class F>
bool for_each_bisection_index(std::uint64_t n, F&& f) {
    if (n < 2) return true;
    if (n > (std::uint64_t{1} << 40)) // j * n below must not overflow
        throw error(errc::invalid_parameter, "for_each_bisection_index: n above 2^40");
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

// How a segment of length d (in the validator's metric) is cut into checked points:
//  * resolution:   ceil(d / step) equal parts, so checked points are at most `step` apart (ours);
//  * power_of_two: Kautham's linear local planner (libsplanner/linearlocplan.cpp, c226b33d):
//                  N = 2^ceil(log2(floor(d / step) + 2)) parts; Kautham checks the points k / N,
//                  k = 0 .. N-1 (the start, a roadmap node here, and the N - 1 interior points;
//                  never the end). Spacing d / N: between step / 2 and step for long edges.
enum class motion_subdivision : std::uint8_t { resolution, power_of_two };
inline constexpr std::array<std::string_view, 2> motion_subdivision_names{"resolution",
                                                                          "power_of_two"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(motion_subdivision) noexcept {
    return motion_subdivision_names;
}

// The distance the validator cuts a segment by: the space's own metric by default.
struct space_distance {
    template <configuration_space Space>
    [[nodiscard]] double operator()(const Space& s, const configuration_t<Space>& a,
                                    const configuration_t<Space>& b) const {
        return s.distance(a, b);
    }
};

// Number of equal parts a segment of length d is cut into. Throws (invalid_parameter) when it
// would exceed max_parts: a resolution that fine is a mistake, not a request to run for ever.
[[nodiscard]] inline std::uint64_t motion_parts(double d, double step, motion_subdivision mode,
                                                std::uint64_t max_parts) {
    if (!std::isfinite(d) || d < 0.0)
        throw error(errc::not_finite, "motion check: segment length is not a finite number");
    const double x = mode == motion_subdivision::resolution
                         ? std::ceil(d / step)
                         : std::exp2(std::ceil(std::log2(std::floor(d / step) + 2.0)));
    if (!(x <= static_cast<double>(max_parts))) {
        char buf[192];
        std::snprintf(buf, sizeof buf,
                      "motion check: a segment of length %g at step %g needs more than %llu "
                      "checks (max_checks_per_motion); use a coarser resolution",
                      d, step, static_cast<unsigned long long>(max_parts));
        throw error(errc::invalid_parameter, buf);
    }
    return static_cast<std::uint64_t>(x);
}

inline constexpr std::uint64_t default_max_checks_per_motion = std::uint64_t{1} << 24;

template <configuration_space Space, state_validity_checker<configuration_t<Space>> Checker,
          class Metric = space_distance>
class discrete_motion_validator {
public:
    using configuration = configuration_t<Space>;

    // resolution: the step between checked points, in the metric's units (see motion_subdivision).
    discrete_motion_validator(const Space& space, Checker& checker, double resolution,
                              motion_subdivision mode = motion_subdivision::resolution,
                              Metric metric = {},
                              std::uint64_t max_checks = default_max_checks_per_motion)
        : space_(&space), checker_(&checker), resolution_(resolution), mode_(mode),
          metric_(std::move(metric)), max_checks_(max_checks) {
        detail::require_positive(resolution, "motion check resolution");
        if (!std::isfinite(resolution))
            throw error(errc::not_finite, "motion check resolution must be finite");
        if (max_checks_ == 0)
            throw error(errc::invalid_parameter, "max_checks_per_motion must be >= 1");
    }
    // The validator keeps pointers to the space and the checker: a temporary space would dangle.
    discrete_motion_validator(const Space&&, Checker&, double,
                              motion_subdivision = motion_subdivision::resolution, Metric = {},
                              std::uint64_t = default_max_checks_per_motion) = delete;

    // The endpoints are assumed valid (both are roadmap nodes); only interior points are checked.
    [[nodiscard]] bool is_valid(const configuration& a, const configuration& b) {
        ++motions_;
        const auto n = motion_parts(metric_(*space_, a, b), resolution_, mode_, max_checks_);
        const double inv = n > 0 ? 1.0 / static_cast<double>(n) : 0.0;
        const std::size_t before = checks_;
        bool free = true;
        bool batched = false;
        if constexpr (batch_checking<Checker, configuration>) batched = checker_->lanes_tier();
        if (batched) {
            // K at a time in bisection order (the whole edge first, then in between: VAMP's
            // order), stopping after the first batch with a collision.
            constexpr std::size_t K = std::tuple_size_v<decltype(lanes_)>;
            std::size_t m = 0;
            const auto flush = [&] {
                std::array<const configuration*, K> qs{};
                for (std::size_t l = 0; l < m; ++l)
                    qs[l] = &lanes_[l];
                checks_ += m;
                bool ok = false;
                if constexpr (batch_checking<Checker, configuration>)
                    ok = checker_->all_valid(qs.data(), m);
                m = 0;
                return ok;
            };
            free = for_each_bisection_index(n, [&](std::uint64_t i) {
                lanes_[m++] = space_->interpolate(a, b, static_cast<double>(i) * inv);
                return m < K || flush();
            });
            if (free && m > 0) free = flush();
        } else {
            free = for_each_bisection_index(n, [&](std::uint64_t i) {
                ++checks_;
                scratch_ = space_->interpolate(a, b, static_cast<double>(i) * inv);
                return static_cast<bool>(checker_->is_valid(scratch_));
            });
        }
        if (!free) {
            ++failed_motions_;
            failed_checks_ += checks_ - before;
        }
        return free;
    }

    [[nodiscard]] double resolution() const noexcept { return resolution_; }
    [[nodiscard]] motion_subdivision subdivision() const noexcept { return mode_; }
    [[nodiscard]] std::size_t motions() const noexcept { return motions_; }
    // Configurations checked while validating motions.
    [[nodiscard]] std::size_t checks() const noexcept { return checks_; }
    // Of those, the motions found in collision and the checks spent on them.
    [[nodiscard]] std::size_t failed_motions() const noexcept { return failed_motions_; }
    [[nodiscard]] std::size_t failed_checks() const noexcept { return failed_checks_; }

private:
    const Space* space_;
    Checker* checker_;
    double resolution_;
    motion_subdivision mode_;
    Metric metric_;
    std::uint64_t max_checks_;
    std::size_t motions_ = 0, checks_ = 0, failed_motions_ = 0, failed_checks_ = 0;
    configuration scratch_;
    std::array<configuration,
               [] {
                   if constexpr (batch_checking<Checker, configuration>)
                       return Checker::batch_lanes;
                   else
                       return std::size_t{1};
               }()>
        lanes_{};
};

} // namespace pcaprm
