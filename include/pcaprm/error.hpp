#pragma once
// Errors raised by pcaprm on bad input. One exception type with a machine-readable code, so a
// caller can react to "colliding goal" differently from "dimension mismatch", and a message that
// names the problem.
#include <cmath>
#include <stdexcept>
#include <string>

namespace pcaprm {

enum class errc {
    dimension_mismatch,  // a vector does not have the space's dimension
    not_finite,          // NaN or Inf in an input
    out_of_bounds,       // a configuration outside the space's bounds
    invalid_start,       // start configuration in collision
    invalid_goal,        // goal configuration in collision
    too_few_samples,     // PCA needs at least d samples
    non_positive_radius, // a region radius, resolution or width <= 0
    invalid_parameter,   // any other parameter out of its domain
    io_error,            // an output file cannot be written (apps/atomic_file.hpp)
};

[[nodiscard]] constexpr const char* to_string(errc e) noexcept {
    switch (e) {
    case errc::dimension_mismatch:
        return "dimension mismatch";
    case errc::not_finite:
        return "not finite";
    case errc::out_of_bounds:
        return "out of bounds";
    case errc::invalid_start:
        return "invalid start";
    case errc::invalid_goal:
        return "invalid goal";
    case errc::too_few_samples:
        return "too few samples";
    case errc::non_positive_radius:
        return "non-positive radius";
    case errc::invalid_parameter:
        return "invalid parameter";
    case errc::io_error:
        return "i/o error";
    }
    return "unknown";
}

class error : public std::invalid_argument {
public:
    error(errc code, const std::string& what)
        : std::invalid_argument(std::string("pcaprm: ") + to_string(code) + ": " + what),
          code_(code) {}
    [[nodiscard]] errc code() const noexcept { return code_; }

private:
    errc code_;
};

namespace detail {
template <class Vec>
void require_finite(const Vec& v, const char* what) {
    if (!v.allFinite()) throw error(errc::not_finite, std::string(what) + " contains NaN or Inf");
}
template <class Vec>
void require_dimension(const Vec& v, long dim, const char* what) {
    if (static_cast<long>(v.size()) != dim)
        throw error(errc::dimension_mismatch, std::string(what) + " has dimension " +
                                                  std::to_string(v.size()) + ", expected " +
                                                  std::to_string(dim));
}
// Finite and > 0: every radius, width, resolution and factor. NaN and Inf are refused by name
// (an infinite resolution would check no point of an edge).
inline void require_positive(double x, const char* what) {
    if (std::isnan(x) || std::isinf(x))
        throw error(errc::not_finite, std::string(what) + " must be a finite number > 0, got " +
                                          (std::isnan(x) ? "NaN"
                                           : x > 0       ? "inf"
                                                         : "-inf"));
    if (!(x > 0.0))
        throw error(errc::non_positive_radius,
                    std::string(what) + " must be > 0, got " + std::to_string(x));
}
// A count that bounds work (draws per round, tries, samples): in [lo, hi], named if not.
template <class Int>
void require_count_in(Int x, Int lo, Int hi, const char* what) {
    if (x < lo || x > hi)
        throw error(errc::invalid_parameter, std::string(what) + " must be in [" +
                                                 std::to_string(lo) + ", " + std::to_string(hi) +
                                                 "], got " + std::to_string(x));
}
} // namespace detail
} // namespace pcaprm
