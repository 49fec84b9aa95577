#pragma once
// The planner flags the hand-arm programs share (tx90_sah_grasp, bench_table1). Each named flag is
// a shortcut for `--set key=value` (apps::apply_setting) and lands in one list of settings, applied
// on top of the parameter profile: first the --set values, then the named flags. No default is
// repeated here: what no flag sets is the profile's (apps/grasp_profiles.hpp, the one source of
// the parameter values), and `--help` says so. Needs CLI11.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "pcaprm/apps/cli.hpp"
#include "pcaprm/apps/grasp_profiles.hpp"
#include "pcaprm/planner/parameters.hpp"

namespace pcaprm::apps {

// A command-line flag that stands for one setting key.
struct setting_flag {
    std::string_view flag; // "--k-vs"
    std::string_view key;  // "k_vs", an apply_setting key
    std::string_view help;
};

inline constexpr setting_flag planner_flags[] = {
    {"--k-vs", "k_vs", "Samples from V_S (or G_S) per round"},
    {"--k-ms", "k_ms", "Samples from M_S per round"},
    {"--max-samples", "max_samples", "Sample budget (collision-checked samples)"},
    {"--delta-r", "delta_r", "R_S radius [m of wrist position]"},
    {"--delta-i", "delta_i", "I_S radius and M_S step [m]"},
    {"--neighbors", "neighbours", "Nearest neighbours tried per new node"},
    {"--resolution", "resolution",
     "Motion check step [control units, or rad for the kautham-2013 joint metric]"},
    {"--half-width-sigmas", "half_width_sigmas", "PCA box half-width in standard deviations"},
};

// The validator of a flag's value: the same bounds apply_setting enforces, checked by CLI11 so
// that the message names the flag.
[[nodiscard]] inline CLI::Validator setting_flag_check(std::string_view key) {
    if (key == "k_vs" || key == "k_ms") return count_in(0, region_prm_parameters::max_k);
    if (key == "max_samples") return count_in(1, 1'000'000'000);
    if (key == "neighbours") return count_in(1, 100'000);
    return positive_number();
}

namespace detail {
inline void add_setting_flags(CLI::App& app, std::vector<std::string>& settings,
                              std::span<const std::string_view> which, bool all) {
    app.add_option_function<std::vector<std::string>>(
        "--set",
        [&settings](const std::vector<std::string>& v) {
            settings.insert(settings.end(), v.begin(), v.end());
        },
        "key=value on top of the profile (e.g. neighbours=20, baseline=authors_2013; keys: "
        "pcaprm::apps::apply_setting)");
    for (const auto& f : planner_flags) {
        bool wanted = all;
        for (const auto w : which)
            wanted = wanted || w == f.flag;
        if (!wanted) continue;
        const std::string key(f.key);
        app.add_option_function<std::string>(
               std::string(f.flag),
               [&settings, key](const std::string& v) { settings.push_back(key + "=" + v); },
               std::string(f.help) + " (default: the profile's; = --set " + key + "=VALUE)")
            ->check(setting_flag_check(f.key));
    }
}
} // namespace detail

// Adds --set and the named flags of `which` (e.g. {"--k-vs", "--max-samples"}; empty: --set
// only). Every value is appended to `settings` as key=value: the --set values, then the flags.
inline void add_setting_flags(CLI::App& app, std::vector<std::string>& settings,
                              std::span<const std::string_view> which) {
    detail::add_setting_flags(app, settings, which, false);
}

// Adds --set and every flag of planner_flags.
inline void add_setting_flags(CLI::App& app, std::vector<std::string>& settings) {
    detail::add_setting_flags(app, settings, {}, true);
}

} // namespace pcaprm::apps
