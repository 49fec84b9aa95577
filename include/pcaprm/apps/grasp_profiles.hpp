#pragma once
// Named parameter profiles of the hand-arm planner: rows of key=value settings of the registry
// (apps/settings.hpp), applied on top of a task's grasp_options. A task file tunes a profile for
// itself (its planner.profiles, docs/scene-format.md): those rows apply after the profile's, then
// the file's planner.settings, then the command line's. Nothing is keyed by a task's name: a
// renamed copy of a task file plans with the same options.
//
//  * strict (default): pcaprm at its best measured settings, strict edge checking (0.005 control
//    units, re-check at 1/10), screened edges (checked at 0.02 when made, in full on a candidate
//    path), baselines per eq. 7 (docs/benchmarks.md has the measurements);
//  * paper: the values the paper's text gives (delta_R 150 mm, delta_I 50 mm, k_VS 10, k_MS 1,
//    40,000 samples, delta_M restart at dist(pos(c_ini), pos(c_goal)), Gaussian / bridge in
//    G_S(delta_I) of eq. 7, Hsu's midpoint bridge), nothing the text does not describe (no
//    init-goal line samples, no direct start/goal attempts), strict eager edge checking; the PCA
//    box stays +-3 sigma (docs/paper.md: +-1.5 sigma cannot grow along a passage);
//  * kautham-2013: the authors' setup: the per-task values of their 2013 demo files (Kautham,
//    demos/IOC_demos/HandArmPRMPCA_AURO2013, commit c226b33d; see docs/paper.md; in the task
//    files' planner.profiles), their local
//    planner (joint-radian metric over the 23 joints, step 0.5 rad, 2^ceil(log2(d/0.5 + 2))
//    points per edge, no re-check), their sample counting (one per sampler attempt), k_VS / k_MS
//    counting free samples, delta_M restart at delta_R, their baseline region and sigmas.
// Every profile checks full self-collision, and every reported path gets the strict re-check
// (strict_verification_resolution) on top, whatever the profile.
#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "pcaprm/apps/grasp.hpp"
#include "pcaprm/apps/profile_names.hpp"
#include "pcaprm/apps/scene_file.hpp"
#include "pcaprm/apps/settings.hpp"

namespace pcaprm::apps {

// Which samplers a row applies to: every one, the PCA family (pca and growth-region: the
// authors' PCA files), the baselines (gaussian and bridge: their Gaussian files).
enum class sampler_family { any, pca, baseline };

[[nodiscard]] constexpr bool applies_to(sampler_family f, sampler_kind k) noexcept {
    switch (f) {
    case sampler_family::any:
        return true;
    case sampler_family::pca:
        return k == sampler_kind::pca || k == sampler_kind::growth_region;
    case sampler_family::baseline:
        return k == sampler_kind::gaussian || k == sampler_kind::bridge;
    }
    return false;
}

[[nodiscard]] constexpr const char* to_string(sampler_family f) noexcept {
    switch (f) {
    case sampler_family::any:
        return "all";
    case sampler_family::pca:
        return "pca";
    case sampler_family::baseline:
        return "baseline";
    }
    return "unknown";
}

// One row of a profile: settings of the registry (apps/settings.hpp), applied in order.
struct profile_row {
    grasp_profile profile;
    sampler_family family;
    std::vector<std::string_view> settings; // "key=value"
};

// The table: a profile's rows apply in order. Sources: the paper's Section 5 and Table 1 caption
// (paper); the authors' 2013 demo files and prmPCAhandarmplanner.cpp / linearlocplan.cpp of
// Kautham commit c226b33d (kautham-2013); measurements of docs/benchmarks.md (strict). What a
// task's own file says for a profile (the yellow-can strict tuning, the per-task values of the
// authors' files) is in that file: data/tasks/*.json, planner.profiles.
inline const std::vector<profile_row> grasp_profile_table{
    // strict: the best measured settings; baselines in G_S(delta_I) of eq. 7; S forgets
    // (effective size 100: on t-object S rarely grows past it, 72/72 either way).
    {grasp_profile::strict,
     sampler_family::any,
     {"delta_r=0.150",
      "delta_i=0.050",
      "k_vs=10",
      "k_ms=1",
      "neighbours=20",
      "max_samples=40000",
      "count_free_vs=false",
      "count_free_ms=false",
      "pca_window=100",
      "interpolated_samples=3",
      "connect_query_probability=0.1",
      "restart=query_distance",
      "resolution=0.005",
      "verify_factor=10",
      "motion_check=certified",
      "edges=screened",
      "lazy_screen=4",
      "subdivision=resolution",
      "metric=controls",
      "budget=checks",
      "baseline=component_ball",
      "gaussian_sigma_arm=0.005",
      "gaussian_sigma_hand=0.1",
      "bridge_sigma_arm=0.005",
      "bridge_sigma_hand=0.1",
      "bridge_points=10"}},
    // paper: the text's values, strict checking.
    {grasp_profile::paper,
     sampler_family::any,
     {"delta_r=0.150",
      "delta_i=0.050",
      "k_vs=10",
      "k_ms=1",
      "neighbours=10",
      "max_samples=40000",
      "count_free_vs=false",
      "count_free_ms=false",
      "interpolated_samples=0",
      "connect_query_probability=0",
      "restart=query_distance",
      "resolution=0.005",
      "verify_factor=10",
      "motion_check=sampled",
      "edges=eager",
      "subdivision=resolution",
      "metric=controls",
      "budget=checks",
      "baseline=component_ball",
      "gaussian_sigma_arm=0.005",
      "gaussian_sigma_hand=0.1",
      "bridge_sigma_arm=0.005",
      "bridge_sigma_hand=0.1",
      "bridge_points=1"}},
    // kautham-2013: what every 2013 file and the code share (prmPCAhandarmplanner.cpp,
    // linearlocplan.cpp at c226b33d). k_MS counts free samples; self-colliding hand postures are
    // redrawn up to 10 times before any check is counted.
    {grasp_profile::kautham_2013,
     sampler_family::any,
     {"k_vs=10",
      "k_ms=1",
      "max_samples=40000",
      "count_free_ms=true",
      "draws_per_free=500",
      "self_collision_redraws=10",
      "interpolated_samples=3",
      "connect_query_probability=1",
      "restart=goal_region",
      "resolution=0.5",
      "verify_factor=1",
      "motion_check=sampled",
      "edges=eager",
      "subdivision=power_of_two",
      "metric=joint_radians",
      "budget=attempts",
      "baseline=authors_2013",
      "gaussian_sigma_arm=0.005",
      "gaussian_sigma_hand=0.1",
      "bridge_sigma_arm=0.005",
      "bridge_sigma_hand=0.1",
      "bridge_points=10"}},
    // k_VS counts free samples with the PCA sampler (up to 500 candidates each), draws with the
    // Gaussian and bridge samplers.
    // init and goal are forced among the neighbours of PCA and init-goal-line samples (bits of
    // sample_source: line 1, vs 2), not of M_S or Gaussian / bridge samples.
    {grasp_profile::kautham_2013,
     sampler_family::pca,
     {"count_free_vs=true", "connect_query_sources=3"}},
    {grasp_profile::kautham_2013,
     sampler_family::baseline,
     {"count_free_vs=false", "connect_query_sources=1"}},
};

// The grasp options of a profile for a task and sampler: the task's paper values, then the
// profile's rows for this sampler, then the task file's rows for this profile and sampler
// (`tuned`: scene_file::profiles; {} for none). Validated.
[[nodiscard]] inline grasp_options profile_options(grasp_profile p, const tasks::task& t,
                                                   sampler_kind k, const tuned_profiles& tuned) {
    grasp_options o = grasp_options_for(t);
    for (const auto& row : grasp_profile_table)
        if (row.profile == p && applies_to(row.family, k))
            for (const auto s : row.settings)
                apply_setting(s, o);
    if (const auto it = tuned.find(std::string_view(to_string(p))); it != tuned.end()) {
        for (const auto& s : it->second.settings)
            apply_setting(s, o);
        for (const auto& s :
             applies_to(sampler_family::pca, k) ? it->second.pca : it->second.baseline)
            apply_setting(s, o);
    }
    o.prm.validate();
    return o;
}

// The profile's options for (task, sampler, the file's tunings), then the settings in order
// (a file's planner.settings, then the command line's), validated.
[[nodiscard]] inline grasp_options options_with_settings(grasp_profile p, const tasks::task& t,
                                                         sampler_kind k,
                                                         const tuned_profiles& tuned,
                                                         const std::vector<std::string>& settings) {
    grasp_options o = profile_options(p, t, k, tuned);
    for (const auto& s : settings)
        apply_setting(s, o);
    validate_options(o);
    return o;
}

// The registry's view of the hand-arm configuration agrees with the model's.
static_assert(tx90_sah_settings_detail::arm == tx90_sah::arm_dimension);
static_assert(tx90_sah_settings_detail::hand == tx90_sah::hand_dimension);

// ---------------------------------------------------------------------------------------------
// docs/settings.md, from the registry and the profile table (test_profiles fails when the file
// differs; PCAPRM_WRITE_DOCS=1 test_profiles rewrites it).

namespace profile_detail {
// The members every robot's planner options share (the registry's common entries apply to it).
struct common_options {
    region_prm_parameters prm;
    double half_width_sigmas = 3.0, min_half_width = 1e-3;
    std::size_t pca_window = 0;
    baseline_region baseline = baseline_region::component_ball;
    int bridge_points = 1;
};

[[nodiscard]] inline std::string cell(std::string_view s) {
    std::string out;
    for (const char c : s)
        out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}
} // namespace profile_detail

[[nodiscard]] inline std::string settings_markdown() {
    using profile_detail::cell;
    tasks::task paper_task;
    paper_task.paper = tasks::paper_params;
    const grasp_options defaults = grasp_options_for(paper_task);
    std::string out =
        "# Settings\n\n"
        "<!-- Generated by pcaprm::apps::settings_markdown() from the registry\n"
        "     (include/pcaprm/apps/settings.hpp) and the profile table\n"
        "     (include/pcaprm/apps/grasp_profiles.hpp). test_profiles fails when this file\n"
        "     differs; rewrite it with: PCAPRM_WRITE_DOCS=1 build/tests/test_profiles -tc='docs*' "
        "-->\n\n"
        "Every planner setting, declared once in `pcaprm::apps::settings_registry`. The same key "
        "and value\nare accepted by `--set key=value` (`tx90_sah_grasp`, `bench_table1`, "
        "`bench_fig6`), by a scene\nfile's `planner.settings` and `planner.profiles` "
        "(docs/scene-format.md), by the profiles' rows,\nby the shortcut flags and by "
        "`RegionPRM`'s OMPL parameters (`params().setParam(\"k_vs\", \"20\")`).\n"
        "`tx90_sah_grasp --list-settings` prints the list.\n\n"
        "Values: a number is decimal or scientific text (`0.05`, `5e-2`); an integer is a number "
        "with an\nintegral value (`10` and `1e1` alike, `1.5` refused); a boolean is `true`, "
        "`false`, `1` or `0`; a\nname is one of those listed. Anything else is refused with "
        "`setting KEY: 'VALUE' is not ...`\n(docs/errors.md).\n\n"
        "Applies to: `all`: every robot's planner options (the members `prm`, "
        "`half_width_sigmas`,\n`min_half_width`, `pca_window`, `baseline`, `bridge_points`); "
        "`TX90 + SAH`: `apps::grasp_options`\nonly; `other robots`: options with that member "
        "only (e.g. URDF robots' `apps::robot_plan_options`);\n`OMPL`: also a parameter of "
        "`RegionPRM` (ompl/region_prm_planner.hpp). Default: the hand-arm\nplanner's value "
        "before any profile (`apps::grasp_options_for(task)`, the paper's Table 1 values).\n\n"
        "| key | value | unit | applies to | shortcut | default | description |\n"
        "|---|---|---|---|---|---|---|\n";
    for_each_registered_setting([&](const auto& e) { // every entry, whatever it applies to
        using entry = std::remove_cvref_t<decltype(e)>;
        const setting_info& s = e.info;
        std::string applies = setting_of<profile_detail::common_options, entry> ? "all"
                              : setting_of<grasp_options, entry>                ? "TX90 + SAH"
                                                                                : "other robots";
        if (setting_of<region_prm_options, entry> && s.key != "resolution") applies += ", OMPL";
        std::string value; // before any profile, for the hand-arm planner
        if constexpr (setting_of<const grasp_options, entry>)
            value = "`" + format_setting(e, defaults) + "`";
        std::string key = "`" + std::string(s.key) + "`";
        if (!s.alias.empty()) key += " (`" + std::string(s.alias) + "`)";
        out += "| " + key + " | " + cell(setting_expectation(s)) + " | " + cell(s.unit) + " | " +
               applies + " | " + (s.flag.empty() ? "" : "`" + std::string(s.flag) + "`") + " | " +
               value + " | " + cell(s.doc) + " |\n";
    });
    out += "\n## Profiles\n\n"
           "`--profile NAME` applies its rows in order, then the task file's rows for it\n"
           "(`planner.profiles`), then the file's `planner.settings`, then `--set` and the "
           "shortcut flags.\n`pca` rows apply to the pca and growth-region samplers, `baseline` "
           "rows to gaussian and bridge.\n\n"
           "| profile | samplers | settings |\n|---|---|---|\n";
    for (const auto& row : grasp_profile_table) {
        std::string list;
        for (const auto x : row.settings)
            list += (list.empty() ? "`" : ", `") + std::string(x) + "`";
        out += std::string("| ") + to_string(row.profile) + " | " + to_string(row.family) + " | " +
               list + " |\n";
    }
    return out;
}

// The options of a scene's task for a profile and sampler: the profile's rows, then the file's
// rows for that profile (planner.profiles), validated (grasp_profiles.hpp's profile_options).
[[nodiscard]] inline grasp_options profile_options(grasp_profile p, const scene_file& s,
                                                   sampler_kind k) {
    return profile_options(p, s.task, k, s.profiles);
}

// Same, then the file's planner.settings, then `settings` (the command line's), validated.
[[nodiscard]] inline grasp_options options_with_settings(grasp_profile p, const scene_file& s,
                                                         sampler_kind k,
                                                         const std::vector<std::string>& settings) {
    std::vector<std::string> all = s.settings;
    all.insert(all.end(), settings.begin(), settings.end());
    return options_with_settings(p, s.task, k, s.profiles, all);
}

} // namespace pcaprm::apps
