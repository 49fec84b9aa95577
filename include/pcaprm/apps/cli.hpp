#pragma once
// CLI11 helpers shared by the programs (needs CLI11; not part of pcaprm::core).
//
// Counts are read as decimal digits only: CLI11 (like strtoull) turns "-1" into 2^64 - 1, ""
// into 0 and clamps values above 2^64; `count_in(lo, hi)` refuses all three with a message that
// names the value and the range.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>

namespace pcaprm::apps {

// --smooth's default, in both planning programs: a returned path is shortcut by default (as
// MoveIt simplifies its solutions), 100 random tries; --smooth 0 returns the planner's path.
// Measured on the 21 shipped MotionBenchMaker problems (data/mbm/panda), seed 1: path length
// median 7.90 -> 5.19 rad, the longest 17.83 -> 7.39 (docs/robots.md). Each try costs at most one
// motion check.
inline constexpr std::uint64_t default_smooth_tries = 100;
// Above this, --smooth is a typo, not a request.
inline constexpr std::uint64_t max_smooth_tries = 1'000'000;

// Parses a decimal count in [lo, hi]; returns an error message, or "" if valid.
[[nodiscard]] inline std::string check_count(const std::string& s, std::uint64_t lo,
                                             std::uint64_t hi) {
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    if (s.empty()) return "empty value; expected an integer in " + range;
    for (const char c : s)
        if (c < '0' || c > '9')
            return "'" + s + "' is not an integer in " + range + " (digits only)";
    std::uint64_t x = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
    if (ec == std::errc::result_out_of_range || x < lo || x > hi)
        return "'" + s + "' is out of range " + range;
    if (ec != std::errc() || end != s.data() + s.size()) return "'" + s + "' is not an integer";
    return {};
}

// A CLI11 validator for a count option: add_option(...)->check(count_in(1, 1000)).
[[nodiscard]] inline CLI::Validator
count_in(std::uint64_t lo, std::uint64_t hi = std::numeric_limits<std::uint64_t>::max()) {
    return CLI::Validator([lo, hi](std::string& s) { return check_count(s, lo, hi); },
                          "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

namespace cli_detail {
// Parses a finite real number (no trailing text) into x; returns an error message, or "".
[[nodiscard]] inline std::string parse_finite(const std::string& s, double& x) {
    std::size_t used = 0;
    try {
        x = std::stod(s, &used);
    } catch (const std::exception&) {
        return "'" + s + "' is not a number";
    }
    if (used != s.size()) return "'" + s + "' is not a number";
    if (!std::isfinite(x)) return "'" + s + "' is not a finite number";
    return {};
}
} // namespace cli_detail

// Parses a finite real number > 0 (no trailing text); returns an error message, or "" if valid.
[[nodiscard]] inline std::string check_positive_number(const std::string& s) {
    double x = 0.0;
    if (auto e = cli_detail::parse_finite(s, x); !e.empty()) return e;
    if (!(x > 0.0)) return "'" + s + "' must be > 0";
    return {};
}

// A CLI11 validator for a radius, resolution or factor: finite and > 0 (CLI::PositiveNumber
// lets "inf" through).
[[nodiscard]] inline CLI::Validator positive_number() {
    return CLI::Validator([](std::string& s) { return check_positive_number(s); },
                          "finite REAL > 0");
}

// Parses a finite real number >= 0 (no trailing text); returns an error message, or "" if valid.
[[nodiscard]] inline std::string check_non_negative_number(const std::string& s) {
    double x = 0.0;
    if (auto e = cli_detail::parse_finite(s, x); !e.empty()) return e;
    if (!(x >= 0.0)) return "'" + s + "' must be >= 0";
    return {};
}

// A CLI11 validator for a value where 0 means a default: finite and >= 0
// (CLI::NonNegativeNumber lets "inf" through).
[[nodiscard]] inline CLI::Validator non_negative_number() {
    return CLI::Validator([](std::string& s) { return check_non_negative_number(s); },
                          "finite REAL >= 0");
}

// The largest value of T a count option may take (so the conversion cannot wrap).
template <class T>
[[nodiscard]] constexpr std::uint64_t max_of() noexcept {
    return static_cast<std::uint64_t>(std::numeric_limits<T>::max());
}

} // namespace pcaprm::apps
