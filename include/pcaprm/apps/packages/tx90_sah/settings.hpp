#pragma once
// The TX90 + SAH package's settings, declared by their owner: the baselines' arm and hand
// sigmas, the hand lifts' options, the edge metric (apps::grasp_options' members). Light: the
// programs' registry (apps/settings.hpp) includes it without the planner or FCL.
#include <array>
#include <span>
#include <string_view>
#include <tuple>

#include "pcaprm/settings/enum_names.hpp"
#include "pcaprm/settings/registry.hpp"

namespace pcaprm::apps {

// The distance an edge is cut into checked points by (region_prm's EdgeMetric):
//  * controls:      Euclidean distance in the 11-D control space (pcaprm's planner);
//  * joint_radians: Euclidean distance over the 23 joint values in radians (6 arm + 17 hand,
//                   Med and Dist counted separately), as Kautham's linear local planner measures
//                   it (libplanner/linearlocplan.cpp, 2013).
// A runtime choice with one branch per edge (not per check): edges cost tens of checks.
enum class edge_metric { controls, joint_radians };
inline constexpr std::array<std::string_view, 2> edge_metric_names{"controls", "joint_radians"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(edge_metric) noexcept {
    return edge_metric_names;
}

[[nodiscard]] constexpr const char* to_string(edge_metric m) noexcept {
    return name_of(m).data();
}

namespace tx90_sah_settings_detail {
// The hand-arm configuration: 6 arm controls, then 5 hand controls (robots::tx90_sah's
// arm_dimension and hand_dimension; apps/packages/tx90_sah/package.hpp asserts they agree).
inline constexpr int arm = 6;
inline constexpr int hand = 5;
} // namespace tx90_sah_settings_detail

// The entries, in the order docs/settings.md shows them.
inline constexpr auto tx90_sah_settings = [] {
    using namespace settings_detail;
    using tx90_sah_settings_detail::arm;
    using tx90_sah_settings_detail::hand;
    return std::tuple{
        setting{{.key = "gaussian_sigma_arm",
                 .range = positive(),
                 .unit = "control units",
                 .doc = "Gaussian sampler: sigma of the 6 arm controls"},
                PCAPRM_SETTING_SEGMENT(gaussian_sigma, head, arm)},
        setting{{.key = "gaussian_sigma_hand",
                 .range = positive(),
                 .unit = "control units",
                 .doc = "Gaussian sampler: sigma of the 5 hand controls"},
                PCAPRM_SETTING_SEGMENT(gaussian_sigma, tail, hand)},
        setting{{.key = "bridge_sigma_arm",
                 .range = positive(),
                 .unit = "control units",
                 .doc = "bridge sampler: sigma of the 6 arm controls"},
                PCAPRM_SETTING_SEGMENT(bridge_sigma, head, arm)},
        setting{{.key = "bridge_sigma_hand",
                 .range = positive(),
                 .unit = "control units",
                 .doc = "bridge sampler: sigma of the 5 hand controls"},
                PCAPRM_SETTING_SEGMENT(bridge_sigma, tail, hand)},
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
        setting{{.key = "metric",
                 .type = setting_type::named,
                 .names = edge_metric_names,
                 .doc = "edge metric: 11-D controls, or the 23 joints in rad (Kautham's local "
                        "planner)"},
                PCAPRM_SETTING_MEMBER(metric)}};
}();

} // namespace pcaprm::apps
