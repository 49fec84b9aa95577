#pragma once
// The URDF package's settings, declared by their owner: the region space, the baselines' one
// sigma for every joint, the tip lift's perturbation (apps::robot_plan_options' members). Light:
// the programs' registry (apps/settings.hpp) includes it without the planner, urdfdom or FCL.
#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <tuple>

#include "pcaprm/settings/enum_names.hpp"
#include "pcaprm/settings/registry.hpp"

namespace pcaprm::apps {

// Where the regions I_S, R_S, M_S and the baselines' G_S are balls:
//  * joint: of configurations (pos(c) = c; radii in rad, m for prismatic joints);
//  * tip:   of tip positions (pos(c) = the tip link's origin; radii in m), a sampled position
//           lifted to a configuration by the numeric IK from the ball's centre configuration.
enum class region_space { joint, tip };
inline constexpr std::array<std::string_view, 2> region_space_names{"joint", "tip"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(region_space) noexcept {
    return region_space_names;
}

[[nodiscard]] constexpr const char* to_string(region_space s) noexcept {
    return name_of(s).data();
}

[[nodiscard]] inline std::optional<region_space> region_space_from_name(std::string_view n) {
    return enum_from_name<region_space>(n);
}

// The entries, in the order docs/settings.md shows them.
inline constexpr auto urdf_settings = [] {
    using namespace settings_detail;
    return std::tuple{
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
}();

} // namespace pcaprm::apps
