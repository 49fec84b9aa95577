#pragma once
// What a planner's path goes through after planning, for any configuration space and checker:
//
//   verify_path(space, checker, path, resolution)      every waypoint, every segment at
//                                                       `resolution`: the strict re-check
//   shortcut_path(space, checker, path, resolution, tries, rng)
//                                                       random shortcutting (each try one motion
//                                                       check at `resolution`)
//   path_length(space, path)                            sum of the space's distances
//
// The checker is used as given (pass a fresh one for an independent re-check).
#include <cstddef>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "../random.hpp"
#include "../settings/enum_names.hpp"
#include "../space/configuration_space.hpp"
#include "../validity/motion_validator.hpp"
#include "../validity/state_validity_checker.hpp"

namespace pcaprm {

struct path_verification {
    bool valid = true;
    std::size_t checks = 0;        // configurations checked
    std::size_t first_invalid = 0; // waypoint index, or segment i (waypoints i, i+1)
    bool invalid_waypoint = false; // the failure is a waypoint (else a segment interior)
    // A certified check (collision/certified_motion.hpp): valid is then a proof; queries and
    // configurations are its clearance bounds and the configurations placed; `detail` names a
    // collision's configuration and bodies or why the check could not decide.
    bool certified = false;
    std::size_t queries = 0, configurations = 0;
    std::string detail;
};

// How a returned path is checked before it is called verified (setting `verification`):
//  * certified: every waypoint checked and every segment proved free as a whole
//               (collision/certified_motion.hpp); a robot that cannot bound its motions is
//               sampled instead, and the result says so (certified false);
//  * sampled:   every waypoint and every segment at a resolution (the paper's reproduction).
enum class path_check { certified, sampled };
inline constexpr std::array<std::string_view, 2> path_check_names{"certified", "sampled"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(path_check) noexcept {
    return path_check_names;
}

[[nodiscard]] constexpr const char* to_string(path_check c) noexcept {
    return name_of(c).data();
}

template <configuration_space Space, class Checker>
requires state_validity_checker<Checker, typename Space::configuration>
[[nodiscard]] path_verification verify_path(const Space& space, Checker& checker,
                                            const std::vector<typename Space::configuration>& path,
                                            double resolution) {
    discrete_motion_validator motion(space, checker, resolution);
    path_verification v;
    for (std::size_t i = 0; i < path.size(); ++i) {
        ++v.checks;
        if (!checker.is_valid(path[i])) {
            v.valid = false;
            v.first_invalid = i;
            v.invalid_waypoint = true;
            return v;
        }
    }
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        if (!motion.is_valid(path[i], path[i + 1])) {
            v.valid = false;
            v.checks += motion.checks();
            v.first_invalid = i;
            return v;
        }
    v.checks += motion.checks();
    return v;
}

// Random shortcutting: `tries` times pick two waypoints i < j - 1 and replace the waypoints
// between them by the straight segment if it is collision-free at `resolution`. Returns the
// number of shortcuts applied. Every draw comes from rng.
template <configuration_space Space, class Checker, random_engine Rng>
requires state_validity_checker<Checker, typename Space::configuration> std::size_t
shortcut_path(const Space& space, Checker& checker,
              std::vector<typename Space::configuration>& path, double resolution,
              std::size_t tries, Rng& rng) {
    discrete_motion_validator motion(space, checker, resolution);
    std::size_t applied = 0;
    for (std::size_t k = 0; k < tries && path.size() > 2; ++k) {
        std::uniform_int_distribution<std::size_t> pick(0, path.size() - 1);
        std::size_t i = pick(rng), j = pick(rng);
        if (i > j) std::swap(i, j);
        if (j < i + 2) continue;
        if (!motion.is_valid(path[i], path[j])) continue;
        path.erase(path.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                   path.begin() + static_cast<std::ptrdiff_t>(j));
        ++applied;
    }
    return applied;
}

template <configuration_space Space>
[[nodiscard]] double path_length(const Space& space,
                                 const std::vector<typename Space::configuration>& path) {
    double l = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        l += space.distance(path[i], path[i + 1]);
    return l;
}

} // namespace pcaprm
