#pragma once
// The checkers' choices and their settings, declared by their owner (no FCL here: the programs'
// registry, apps/settings.hpp, includes this without the collision library):
//  * narrow_phase: the pair test behind the filters of collision::fcl_checker;
//  * verification: how a returned path is checked before it is called verified (path_check,
//    planner/path_tools.hpp; collision::check_path certifies or samples it).
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>

#include "../planner/path_tools.hpp"
#include "../settings/enum_names.hpp"
#include "../settings/registry.hpp"

namespace pcaprm::collision {

// The pair test behind the filters: FCL's collide for every pair (the reference: the strict
// re-check of paths uses it), or the analytic tests of geometry/narrow_phase.hpp, with FCL for
// the pairs they leave undecided (meshes; a GJK without a decision). The two agree but within
// FCL's own tolerance (libccd's GJK decides cylinder pairs to ~1e-6 m; test_narrow_phase).
enum class narrow_phase : std::uint8_t { fcl, analytic };
inline constexpr std::array<std::string_view, 2> narrow_phase_names{"fcl", "analytic"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(narrow_phase) noexcept {
    return narrow_phase_names;
}

[[nodiscard]] constexpr const char* to_string(narrow_phase n) noexcept {
    return name_of(n).data();
}

// The entries of an options type with `narrow` (a narrow_phase) and `verification` (a
// path_check) members, in the order docs/settings.md shows them.
inline constexpr auto checker_settings = std::tuple{
    setting{{.key = "narrow_phase",
             .type = setting_type::named,
             .names = narrow_phase_names,
             .doc = "the planner's pair tests: analytic (geometry/narrow_phase.hpp, a mesh's "
                    "bounding box first; FCL for what it leaves undecided) or FCL only; the "
                    "strict re-check of a path always uses FCL"},
            PCAPRM_SETTING_MEMBER(narrow)},
    setting{{.key = "verification",
             .type = setting_type::named,
             .names = path_check_names,
             .doc = "how a returned path is checked before it is called verified, on a fresh "
                    "FCL checker: every segment certified (a proof) or sampled at the strict "
                    "resolution (the paper's reproduction)"},
            PCAPRM_SETTING_MEMBER(verification)}};

} // namespace pcaprm::collision
