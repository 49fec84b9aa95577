#pragma once
// Named parameter profiles of the hand-arm planner: one table of data, applied on top of a task's
// grasp_options. Explicit settings (CLI flags) are applied after a profile and override it.
//
//  * strict (default): pcaprm at its best measured settings, strict edge checking (0.005 control
//    units, re-check at 1/10), baselines per eq. 7 (docs/benchmarks.md has the measurements);
//  * paper: the values the paper's text gives (delta_R 150 mm, delta_I 50 mm, k_VS 10, k_MS 1,
//    40,000 samples, delta_M restart at dist(pos(c_ini), pos(c_goal)), Gaussian / bridge in
//    G_S(delta_I) of eq. 7, Hsu's midpoint bridge), nothing the text does not describe (no
//    init-goal line samples, no direct start/goal attempts), strict edge checking; the PCA box
//    stays +-3 sigma (docs/paper.md: +-1.5 sigma cannot grow along a passage);
//  * kautham-2013: the authors' setup: the per-task values of their 2013 demo files (Kautham,
//    demos/IOC_demos/HandArmPRMPCA_AURO2013, commit c226b33d; see docs/paper.md), their local
//    planner (joint-radian metric over the 23 joints, step 0.5 rad, 2^ceil(log2(d/0.5 + 2))
//    points per edge, no re-check), their sample counting (one per sampler attempt), k_VS / k_MS
//    counting free samples, delta_M restart at delta_R, their baseline region and sigmas.
// Every profile checks full self-collision, and every reported path gets the strict re-check
// (strict_verification_resolution) on top, whatever the profile.
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "pcaprm/apps/grasp.hpp"

namespace pcaprm::apps {

enum class grasp_profile { strict, paper, kautham_2013 };

[[nodiscard]] constexpr const char* to_string(grasp_profile p) noexcept {
    switch (p) {
    case grasp_profile::strict:
        return "strict";
    case grasp_profile::paper:
        return "paper";
    case grasp_profile::kautham_2013:
        return "kautham-2013";
    }
    return "unknown";
}

[[nodiscard]] constexpr std::optional<grasp_profile> grasp_profile_from_name(std::string_view n) {
    if (n == "strict") return grasp_profile::strict;
    if (n == "paper") return grasp_profile::paper;
    if (n == "kautham-2013") return grasp_profile::kautham_2013;
    return std::nullopt;
}

inline constexpr std::array<std::string_view, 3> grasp_profile_names{"strict", "paper",
                                                                     "kautham-2013"};

// Which samplers a row applies to.
enum class sampler_family { any, pca, baseline };

// The settings a profile row may change; an empty field keeps the value before it.
struct profile_values {
    std::optional<double> delta_r{};
    std::optional<double> delta_i{};
    std::optional<int> k_vs{};
    std::optional<int> k_ms{};
    std::optional<std::size_t> neighbours{};
    std::optional<std::size_t> max_samples{};
    std::optional<bool> count_free_vs{};
    std::optional<bool> count_free_ms{};
    std::optional<std::size_t> draws_per_free{};
    std::optional<int> self_collision_redraws{};
    std::optional<double> growth_hand_half_range{};
    std::optional<std::size_t> pca_window{};
    std::optional<int> interpolated_samples{};
    std::optional<double> connect_query_probability{};
    std::optional<unsigned> connect_query_sources{};
    std::optional<delta_m_restart> restart{};
    std::optional<double> resolution{};
    std::optional<double> verify_factor{};
    std::optional<motion_subdivision> subdivision{};
    std::optional<edge_metric> metric{};
    std::optional<sample_counting> budget{};
    std::optional<baseline_region> baseline{};
    std::optional<double> gaussian_sigma_arm{};
    std::optional<double> gaussian_sigma_hand{};
    std::optional<double> bridge_sigma_arm{};
    std::optional<double> bridge_sigma_hand{};
    std::optional<int> bridge_points{};
};

struct profile_row {
    grasp_profile profile;
    std::string_view task; // "" = every task
    sampler_family family;
    profile_values values;
};

// The table. Rows apply in order: a profile's general rows first, then its task rows.
// Sources: the paper's Section 5 and Table 1 caption (paper); the authors' 2013 demo files and
// prmPCAhandarmplanner.cpp / linearlocplan.cpp of Kautham commit c226b33d (kautham-2013);
// measurements of docs/benchmarks.md (strict).
inline const std::array<profile_row, 12> grasp_profile_table{{
    // strict: the best measured settings; baselines in G_S(delta_I) of eq. 7; S forgets
    // (effective size 100: on t-object S rarely grows past it, 72/72 either way).
    {grasp_profile::strict,
     "",
     sampler_family::any,
     {.delta_r = 0.150,
      .delta_i = 0.050,
      .k_vs = 10,
      .k_ms = 1,
      .neighbours = 20,
      .max_samples = 40000,
      .count_free_vs = false,
      .count_free_ms = false,
      .pca_window = 100,
      .interpolated_samples = 3,
      .connect_query_probability = 0.1,
      .restart = delta_m_restart::query_distance,
      .resolution = 0.005,
      .verify_factor = 10.0,
      .subdivision = motion_subdivision::resolution,
      .metric = edge_metric::controls,
      .budget = sample_counting::checks,
      .baseline = baseline_region::component_ball,
      .gaussian_sigma_arm = 0.005,
      .gaussian_sigma_hand = 0.1,
      .bridge_sigma_arm = 0.005,
      .bridge_sigma_hand = 0.1,
      .bridge_points = 10}},
    // strict on yellow-can (docs/benchmarks.md, "Strict settings"; 72 runs each): the
    // init-goal line samples and direct init/goal attempts cost more than they give there,
    // 40 neighbours help, and M_S hands near the centre's posture connect to the goal's pocket:
    // the general rows solved 15/20 (median 18,403 samples); without line samples and attempts
    // and with 40 neighbours 68/72 (9,823); plus M_S hands +-0.5: 69/72 (7,786); plus a
    // forgetting S of effective size 30: 72/72 (5,604; 15: 72/72, 4,853; 100: 72/72, 7,109).
    // Why forgetting works: in the failing runs V_S stays on the goal's pocket, whose old
    // samples dominate an unweighted S (docs/benchmarks.md).
    {grasp_profile::strict,
     "yellow-can",
     sampler_family::any,
     {.neighbours = 40,
      .growth_hand_half_range = 0.5,
      .pca_window = 30,
      .interpolated_samples = 0,
      .connect_query_probability = 0.0}},
    // paper: the text's values, strict checking.
    {grasp_profile::paper,
     "",
     sampler_family::any,
     {.delta_r = 0.150,
      .delta_i = 0.050,
      .k_vs = 10,
      .k_ms = 1,
      .neighbours = 10,
      .max_samples = 40000,
      .count_free_vs = false,
      .count_free_ms = false,
      .interpolated_samples = 0,
      .connect_query_probability = 0.0,
      .restart = delta_m_restart::query_distance,
      .resolution = 0.005,
      .verify_factor = 10.0,
      .subdivision = motion_subdivision::resolution,
      .metric = edge_metric::controls,
      .budget = sample_counting::checks,
      .baseline = baseline_region::component_ball,
      .gaussian_sigma_arm = 0.005,
      .gaussian_sigma_hand = 0.1,
      .bridge_sigma_arm = 0.005,
      .bridge_sigma_hand = 0.1,
      .bridge_points = 1}},
    // kautham-2013: what every 2013 file and the code share (prmPCAhandarmplanner.cpp,
    // linearlocplan.cpp at c226b33d). k_MS counts free samples; self-colliding hand postures are
    // redrawn up to 10 times before any check is counted.
    {grasp_profile::kautham_2013,
     "",
     sampler_family::any,
     {.k_vs = 10,
      .k_ms = 1,
      .max_samples = 40000,
      .count_free_ms = true,
      .draws_per_free = 500,
      .self_collision_redraws = 10,
      .interpolated_samples = 3,
      .connect_query_probability = 1.0,
      .restart = delta_m_restart::goal_region,
      .resolution = 0.5,
      .verify_factor = 1.0,
      .subdivision = motion_subdivision::power_of_two,
      .metric = edge_metric::joint_radians,
      .budget = sample_counting::attempts,
      .baseline = baseline_region::authors_2013,
      .gaussian_sigma_arm = 0.005,
      .gaussian_sigma_hand = 0.1,
      .bridge_sigma_arm = 0.005,
      .bridge_sigma_hand = 0.1,
      .bridge_points = 10}},
    // k_VS counts free samples with the PCA sampler (up to 500 candidates each), draws with the
    // Gaussian and bridge samplers.
    // init and goal are forced among the neighbours of PCA and init-goal-line samples (bits of
    // sample_source: line 1, vs 2), not of M_S or Gaussian / bridge samples.
    {grasp_profile::kautham_2013,
     "",
     sampler_family::pca,
     {.count_free_vs = true, .connect_query_sources = 3}},
    {grasp_profile::kautham_2013,
     "",
     sampler_family::baseline,
     {.count_free_vs = false, .connect_query_sources = 1}},
    // TX90_RHand_PCA_Shelf_T_twoCans.xml / _threeCans.xml: delta_R 150, delta_I 50, 20 neighbours.
    {grasp_profile::kautham_2013,
     "t-object",
     sampler_family::pca,
     {.delta_r = 0.150, .delta_i = 0.050, .neighbours = 20}},
    {grasp_profile::kautham_2013,
     "t-object-three-cans",
     sampler_family::pca,
     {.delta_r = 0.150, .delta_i = 0.050, .neighbours = 20}},
    // TX90_RHand_PCA_TableSevenCans.xml: delta_R 250, delta_I 30, 10 neighbours.
    {grasp_profile::kautham_2013,
     "yellow-can",
     sampler_family::pca,
     {.delta_r = 0.250, .delta_i = 0.030, .neighbours = 10}},
    // TX90_RHand_Gaussian_Shelf_T_trheeCans.xml (the t-object Gaussian file, step 0.2):
    // delta_R 150, delta_I 50, 40 neighbours.
    {grasp_profile::kautham_2013,
     "t-object",
     sampler_family::baseline,
     {.delta_r = 0.150, .delta_i = 0.050, .neighbours = 40, .resolution = 0.2}},
    {grasp_profile::kautham_2013,
     "t-object-three-cans",
     sampler_family::baseline,
     {.delta_r = 0.150, .delta_i = 0.050, .neighbours = 40, .resolution = 0.2}},
    // TX90_RHand_Gaussian_TableSevenCans.xml: delta_R 250, delta_I 50, 40 neighbours.
    {grasp_profile::kautham_2013,
     "yellow-can",
     sampler_family::baseline,
     {.delta_r = 0.250, .delta_i = 0.050, .neighbours = 40}},
}};

namespace detail {
template <class T, class U>
void apply_if(const std::optional<T>& v, U& out) {
    if (v) out = static_cast<U>(*v);
}
} // namespace detail

// Applies one row's values to grasp options.
inline void apply(const profile_values& v, grasp_options& o) {
    using detail::apply_if;
    apply_if(v.delta_r, o.prm.delta_r);
    apply_if(v.delta_i, o.prm.delta_i);
    apply_if(v.k_vs, o.prm.k_vs);
    apply_if(v.k_ms, o.prm.k_ms);
    apply_if(v.neighbours, o.prm.roadmap.neighbors);
    apply_if(v.max_samples, o.prm.max_samples);
    apply_if(v.count_free_vs, o.prm.count_free_vs);
    apply_if(v.count_free_ms, o.prm.count_free_ms);
    apply_if(v.draws_per_free, o.prm.draws_per_free);
    apply_if(v.self_collision_redraws, o.regions.self_collision_redraws);
    apply_if(v.growth_hand_half_range, o.regions.growth_hand_half_range);
    apply_if(v.pca_window, o.pca_window);
    apply_if(v.interpolated_samples, o.prm.interpolated_samples);
    apply_if(v.connect_query_probability, o.prm.connect_query_probability);
    apply_if(v.connect_query_sources, o.prm.connect_query_sources);
    apply_if(v.restart, o.prm.restart);
    apply_if(v.resolution, o.prm.resolution);
    apply_if(v.verify_factor, o.prm.verify_factor);
    apply_if(v.subdivision, o.prm.subdivision);
    apply_if(v.metric, o.metric);
    apply_if(v.budget, o.prm.budget);
    apply_if(v.baseline, o.baseline);
    apply_if(v.bridge_points, o.bridge_points);
    if (v.gaussian_sigma_arm)
        o.gaussian_sigma.head<tx90_sah::arm_dimension>().setConstant(*v.gaussian_sigma_arm);
    if (v.gaussian_sigma_hand)
        o.gaussian_sigma.tail<tx90_sah::hand_dimension>().setConstant(*v.gaussian_sigma_hand);
    if (v.bridge_sigma_arm)
        o.bridge_sigma.head<tx90_sah::arm_dimension>().setConstant(*v.bridge_sigma_arm);
    if (v.bridge_sigma_hand)
        o.bridge_sigma.tail<tx90_sah::hand_dimension>().setConstant(*v.bridge_sigma_hand);
}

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

// The grasp options of a profile for a task and sampler: the task's paper values, then the
// profile's general rows, then its rows for this task.
[[nodiscard]] inline grasp_options profile_options(grasp_profile p, const tasks::task& t,
                                                   sampler_kind k) {
    grasp_options o = grasp_options_for(t);
    for (int pass = 0; pass < 2; ++pass)
        for (const auto& row : grasp_profile_table)
            if (row.profile == p && (pass == 0) == row.task.empty() &&
                (row.task.empty() || row.task == t.name) && applies_to(row.family, k))
                apply(row.values, o);
    o.prm.validate();
    return o;
}

// One named setting, "key=value", applied on top of a profile (benchmarks' --set, the demo's
// flags). Keys: the profile_values fields. Throws pcaprm::error naming the key or the value.
inline void apply_setting(std::string_view setting, grasp_options& o) {
    const auto eq = setting.find('=');
    if (eq == std::string_view::npos || eq == 0)
        throw error(errc::invalid_parameter,
                    "setting '" + std::string(setting) + "' is not of the form key=value");
    const std::string key(setting.substr(0, eq)), val(setting.substr(eq + 1));
    const auto bad = [&](const char* what) {
        return error(errc::invalid_parameter,
                     "setting " + key + ": '" + val + "' is not " + std::string(what));
    };
    const auto number = [&] {
        std::size_t used = 0;
        double x = 0.0;
        try {
            x = std::stod(val, &used);
        } catch (const std::exception&) {
            throw bad("a number");
        }
        if (used != val.size() || !std::isfinite(x)) throw bad("a finite number");
        return x;
    };
    const auto integer = [&](long long lo, long long hi) {
        const double x = number();
        if (x != std::floor(x) || x < static_cast<double>(lo) || x > static_cast<double>(hi))
            throw bad(
                ("an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]").c_str());
        return static_cast<long long>(x);
    };
    const auto boolean = [&] {
        if (val == "true" || val == "1") return true;
        if (val == "false" || val == "0") return false;
        throw bad("true or false");
    };
    profile_values v;
    if (key == "delta_r")
        v.delta_r = number();
    else if (key == "delta_i")
        v.delta_i = number();
    else if (key == "k_vs")
        v.k_vs = static_cast<int>(integer(0, 1000000));
    else if (key == "k_ms")
        v.k_ms = static_cast<int>(integer(0, 1000000));
    else if (key == "neighbours" || key == "neighbors")
        v.neighbours = static_cast<std::size_t>(integer(1, 100000));
    else if (key == "max_samples")
        v.max_samples = static_cast<std::size_t>(integer(1, 1000000000));
    else if (key == "count_free_vs")
        v.count_free_vs = boolean();
    else if (key == "count_free_ms")
        v.count_free_ms = boolean();
    else if (key == "draws_per_free")
        v.draws_per_free = static_cast<std::size_t>(integer(1, 1000000));
    else if (key == "self_collision_redraws")
        v.self_collision_redraws = static_cast<int>(integer(0, 1000));
    else if (key == "interpolated_samples")
        v.interpolated_samples = static_cast<int>(integer(0, 1000));
    else if (key == "connect_query_probability")
        v.connect_query_probability = number();
    else if (key == "connect_query_sources")
        v.connect_query_sources = static_cast<unsigned>(integer(0, 7));
    else if (key == "restart") {
        if (val == "query_distance")
            v.restart = delta_m_restart::query_distance;
        else if (val == "goal_region")
            v.restart = delta_m_restart::goal_region;
        else
            throw bad("query_distance or goal_region");
    } else if (key == "resolution")
        v.resolution = number();
    else if (key == "verify_factor")
        v.verify_factor = number();
    else if (key == "subdivision") {
        if (val == "resolution")
            v.subdivision = motion_subdivision::resolution;
        else if (val == "power_of_two")
            v.subdivision = motion_subdivision::power_of_two;
        else
            throw bad("resolution or power_of_two");
    } else if (key == "metric") {
        if (val == "controls")
            v.metric = edge_metric::controls;
        else if (val == "joint_radians")
            v.metric = edge_metric::joint_radians;
        else
            throw bad("controls or joint_radians");
    } else if (key == "budget") {
        if (val == "checks")
            v.budget = sample_counting::checks;
        else if (val == "attempts")
            v.budget = sample_counting::attempts;
        else
            throw bad("checks or attempts");
    } else if (key == "baseline") {
        if (val == "component_ball")
            v.baseline = baseline_region::component_ball;
        else if (val == "authors_2013")
            v.baseline = baseline_region::authors_2013;
        else if (val == "fixed_goal_ball")
            v.baseline = baseline_region::fixed_goal_ball;
        else
            throw bad("component_ball, authors_2013 or fixed_goal_ball");
    } else if (key == "gaussian_sigma_arm")
        v.gaussian_sigma_arm = number();
    else if (key == "gaussian_sigma_hand")
        v.gaussian_sigma_hand = number();
    else if (key == "bridge_sigma_arm")
        v.bridge_sigma_arm = number();
    else if (key == "bridge_sigma_hand")
        v.bridge_sigma_hand = number();
    else if (key == "bridge_points")
        v.bridge_points = static_cast<int>(integer(1, 1000));
    else if (key == "growth_hand_half_range") {
        v.growth_hand_half_range = number();
        if (*v.growth_hand_half_range < 0.0 || *v.growth_hand_half_range > 1.0)
            throw bad("a number in [0, 1]");
    } else if (key == "pca_window") {
        const auto w = integer(0, 1000000);
        if (w == 1) throw bad("0 (no forgetting) or >= 2");
        v.pca_window = static_cast<std::size_t>(w);
    } else if (key == "half_width_sigmas") {
        o.half_width_sigmas = number();
        pcaprm::detail::require_positive(o.half_width_sigmas, "setting half_width_sigmas");
        return;
    } else
        throw error(errc::invalid_parameter, "unknown setting '" + key + "'");
    apply(v, o);
}

// The profile's options for (task, sampler), then the settings in order, validated.
[[nodiscard]] inline grasp_options options_with_settings(grasp_profile p, const tasks::task& t,
                                                         sampler_kind k,
                                                         const std::vector<std::string>& settings) {
    grasp_options o = profile_options(p, t, k);
    for (const auto& s : settings)
        apply_setting(s, o);
    o.prm.validate();
    return o;
}

} // namespace pcaprm::apps
