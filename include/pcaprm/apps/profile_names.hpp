#pragma once
// The flagship's parameter profiles by name, and what a task file tunes per profile: the part of
// apps/grasp_profiles.hpp that a scene file reader needs (no planner, no collision library).
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pcaprm/settings/enum_names.hpp"

namespace pcaprm::apps {

enum class grasp_profile { strict, paper, kautham_2013 };
inline constexpr std::array<std::string_view, 3> grasp_profile_names{"strict", "paper",
                                                                     "kautham-2013"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(grasp_profile) noexcept {
    return grasp_profile_names;
}

[[nodiscard]] constexpr const char* to_string(grasp_profile p) noexcept {
    return name_of(p).data();
}

[[nodiscard]] constexpr std::optional<grasp_profile> grasp_profile_from_name(std::string_view n) {
    return enum_from_name<grasp_profile>(n);
}

// What a task file says for one profile (its planner.profiles.<name>): `settings` for every
// sampler, then `pca` (pca, growth-region) or `baseline` (gaussian, bridge) rows.
struct profile_tuning {
    std::vector<std::string> settings, pca, baseline;
    [[nodiscard]] bool empty() const noexcept {
        return settings.empty() && pca.empty() && baseline.empty();
    }
};

// A task file's tunings, by profile name (strict, paper, kautham-2013).
using tuned_profiles = std::map<std::string, profile_tuning, std::less<>>;

} // namespace pcaprm::apps
