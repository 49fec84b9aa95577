#pragma once
// The planner and application settings, each declared once: its key, type (number, integer,
// boolean or one of named values), range, unit, one-line description, command-line shortcut and
// the member of the options it reads and writes. Everything else is derived from this registry:
//
//   apply_setting("k_vs=20", options)   // --set, the scene files' planner section, the profiles
//   format_setting(entry, options)      // a value as text ("20", "0.15", "true", "goal_region")
//   for_each_setting<Options>(f)        // the entries that apply to Options (a requires-check)
//   settings_markdown()                 // docs/settings.md
//
// and, where CLI11 and OMPL are, the programs' shortcut flags (apps/grasp_cli.hpp: `--k-vs` is
// `--set k_vs=`) and RegionPRM's OMPL parameters (ompl/region_prm_planner.hpp).
//
// An entry reads and writes the options through a generic accessor whose return type names the
// member (`-> decltype((o.prm.delta_r))`), so the same entry serves every options type with that
// member: apps::grasp_options (the TX90 + SAH planner), a second robot's options with the same
// `prm`, `half_width_sigmas`, `pca_window`, `baseline`, `bridge_points` members, or
// `{region_prm_parameters prm;}` (RegionPRM). The TX90-only entries (the baselines' arm and
// hand sigmas, the hand lift options, the edge metric) apply only where those members exist.
//
// One parsing rule for every way in: a number is decimal or scientific text (std::from_chars, so
// no hex, no spaces); an integer is a number with an integral value (`10` and `1e1` alike, `1.5`
// refused); a boolean is true / false / 1 / 0; a named value is one of its names. A value out of
// its type or range throws pcaprm::error (invalid_parameter):
//
//   setting k_vs: '1.5' is not an integer in [0, 1000000]
//
// No CLI11, nlohmann or FCL here: only the core's parameter types.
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

#include "pcaprm/error.hpp"
#include "pcaprm/planner/goal_sampling.hpp"
#include "pcaprm/planner/parameters.hpp"
#include "pcaprm/validity/motion_validator.hpp"

namespace pcaprm::apps {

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

inline constexpr std::array<std::string_view, 2> restart_names{"query_distance", "goal_region"};
inline constexpr std::array<std::string_view, 2> subdivision_names{"resolution", "power_of_two"};
inline constexpr std::array<std::string_view, 2> budget_names{"checks", "attempts"};
inline constexpr std::array<std::string_view, 3> baseline_names{"component_ball", "authors_2013",
                                                                "fixed_goal_ball"};
inline constexpr std::array<std::string_view, 2> metric_names{"controls", "joint_radians"};
inline constexpr std::array<std::string_view, 2> region_space_names{"joint", "tip"};
inline constexpr std::array<std::string_view, 2> narrow_phase_names{"fcl", "analytic"};
inline constexpr std::array<std::string_view, 3> edge_evaluation_names{"eager", "screened", "lazy"};
inline constexpr std::array<std::string_view, 2> motion_check_names{"sampled", "certified"};
inline constexpr std::array<std::string_view, 2> verification_names{"certified", "sampled"};

// The hand-arm configuration: 6 arm controls, then 5 hand controls (robots::tx90_sah's
// arm_dimension and hand_dimension; apps/grasp_profiles.hpp asserts they agree).
inline constexpr int tx90_sah_arm = 6;
inline constexpr int tx90_sah_hand = 5;

} // namespace settings_detail

// The accessor of a member: SFINAE-friendly (the return type names the member), so an entry
// applies exactly to the options types that have it.
#define PCAPRM_SETTING_MEMBER(path) [](auto& o) -> decltype((o.path)) { return o.path; }
// A constant segment of a vector member: read as its first element, written as a constant.
#define PCAPRM_SETTING_SEGMENT(path, part, n)                                                      \
    [](auto& o) -> decltype(o.path.part(n)) { return o.path.part(n); }

// The registry, in the order docs/settings.md and --list-settings show it.
inline constexpr auto settings_registry = [] {
    using namespace settings_detail;
    using p = region_prm_parameters;
    constexpr auto max_k = static_cast<double>(p::max_k);
    return std::tuple{
        setting{{.key = "delta_r",
                 .range = positive(),
                 .unit = "m of wrist position (projected units)",
                 .doc = "R_S radius: free samples within it, in the goal's component, form S",
                 .flag = "--delta-r"},
                PCAPRM_SETTING_MEMBER(prm.delta_r)},
        setting{{.key = "delta_i",
                 .range = positive(),
                 .unit = "m of wrist position (projected units)",
                 .doc = "I_S radius, and the start and step of delta_M",
                 .flag = "--delta-i"},
                PCAPRM_SETTING_MEMBER(prm.delta_i)},
        setting{{.key = "k_vs",
                 .type = setting_type::integer,
                 .range = between(0, max_k),
                 .unit = "samples per round",
                 .doc = "samples from V_S (or the baseline's G_S) per round",
                 .flag = "--k-vs"},
                PCAPRM_SETTING_MEMBER(prm.k_vs)},
        setting{{.key = "k_ms",
                 .type = setting_type::integer,
                 .range = between(0, max_k),
                 .unit = "samples per round",
                 .doc = "samples from M_S per round",
                 .flag = "--k-ms"},
                PCAPRM_SETTING_MEMBER(prm.k_ms)},
        setting{{.key = "count_free_vs",
                 .type = setting_type::boolean,
                 .doc = "k_VS counts free samples (true) or draws (false)"},
                PCAPRM_SETTING_MEMBER(prm.count_free_vs)},
        setting{{.key = "count_free_ms",
                 .type = setting_type::boolean,
                 .doc = "k_MS counts free samples (true) or draws (false)"},
                PCAPRM_SETTING_MEMBER(prm.count_free_ms)},
        setting{{.key = "draws_per_free",
                 .type = setting_type::integer,
                 .range = between(1, static_cast<double>(p::max_draws_per_free)),
                 .unit = "draws",
                 .doc = "at most this many draws per free sample asked for (count_free_*)"},
                PCAPRM_SETTING_MEMBER(prm.draws_per_free)},
        setting{{.key = "neighbours",
                 .type = setting_type::integer,
                 .range = between(1, 100'000),
                 .unit = "nodes",
                 .doc = "nearest neighbours a new node tries to connect to",
                 .flag = "--neighbors",
                 .alias = "neighbors"},
                PCAPRM_SETTING_MEMBER(prm.roadmap.neighbors)},
        setting{{.key = "max_samples",
                 .type = setting_type::integer,
                 .range = between(1, 1e9),
                 .unit = "samples",
                 .doc = "MaxTrials: the sample budget (what it counts: budget)",
                 .flag = "--max-samples"},
                PCAPRM_SETTING_MEMBER(prm.max_samples)},
        setting{{.key = "budget",
                 .type = setting_type::named,
                 .names = budget_names,
                 .doc = "what max_samples counts: collision checks by the samplers or sampler "
                        "attempts (the authors' count)"},
                PCAPRM_SETTING_MEMBER(prm.budget)},
        setting{{.key = "interpolated_samples",
                 .type = setting_type::integer,
                 .range = between(0, static_cast<double>(p::max_interpolated_samples)),
                 .unit = "samples per round",
                 .doc = "samples around points of the init-goal line per round (0: none)"},
                PCAPRM_SETTING_MEMBER(prm.interpolated_samples)},
        setting{{.key = "connect_query_probability",
                 .range = between(0, 1),
                 .doc = "probability that a new node also tries direct edges to init and goal"},
                PCAPRM_SETTING_MEMBER(prm.connect_query_probability)},
        setting{{.key = "connect_query_sources",
                 .type = setting_type::integer,
                 .range = between(0, 7),
                 .unit = "bits: line 1, V_S 2, M_S 4",
                 .doc = "which new nodes make those attempts (bits of sample_source)"},
                PCAPRM_SETTING_MEMBER(prm.connect_query_sources)},
        setting{{.key = "goal_bias",
                 .range = between(0, 1),
                 .doc = "probability that I_S is centred at the goal (else a node of its "
                        "component)"},
                PCAPRM_SETTING_MEMBER(prm.goal_bias)},
        setting{{.key = "restart",
                 .type = setting_type::named,
                 .names = restart_names,
                 .doc = "delta_M restarts above dist(pos(c_ini), pos(c_goal)) (paper) or above "
                        "delta_R (authors' code)"},
                PCAPRM_SETTING_MEMBER(prm.restart)},
        setting{{.key = "resolution",
                 .range = positive(),
                 .unit = "edge metric units (control units; rad with metric joint_radians)",
                 .doc = "motion check step",
                 .flag = "--resolution"},
                PCAPRM_SETTING_MEMBER(prm.resolution)},
        setting{{.key = "subdivision",
                 .type = setting_type::named,
                 .names = subdivision_names,
                 .doc = "edge points: at most resolution apart, or Kautham's "
                        "2^ceil(log2(d/resolution + 2))"},
                PCAPRM_SETTING_MEMBER(prm.subdivision)},
        setting{{.key = "verify_factor",
                 .range = at_least(1),
                 .doc = "a found path is re-checked at resolution / verify_factor (1: not)"},
                PCAPRM_SETTING_MEMBER(prm.verify_factor)},
        setting{{.key = "edges",
                 .type = setting_type::named,
                 .names = edge_evaluation_names,
                 .doc = "when an edge is motion-checked: when made (eager, the paper's PRM), "
                        "screened at lazy_screen x resolution then finished on a candidate path, "
                        "or only on a candidate path (lazy)"},
                PCAPRM_SETTING_MEMBER(prm.edges)},
        setting{{.key = "motion_check",
                 .type = setting_type::named,
                 .names = motion_check_names,
                 .doc = "how a found path's edges are proved free before it is returned: "
                        "re-checked at resolution / verify_factor (sampled) or certified by "
                        "clearance and displacement bounds (collision/certified_motion.hpp)"},
                PCAPRM_SETTING_MEMBER(prm.motion_check)},
        setting{{.key = "lazy_screen",
                 .range = at_least(1),
                 .unit = "resolutions",
                 .doc = "screened edges: the step of the check when an edge is made"},
                PCAPRM_SETTING_MEMBER(prm.lazy_screen)},
        setting{{.key = "half_width_sigmas",
                 .range = positive(),
                 .unit = "standard deviations",
                 .doc = "PCA box V_S half-width",
                 .flag = "--half-width-sigmas"},
                PCAPRM_SETTING_MEMBER(half_width_sigmas)},
        setting{{.key = "min_half_width",
                 .range = positive(),
                 .unit = "configuration units",
                 .doc = "smallest half-width of V_S along any axis"},
                PCAPRM_SETTING_MEMBER(min_half_width)},
        setting{{.key = "pca_window",
                 .type = setting_type::integer,
                 .range = between(0, 1e6),
                 .unit = "samples",
                 .doc = "S forgets: effective size of an exponentially weighted S (0: the "
                        "paper's S)",
                 .refused = 1,
                 .expect = "0 (no forgetting) or an integer in [2, 1000000]"},
                PCAPRM_SETTING_MEMBER(pca_window)},
        setting{{.key = "baseline",
                 .type = setting_type::named,
                 .names = baseline_names,
                 .doc = "G_S of the Gaussian and bridge samplers: eq. 7, the authors' code, or a "
                        "fixed ball around the goal",
                 .flag = "--baseline"},
                PCAPRM_SETTING_MEMBER(baseline)},
        setting{{.key = "bridge_points",
                 .type = setting_type::integer,
                 .range = between(1, 1000),
                 .unit = "points",
                 .doc = "bridge test: points checked between the two colliding ends (1: Hsu's "
                        "midpoint)"},
                PCAPRM_SETTING_MEMBER(bridge_points)},
        setting{{.key = "gaussian_sigma_arm",
                 .range = positive(),
                 .unit = "control units",
                 .doc = "Gaussian sampler: sigma of the 6 arm controls"},
                PCAPRM_SETTING_SEGMENT(gaussian_sigma, head, tx90_sah_arm)},
        setting{{.key = "gaussian_sigma_hand",
                 .range = positive(),
                 .unit = "control units",
                 .doc = "Gaussian sampler: sigma of the 5 hand controls"},
                PCAPRM_SETTING_SEGMENT(gaussian_sigma, tail, tx90_sah_hand)},
        setting{{.key = "bridge_sigma_arm",
                 .range = positive(),
                 .unit = "control units",
                 .doc = "bridge sampler: sigma of the 6 arm controls"},
                PCAPRM_SETTING_SEGMENT(bridge_sigma, head, tx90_sah_arm)},
        setting{{.key = "bridge_sigma_hand",
                 .range = positive(),
                 .unit = "control units",
                 .doc = "bridge sampler: sigma of the 5 hand controls"},
                PCAPRM_SETTING_SEGMENT(bridge_sigma, tail, tx90_sah_hand)},
        setting{{.key = "self_collision_redraws",
                 .type = setting_type::integer,
                 .range = between(0, 1000),
                 .unit = "draws",
                 .doc = "hand-arm lifts redraw a self-colliding hand up to this many times"},
                PCAPRM_SETTING_MEMBER(regions.self_collision_redraws)},
        setting{{.key = "growth_hand_half_range",
                 .range = between(0, 1),
                 .unit = "control units",
                 .doc = "M_S hands: the centre's controls +- this (0: uniform over [0, 1])"},
                PCAPRM_SETTING_MEMBER(regions.growth_hand_half_range)},
        setting{{.key = "narrow_phase",
                 .type = setting_type::named,
                 .names = narrow_phase_names,
                 .doc = "the planner's pair tests: analytic (collision/narrow_phase.hpp, a "
                        "mesh's bounding box first; FCL for what it leaves undecided) or FCL "
                        "only; the strict re-check of a path always uses FCL"},
                PCAPRM_SETTING_MEMBER(narrow)},
        setting{{.key = "verification",
                 .type = setting_type::named,
                 .names = verification_names,
                 .doc = "how a returned path is checked before it is called verified, on a "
                        "fresh FCL checker: every segment certified (a proof) or sampled at the "
                        "strict resolution (the paper's reproduction)"},
                PCAPRM_SETTING_MEMBER(verification)},
        setting{{.key = "metric",
                 .type = setting_type::named,
                 .names = metric_names,
                 .doc = "edge metric: 11-D controls, or the 23 joints in rad (Kautham's local "
                        "planner)"},
                PCAPRM_SETTING_MEMBER(metric)},
        // A URDF robot's planner (apps::robot_plan_options).
        setting{{.key = "regions",
                 .type = setting_type::named,
                 .names = region_space_names,
                 .doc = "URDF robots: the regions are balls of configurations (joint) or of tip "
                        "positions lifted by the IK (tip)",
                 .flag = "--regions"},
                PCAPRM_SETTING_MEMBER(region_kind)},
        setting{{.key = "gaussian_sigma",
                 .range = positive(),
                 .unit = "rad (m for prismatic joints)",
                 .doc = "URDF robots: Gaussian sampler's sigma, every joint"},
                PCAPRM_SETTING_MEMBER(joint_gaussian_sigma)},
        setting{{.key = "bridge_sigma",
                 .range = positive(),
                 .unit = "rad (m for prismatic joints)",
                 .doc = "URDF robots: bridge test's sigma, every joint"},
                PCAPRM_SETTING_MEMBER(joint_bridge_sigma)},
        setting{{.key = "lift_perturbation",
                 .range = at_least(0.0),
                 .unit = "rad (m for prismatic joints)",
                 .doc = "URDF robots, tip regions: the IK lift starts at the ball's centre "
                        "configuration + U(-x, x) per joint"},
                PCAPRM_SETTING_MEMBER(lift_perturbation)},
    };
}();

#undef PCAPRM_SETTING_MEMBER
#undef PCAPRM_SETTING_SEGMENT

// The options of a bare region PRM (RegionPRM's, ompl/region_prm_planner.hpp): the prm.* entries
// apply to it.
struct region_prm_options {
    region_prm_parameters prm;
};

// Entry E applies to Options: its accessor takes an Options.
template <class Options, class Entry>
concept setting_of = requires(Options& o, const Entry& e) {
    e.access(o);
};

// Calls f(entry) for every entry of the registry that applies to Options, in registry order.
template <class Options, class F>
constexpr void for_each_setting(F&& f) {
    std::apply(
        [&](const auto&... e) {
            (
                [&](const auto& entry) {
                    if constexpr (setting_of<Options, std::remove_cvref_t<decltype(entry)>>)
                        f(entry);
                }(e),
                ...);
        },
        settings_registry);
}

// Calls f(entry) for every entry, whatever it applies to.
template <class F>
constexpr void for_each_registered_setting(F&& f) {
    std::apply([&](const auto&... e) { (f(e), ...); }, settings_registry);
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

// The entry info of a key (or alias), whatever it applies to; nullptr if none.
[[nodiscard]] inline const setting_info* find_setting(std::string_view key) {
    const setting_info* found = nullptr;
    for_each_registered_setting([&](const auto& e) {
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
template <class Options>
void set_setting(std::string_view key, std::string_view text, Options& o) {
    bool done = false;
    for_each_setting<Options>([&](const auto& e) {
        if (done || (e.info.key != key && (e.info.alias.empty() || e.info.alias != key))) return;
        write_setting(e, o, parse_setting_value(e.info, key, text));
        done = true;
    });
    if (done) return;
    if (find_setting(key))
        throw error(errc::invalid_parameter,
                    "setting '" + std::string(key) + "' does not apply to these options");
    throw error(errc::invalid_parameter, "unknown setting '" + std::string(key) + "'");
}

// Applies one "key=value" to o (the programs' --set, a scene file's planner settings, a
// profile's rows).
template <class Options>
void apply_setting(std::string_view setting, Options& o) {
    const auto eq = setting.find('=');
    if (eq == std::string_view::npos || eq == 0)
        throw error(errc::invalid_parameter,
                    "setting '" + std::string(setting) + "' is not of the form key=value");
    set_setting(setting.substr(0, eq), setting.substr(eq + 1), o);
}

// The keys of Options, one line each: key, type and range, unit, description (the programs'
// --list-settings).
template <class Options>
[[nodiscard]] std::string settings_listing() {
    std::string out;
    for_each_setting<Options>([&](const auto& e) {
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

} // namespace pcaprm::apps
