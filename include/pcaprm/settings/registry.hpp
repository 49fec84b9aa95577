#pragma once
// The settings machinery: an entry declares one setting once, its key, type (number, integer,
// boolean or one of named values), range, unit, one-line description, command-line shortcut and
// the member of the options it reads and writes; a registry is a tuple of entries, declared by
// the component that owns the options (planner/settings.hpp: the region PRM's; apps/settings.hpp:
// the programs' registry, the planner's entries and the robots'). Everything else is derived:
//
//   apply_setting(registry, "k_vs=20", options)  // --set, scene files, profiles, OMPL params
//   format_setting(entry, options)               // a value as text ("20", "0.15", "goal_region")
//   for_each_setting<Options>(registry, f)       // the entries that apply to Options
//   settings_listing<Options>(registry)          // --list-settings
//   check_settings(registry, o)                  // every value in its type and range
//
// An entry reads and writes the options through a generic accessor whose return type names the
// member (`-> decltype((o.prm.delta_r))`), so the same entry serves every options type with that
// member (PCAPRM_SETTING_MEMBER).
//
// One parsing rule for every way in: a number is decimal or scientific text (std::from_chars, so
// no hex, no spaces); an integer is a number with an integral value (`10` and `1e1` alike, `1.5`
// refused); a boolean is true / false / 1 / 0; a named value is one of its names. A value out of
// its type or range throws pcaprm::error (invalid_parameter):
//
//   setting k_vs: '1.5' is not an integer in [0, 1000000]
//
// Nothing but the standard library and pcaprm::error.
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <type_traits>
#include <utility>

#include "../error.hpp"

namespace pcaprm {

enum class setting_type { number, integer, boolean, named };

[[nodiscard]] constexpr const char* to_string(setting_type t) noexcept {
    switch (t) {
    case setting_type::number:
        return "number";
    case setting_type::integer:
        return "integer";
    case setting_type::boolean:
        return "boolean";
    case setting_type::named:
        return "name";
    }
    return "unknown";
}

// An interval of values: [lo, hi], either end open, either end infinite.
struct setting_range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false, hi_open = false;

    [[nodiscard]] constexpr bool contains(double x) const noexcept {
        return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    }
};

// What an entry is, without its accessor.
struct setting_info {
    std::string_view key;
    setting_type type = setting_type::number;
    setting_range range{};
    std::span<const std::string_view> names{}; // named: the names, in the enum's value order
    std::string_view unit{};                   // "m", "control units", ... ("" for none)
    std::string_view doc{};                    // one line
    std::string_view flag{};                   // command-line shortcut ("--k-vs"), or ""
    std::string_view alias{};                  // another accepted key ("neighbors")
    // One value inside the range that is refused (pca_window = 1), and how to say it.
    double refused = std::numeric_limits<double>::quiet_NaN();
    std::string_view expect{};
};

// An entry: what it is and where it lives in an options type.
template <class Access>
struct setting {
    setting_info info;
    Access access; // [](auto& o) -> decltype((o.member)) { return o.member; }
};

template <class Access>
setting(setting_info, Access) -> setting<Access>;

namespace settings_detail {

inline constexpr double inf = std::numeric_limits<double>::infinity();

[[nodiscard]] constexpr setting_range positive() noexcept {
    return {0.0, inf, true, false};
}
[[nodiscard]] constexpr setting_range at_least(double lo) noexcept {
    return {lo, inf};
}
[[nodiscard]] constexpr setting_range between(double lo, double hi) noexcept {
    return {lo, hi};
}

} // namespace settings_detail

// The accessor of a member: SFINAE-friendly (the return type names the member), so an entry
// applies exactly to the options types that have it.
#define PCAPRM_SETTING_MEMBER(path) [](auto& o) -> decltype((o.path)) { return o.path; }
// A constant segment of a vector member: read as its first element, written as a constant.
#define PCAPRM_SETTING_SEGMENT(path, part, n)                                                      \
    [](auto& o) -> decltype(o.path.part(n)) { return o.path.part(n); }

// Entry E applies to Options: its accessor takes an Options.
template <class Options, class Entry>
concept setting_of = requires(Options& o, const Entry& e) {
    e.access(o);
};

// Calls f(entry) for every entry of `registry` that applies to Options, in registry order.
template <class Options, class Registry, class F>
constexpr void for_each_setting(const Registry& registry, F&& f) {
    std::apply(
        [&](const auto&... e) {
            (
                [&](const auto& entry) {
                    if constexpr (setting_of<Options, std::remove_cvref_t<decltype(entry)>>)
                        f(entry);
                }(e),
                ...);
        },
        registry);
}

// Calls f(entry) for every entry of `registry`, whatever it applies to.
template <class Registry, class F>
constexpr void for_each_registered_setting(const Registry& registry, F&& f) {
    std::apply([&](const auto&... e) { (f(e), ...); }, registry);
}

// ---------------------------------------------------------------------------------------------
// Values: one double carries every type (integers up to 1e9 exactly, booleans 0 / 1, a name as
// its index in `names`, which is the enum's value).

namespace settings_detail {

// Shortest text that reads back as the same double.
[[nodiscard]] inline std::string shortest(double x) {
    std::array<char, 32> buf{};
    const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
    return ec == std::errc() ? std::string(buf.data(), end) : std::to_string(x);
}

// A bound as people write it: 1000000, 0.5, inf.
[[nodiscard]] inline std::string bound(double x) {
    if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e15)
        return std::to_string(static_cast<long long>(x));
    return shortest(x);
}

[[nodiscard]] inline std::string interval(const setting_range& r) {
    return std::string(r.lo_open ? "(" : "[") + bound(r.lo) + ", " + bound(r.hi) +
           (r.hi_open ? ")" : "]");
}

template <class T>
[[nodiscard]] double to_value(const T& member) {
    if constexpr (std::is_enum_v<T>)
        return static_cast<double>(static_cast<std::underlying_type_t<T>>(member));
    else if constexpr (std::is_arithmetic_v<T>)
        return static_cast<double>(member);
    else // a constant segment of a vector
        return member.coeff(0);
}

template <class M>
void from_value(M&& member, double v) {
    using T = std::remove_cvref_t<M>;
    if constexpr (std::is_same_v<T, bool>)
        member = v != 0.0;
    else if constexpr (std::is_enum_v<T>)
        member = static_cast<T>(static_cast<std::underlying_type_t<T>>(v));
    else if constexpr (std::is_arithmetic_v<T>)
        member = static_cast<T>(v);
    else
        member.setConstant(v);
}

} // namespace settings_detail

// What a value of this entry must be, as the error messages say it: "a finite number > 0",
// "an integer in [0, 1000000]", "true or false", "query_distance or goal_region".
[[nodiscard]] inline std::string setting_expectation(const setting_info& s) {
    using settings_detail::bound;
    if (!s.expect.empty()) return std::string(s.expect);
    const auto& r = s.range;
    switch (s.type) {
    case setting_type::boolean:
        return "true or false";
    case setting_type::named: {
        std::string out;
        for (std::size_t i = 0; i < s.names.size(); ++i)
            out += (i == 0                    ? ""
                    : i + 1 == s.names.size() ? " or "
                                              : ", ") +
                   std::string(s.names[i]);
        return out;
    }
    case setting_type::integer:
        return "an integer in " + settings_detail::interval(r);
    case setting_type::number:
        break;
    }
    const bool low = std::isfinite(r.lo), high = std::isfinite(r.hi);
    if (low && high) return "a number in " + settings_detail::interval(r);
    if (low) return "a finite number " + std::string(r.lo_open ? "> " : ">= ") + bound(r.lo);
    if (high) return "a finite number " + std::string(r.hi_open ? "< " : "<= ") + bound(r.hi);
    return "a finite number";
}

// The value of a setting's text, checked against its type and range. `key` is the key as
// written (an alias names itself). Throws pcaprm::error:
//   setting KEY: 'TEXT' is not EXPECTATION
[[nodiscard]] inline double parse_setting_value(const setting_info& s, std::string_view key,
                                                std::string_view text) {
    const auto refuse = [&](const std::string& what) {
        return error(errc::invalid_parameter, "setting " + std::string(key) + ": '" +
                                                  std::string(text) + "' is not " + what);
    };
    switch (s.type) {
    case setting_type::boolean:
        if (text == "true" || text == "1") return 1.0;
        if (text == "false" || text == "0") return 0.0;
        throw refuse(setting_expectation(s));
    case setting_type::named:
        for (std::size_t i = 0; i < s.names.size(); ++i)
            if (text == s.names[i]) return static_cast<double>(i);
        throw refuse(setting_expectation(s));
    case setting_type::number:
    case setting_type::integer:
        break;
    }
    double x = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    const bool parsed = !text.empty() && ec == std::errc() && end == text.data() + text.size();
    if (s.type == setting_type::integer) {
        if (!parsed || !std::isfinite(x) || x != std::floor(x) || !s.range.contains(x) ||
            x == s.refused)
            throw refuse(setting_expectation(s));
        return x;
    }
    if (!parsed) throw refuse("a number");
    if (!std::isfinite(x)) throw refuse("a finite number");
    if (!s.range.contains(x) || x == s.refused) throw refuse(setting_expectation(s));
    return x;
}

// A value as setting text: integers without a fraction, numbers in the shortest form that reads
// back as the same double, true / false, a name.
[[nodiscard]] inline std::string setting_value_text(const setting_info& s, double v) {
    switch (s.type) {
    case setting_type::boolean:
        return v != 0.0 ? "true" : "false";
    case setting_type::named: {
        const auto i = static_cast<std::size_t>(v);
        return i < s.names.size() ? std::string(s.names[i]) : "?";
    }
    case setting_type::integer: // (a count left at SIZE_MAX, as OMPL's budget, has no bound)
        return settings_detail::bound(v);
    case setting_type::number:
        break;
    }
    return settings_detail::shortest(v);
}

// The current value of an entry in o.
template <class Entry, class Options>
requires setting_of<const Options, Entry>
[[nodiscard]] double read_setting(const Entry& e, const Options& o) {
    return settings_detail::to_value(e.access(o));
}

template <class Entry, class Options>
requires setting_of<Options, Entry>
void write_setting(const Entry& e, Options& o, double v) {
    settings_detail::from_value(e.access(o), v);
}

template <class Entry, class Options>
[[nodiscard]] std::string format_setting(const Entry& e, const Options& o) {
    return setting_value_text(e.info, read_setting(e, o));
}

// The entry info of a key (or alias) in `registry` (a static one: the pointer is into it),
// whatever it applies to; nullptr if none.
template <class Registry>
[[nodiscard]] const setting_info* find_setting(const Registry& registry, std::string_view key) {
    const setting_info* found = nullptr;
    for_each_registered_setting(registry, [&](const auto& e) {
        if (!found && (e.info.key == key || (!e.info.alias.empty() && e.info.alias == key)))
            found = &e.info;
    });
    return found;
}

// The message of a pcaprm::error without its "pcaprm: <code>: " prefix (for a caller that puts
// its own place in front: a flag, a file and JSON pointer).
[[nodiscard]] inline std::string error_message(const error& e) {
    const std::string what = e.what(),
                      prefix = std::string("pcaprm: ") + to_string(e.code()) + ": ";
    return what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
}

// Sets one key of o from its text. Throws pcaprm::error naming the key and the value:
//   unknown setting 'colour'
//   setting 'metric' does not apply to these options
//   setting delta_r: 'inf' is not a finite number
template <class Registry, class Options>
void set_setting(const Registry& registry, std::string_view key, std::string_view text,
                 Options& o) {
    bool done = false;
    for_each_setting<Options>(registry, [&](const auto& e) {
        if (done || (e.info.key != key && (e.info.alias.empty() || e.info.alias != key))) return;
        write_setting(e, o, parse_setting_value(e.info, key, text));
        done = true;
    });
    if (done) return;
    if (find_setting(registry, key))
        throw error(errc::invalid_parameter,
                    "setting '" + std::string(key) + "' does not apply to these options");
    throw error(errc::invalid_parameter, "unknown setting '" + std::string(key) + "'");
}

// Applies one "key=value" to o (the programs' --set, a scene file's planner settings, a
// profile's rows).
template <class Registry, class Options>
void apply_setting(const Registry& registry, std::string_view setting, Options& o) {
    const auto eq = setting.find('=');
    if (eq == std::string_view::npos || eq == 0)
        throw error(errc::invalid_parameter,
                    "setting '" + std::string(setting) + "' is not of the form key=value");
    set_setting(registry, setting.substr(0, eq), setting.substr(eq + 1), o);
}

// Checks every entry of `registry` that applies to o against its type and range: the values a
// profile, a program or the caller's code set directly, not through parsing (a vector segment by
// its first element). Throws what parsing the value's text would (pcaprm::error):
//   setting k_vs: '1000001' is not an integer in [0, 1000000]
// so that a range is written once, in the entry, for parsing and checking alike.
template <class Registry, class Options>
void check_settings(const Registry& registry, const Options& o) {
    for_each_setting<Options>(registry, [&](const auto& e) {
        const double v = read_setting(e, o);
        (void)parse_setting_value(e.info, e.info.key, setting_value_text(e.info, v));
    });
}

// The keys of Options, one line each: key, type and range, unit, description (the programs'
// --list-settings).
template <class Options, class Registry>
[[nodiscard]] std::string settings_listing(const Registry& registry) {
    std::string out;
    for_each_setting<Options>(registry, [&](const auto& e) {
        const setting_info& s = e.info;
        std::string head =
            std::string(s.key) + "=" + (s.type == setting_type::named ? "NAME" : "VALUE");
        head.resize(std::max<std::size_t>(head.size() + 1, 30), ' ');
        out += head + setting_expectation(s);
        if (!s.unit.empty()) out += " [" + std::string(s.unit) + "]";
        out += ": " + std::string(s.doc);
        if (!s.flag.empty()) out += " (" + std::string(s.flag) + ")";
        if (!s.alias.empty()) out += " (also " + std::string(s.alias) + ")";
        out += "\n";
    });
    return out;
}

} // namespace pcaprm
