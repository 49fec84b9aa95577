#pragma once
// The programs' settings registry: the entries as their owners declare them, joined: the region
// PRM's and the strategies' (planner/settings.hpp), each robot package's
// (apps/packages/tx90_sah/settings.hpp, apps/packages/urdf/settings.hpp) and the checkers'
// (collision/settings.hpp). Each entry is declared once: its key, type (number, integer, boolean
// or one of the names of an enum's table, settings/enum_names.hpp), range, unit, one-line
// description, command-line shortcut and the member of the options it reads and writes.
// Everything else is derived from this registry:
//
//   apply_setting("k_vs=20", options)   // --set, the scene files' planner section, the profiles
//   format_setting(entry, options)      // a value as text ("20", "0.15", "true", "goal_region")
//   for_each_setting<Options>(f)        // the entries that apply to Options (a requires-check)
//   validate_options(options)           // every value in its range, then prm.validate()
//   settings_markdown()                 // docs/settings.md (and the schema's settings)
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

#include "pcaprm/apps/packages/tx90_sah/settings.hpp"
#include "pcaprm/apps/packages/urdf/settings.hpp"
#include "pcaprm/collision/settings.hpp"
#include "pcaprm/error.hpp"
#include "pcaprm/planner/goal_sampling.hpp"
#include "pcaprm/planner/parameters.hpp"
#include "pcaprm/planner/settings.hpp"
#include "pcaprm/settings/registry.hpp"
#include "pcaprm/validity/motion_validator.hpp"

namespace pcaprm::apps {

// The registry, in the order docs/settings.md and --list-settings show it: each part declared by
// its owner (the region PRM's and the strategies' in planner/settings.hpp, the checkers' in
// collision/settings.hpp, each robot package's in apps/packages/NAME/settings.hpp).
inline constexpr auto settings_registry =
    std::tuple_cat(planner_settings, strategy_settings, tx90_sah_settings,
                   collision::checker_settings, urdf_settings);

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

// Every setting of o in its registered type and range (check_settings), then the region PRM's
// own rules across settings (region_prm_parameters::validate: k_VS and k_MS not both 0, ...):
// what every merge of settings ends with (the robot packages' load, the benchmarks).
template <class Options>
void validate_options(const Options& o) {
    pcaprm::check_settings(settings_registry, o);
    o.prm.validate();
}

// The keys of Options, one line each (the programs' --list-settings).
template <class Options>
[[nodiscard]] std::string settings_listing() {
    return pcaprm::settings_listing<Options>(settings_registry);
}

} // namespace pcaprm::apps
