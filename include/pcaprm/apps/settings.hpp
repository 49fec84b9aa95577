#pragma once
// The programs' settings registry: the region PRM's entries (planner/settings.hpp), then the
// strategies', the robots' and the checkers', each declared once: its key, type (number, integer,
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
// No CLI11, nlohmann or FCL here: only the core's parameter types. The machinery is
// settings/registry.hpp's; the functions below apply it to this registry.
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
#include "pcaprm/planner/settings.hpp"
#include "pcaprm/settings/registry.hpp"
#include "pcaprm/validity/motion_validator.hpp"

// The names of the apps' named settings (beside the planner's: one detail namespace).
namespace pcaprm::settings_detail {

inline constexpr std::array<std::string_view, 3> baseline_names{"component_ball", "authors_2013",
                                                                "fixed_goal_ball"};
inline constexpr std::array<std::string_view, 2> metric_names{"controls", "joint_radians"};
inline constexpr std::array<std::string_view, 2> region_space_names{"joint", "tip"};
inline constexpr std::array<std::string_view, 2> narrow_phase_names{"fcl", "analytic"};
inline constexpr std::array<std::string_view, 2> verification_names{"certified", "sampled"};

// The hand-arm configuration: 6 arm controls, then 5 hand controls (robots::tx90_sah's
// arm_dimension and hand_dimension; apps/grasp_profiles.hpp asserts they agree).
inline constexpr int tx90_sah_arm = 6;
inline constexpr int tx90_sah_hand = 5;

} // namespace pcaprm::settings_detail

namespace pcaprm::apps {

// The registry, in the order docs/settings.md and --list-settings show it.
inline constexpr auto settings_registry = std::tuple_cat(planner_settings, [] {
    using namespace settings_detail;
    return std::tuple{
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
                 .doc = "the planner's pair tests: analytic (geometry/narrow_phase.hpp, a "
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
                PCAPRM_SETTING_MEMBER(lift_perturbation)}};
}());

// Calls f(entry) for every entry of the registry that applies to Options, in registry order.
template <class Options, class F>
constexpr void for_each_setting(F&& f) {
    pcaprm::for_each_setting<Options>(settings_registry, std::forward<F>(f));
}

// Calls f(entry) for every entry, whatever it applies to.
template <class F>
constexpr void for_each_registered_setting(F&& f) {
    pcaprm::for_each_registered_setting(settings_registry, std::forward<F>(f));
}

// The entry info of a key (or alias), whatever it applies to; nullptr if none.
[[nodiscard]] inline const setting_info* find_setting(std::string_view key) {
    return pcaprm::find_setting(settings_registry, key);
}

// Sets one key of o from its text (pcaprm::set_setting's messages).
template <class Options>
void set_setting(std::string_view key, std::string_view text, Options& o) {
    pcaprm::set_setting(settings_registry, key, text, o);
}

// Applies one "key=value" to o (the programs' --set, a scene file's planner settings, a
// profile's rows).
template <class Options>
void apply_setting(std::string_view setting, Options& o) {
    pcaprm::apply_setting(settings_registry, setting, o);
}

// The keys of Options, one line each (the programs' --list-settings).
template <class Options>
[[nodiscard]] std::string settings_listing() {
    return pcaprm::settings_listing<Options>(settings_registry);
}

} // namespace pcaprm::apps
