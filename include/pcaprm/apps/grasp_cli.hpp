#pragma once
// The planner flags the hand-arm programs share (tx90_sah_grasp, bench_table1, bench_fig6), made
// from the settings registry (apps/settings.hpp): `--set key=value`, `--list-settings`, and a
// shortcut flag for every entry that names one (`--k-vs` is `--set k_vs=`), checked by the same
// rule as --set and worded alike (`--k-vs: setting k_vs: '1.5' is not an integer in [0, ...]`).
// Every value lands in one list of settings, applied on top of the parameter profile: first the
// --set values, then the shortcuts. No default is repeated here: what no flag sets is the
// profile's (apps/grasp_profiles.hpp), and `--help` says so. Needs CLI11.
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "pcaprm/apps/cli.hpp"
#include "pcaprm/apps/grasp_profiles.hpp"
#include "pcaprm/apps/settings.hpp"

namespace pcaprm::apps {

// The CLI11 validator of a setting's value: the registry's parse (type and range), its message.
[[nodiscard]] inline CLI::Validator setting_check(const setting_info& info) {
    return CLI::Validator(
        [&info](std::string& s) -> std::string {
            try {
                (void)parse_setting_value(info, info.key, s);
                return {};
            } catch (const error& e) {
                return error_message(e);
            }
        },
        setting_expectation(info));
}

namespace cli_detail {
// --set: every value appended to `settings`.
inline void add_set_option(CLI::App& app, std::vector<std::string>& settings) {
    app.add_option_function<std::vector<std::string>>(
        "--set",
        [&settings](const std::vector<std::string>& v) {
            settings.insert(settings.end(), v.begin(), v.end());
        },
        "key=value on top of the profile (e.g. neighbours=20, baseline=authors_2013); "
        "--list-settings lists the keys (docs/settings.md)");
}

// The shortcut flag of one entry (`--k-vs V` appends "k_vs=V"), checked like --set.
inline void add_shortcut_flag(CLI::App& app, std::vector<std::string>& settings,
                              const setting_info& info) {
    const std::string key(info.key);
    std::string help(info.doc);
    if (!info.unit.empty()) help += " [" + std::string(info.unit) + "]";
    app.add_option_function<std::string>(
           std::string(info.flag),
           [&settings, key](const std::string& v) { settings.push_back(key + "=" + v); },
           help + " (default: the profile's; = --set " + key + "=VALUE)")
        ->check(setting_check(info));
}

template <class Options>
void add_setting_flags(CLI::App& app, std::vector<std::string>& settings,
                       std::span<const std::string_view> which, bool all) {
    add_set_option(app, settings);
    app.add_flag_callback(
        "--list-settings",
        [] {
            std::fputs(settings_listing<Options>().c_str(), stdout);
            throw CLI::Success();
        },
        "Print every --set key with its type, range, unit and shortcut, and exit");
    for_each_setting<Options>([&](const auto& e) {
        const setting_info& info = e.info;
        if (info.flag.empty()) return;
        bool wanted = all;
        for (const auto w : which)
            wanted = wanted || w == info.flag;
        if (wanted) add_shortcut_flag(app, settings, info);
    });
}
} // namespace cli_detail

// Adds --set, --list-settings and the shortcut flags of `which` (e.g. {"--k-vs",
// "--max-samples"}; empty: none). Every value is appended to `settings` as key=value: the --set
// values, then the flags. --list-settings throws CLI::Success after printing (exit code 0).
template <class Options = grasp_options>
void add_setting_flags(CLI::App& app, std::vector<std::string>& settings,
                       std::span<const std::string_view> which) {
    cli_detail::add_setting_flags<Options>(app, settings, which, false);
}

// Adds --set, --list-settings and every shortcut flag of the registry that applies to Options.
template <class Options = grasp_options>
void add_setting_flags(CLI::App& app, std::vector<std::string>& settings) {
    cli_detail::add_setting_flags<Options>(app, settings, {}, true);
}

} // namespace pcaprm::apps
