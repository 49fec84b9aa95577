#pragma once
// Parameters of the region-based PRM (Algorithms 2 and 3). Radii are in projected units (metres of
// wrist position for the hand-arm, configuration units for a point robot). Defaults: the paper's
// Table 1 (delta_R 150 mm, delta_I 50 mm, k_VS 10, k_MS 1, 40,000 samples).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "../error.hpp"
#include "../roadmap/roadmap_parameters.hpp"
#include "../settings/enum_names.hpp"
#include "../validity/motion_validator.hpp"

namespace pcaprm {

// Where a sample came from (bits, for connect_query_sources).
enum class sample_source : unsigned { line = 1, vs = 2, ms = 4 };

// What max_samples (MaxTrials) counts:
//  * checks:   configurations collision-checked by the samplers (the paper's Table 1 caption);
//  * attempts: sampler attempts that checked anything (the authors' code: one per Gaussian pair,
//              one per bridge test, one per PCA / uniform draw).
// Both are reported in every result (plan_result::samples, plan_result::attempts).
enum class sample_counting { checks, attempts };
inline constexpr std::array<std::string_view, 2> sample_counting_names{"checks", "attempts"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(sample_counting) noexcept {
    return sample_counting_names;
}

// When an edge's segment is motion-checked:
//  * eager:    when the edge is made (PRM-ADD), as the paper's PRM does; the components are
//              those of free edges;
//  * screened: PRM-ADD checks the edge at lazy_screen x resolution only (most colliding edges
//              fail there, in a few checks) and makes it if that passes; the rest of the check
//              waits until a candidate path needs the edge, as in Lazy PRM;
//  * lazy:     PRM-ADD makes every edge unchecked (Lazy PRM, Bohlin and Kavraki 2000).
// With screened and lazy edges, PRM-SOLVE checks the unchecked edges of the shortest path from
// both ends inwards (at the final-path resolution when verify_factor > 1, which includes the
// planning one), removes the first that fails and searches again. The components, and so
// CONN-COMP(c_goal), S and the centres of M_S and G_S, count the unchecked edges (docs/paper.md,
// "Lazy edges").
enum class edge_evaluation { eager, screened, lazy };
inline constexpr std::array<std::string_view, 3> edge_evaluation_names{"eager", "screened", "lazy"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(edge_evaluation) noexcept {
    return edge_evaluation_names;
}

// How the edges of a found path are proved free before it is returned (the final-path check):
//  * sampled:   every edge re-checked at resolution / verify_factor (points in bisection order);
//  * certified: every edge proved free as a whole by clearance and displacement bounds
//               (collision/certified_motion.hpp), by a checker that can (motion_certifying:
//               collision::fcl_checker of a robot with a kinematic tree); verify_factor is then
//               not used. A query with another checker throws.
enum class motion_checking { sampled, certified };
inline constexpr std::array<std::string_view, 2> motion_checking_names{"sampled", "certified"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(motion_checking) noexcept {
    return motion_checking_names;
}

enum class delta_m_restart {
    query_distance, // paper: restart when delta_M > dist(pos(c_ini), pos(c_goal))
    goal_region,    // authors' code: restart when delta_M > delta_R
};
inline constexpr std::array<std::string_view, 2> delta_m_restart_names{"query_distance",
                                                                       "goal_region"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(delta_m_restart) noexcept {
    return delta_m_restart_names;
}

struct region_prm_parameters {
    double delta_r = 0.150; // R_S radius: free samples within it (in the goal's component) form S
    double delta_i = 0.050; // I_S radius, and the start and step of delta_M
    double delta_g = 0.0;   // G_S radius for the baselines; 0 means delta_r
    int k_vs = 10;          // samples from V_S (or the baseline's G_S sampler) per round
    int k_ms = 1;           // samples from M_S per round
    // false (default): k_VS and k_MS count draws. true: they count *free* samples, with at most
    // draws_per_free * k draws per round. The authors' code counts free samples for k_MS, and
    // for k_VS with the PCA sampler (draws with Gaussian / bridge). Measured on t-object (pca,
    // seeds 1-20): draws 19/20 solved, free samples 15/20 (M_S's free rate is low).
    bool count_free_vs = false;
    bool count_free_ms = false;
    std::size_t draws_per_free = 50;
    // Authors' code: each round also samples around points interpolated between pos(c_ini) and
    // pos(c_goal) (t = 0, 1/2, 1 for 3), radius delta_M; this is what connects the start.
    // 0 disables it (the paper's text does not describe it).
    int interpolated_samples = 3;
    // Kautham's PRM: with this probability a new node also tries a direct edge to the start and
    // to the goal (P(connect to Ini-Goal), 0.1 there); 0 disables.
    double connect_query_probability = 0.1;
    // Which new nodes make those attempts (bits of sample_source; default all). The authors'
    // code forces init and goal among the neighbours of PCA and init-goal-line samples only.
    unsigned connect_query_sources = 7;
    std::size_t max_samples = 40000; // MaxTrials: collision-checked samples
    double goal_bias = 0.2; // I_S centred at the goal with this probability, else at a random
                            // node of the goal's component (authors' code: 20% / 80%)
    delta_m_restart restart = delta_m_restart::query_distance;
    double resolution = 0.01; // motion-check step, in the edge metric's units
    // How an edge is cut into checked points (motion_validator.hpp): `resolution` (points at most
    // `resolution` apart) or Kautham's `power_of_two` (2^ceil(log2(d/step + 2)) points).
    motion_subdivision subdivision = motion_subdivision::resolution;
    std::uint64_t max_checks_per_motion = default_max_checks_per_motion;
    sample_counting budget = sample_counting::checks;
    // A found path is re-checked at resolution / verify_factor before it is returned; edges that
    // fail are removed and the search goes on (1 disables the extra check).
    double verify_factor = 10.0;
    edge_evaluation edges = edge_evaluation::eager;
    motion_checking motion_check = motion_checking::sampled;
    double lazy_screen = 4.0; // screened edges: the screen's step, in resolutions
    roadmap_parameters roadmap{};
    std::size_t max_dry_attempts = 10000; // consecutive attempts with no check: report a stall

    // Upper bounds on the counts that set the work per round; above them a value is a typo (or
    // a wrapped negative), not a request. Documented in docs/errors.md.
    static constexpr int max_k = 1'000'000;
    static constexpr std::size_t max_draws_per_free = 1'000'000;
    static constexpr int max_interpolated_samples = 1'000;

    void validate() const {
        // Every real parameter is finite (require_positive refuses NaN and Inf by name).
        detail::require_positive(delta_r, "delta_R");
        detail::require_positive(delta_i, "delta_I");
        if (std::isinf(delta_g)) throw error(errc::not_finite, "delta_G must be finite");
        if (!(delta_g >= 0.0))
            throw error(errc::non_positive_radius, "delta_G must be >= 0 (0: delta_R)");
        detail::require_positive(resolution, "motion resolution");
        detail::require_positive(verify_factor, "verify_factor");
        detail::require_positive(lazy_screen, "lazy_screen");
        if (!(lazy_screen >= 1.0)) throw error(errc::invalid_parameter, "lazy_screen must be >= 1");
        if (!std::isfinite(lazy_screen * resolution))
            throw error(errc::not_finite, "lazy_screen x resolution (the screen's step) must be "
                                          "finite");
        if (!(verify_factor >= 1.0))
            throw error(errc::invalid_parameter, "verify_factor must be >= 1");
        if (!std::isfinite(connect_query_probability) || !std::isfinite(goal_bias))
            throw error(errc::not_finite, "connect_query_probability and goal_bias must be finite");
        if (max_checks_per_motion == 0)
            throw error(errc::invalid_parameter, "max_checks_per_motion must be >= 1");
        if (k_vs < 0 || k_ms < 0 || (k_vs == 0 && k_ms == 0))
            throw error(errc::invalid_parameter, "k_VS and k_MS must be >= 0 and not both 0");
        detail::require_count_in(k_vs, 0, max_k, "k_VS");
        detail::require_count_in(k_ms, 0, max_k, "k_MS");
        if (!(connect_query_probability >= 0.0 && connect_query_probability <= 1.0))
            throw error(errc::invalid_parameter, "connect_query_probability must be in [0, 1]");
        if (connect_query_sources > 7)
            throw error(errc::invalid_parameter, "connect_query_sources must be in [0, 7]");
        detail::require_count_in(interpolated_samples, 0, max_interpolated_samples,
                                 "interpolated_samples");
        if ((count_free_vs || count_free_ms) && draws_per_free == 0)
            throw error(errc::invalid_parameter, "draws_per_free must be >= 1");
        detail::require_count_in(draws_per_free, std::size_t{0}, max_draws_per_free,
                                 "draws_per_free");
        if (max_samples == 0) throw error(errc::invalid_parameter, "max_samples must be >= 1");
        if (!(goal_bias >= 0.0 && goal_bias <= 1.0))
            throw error(errc::invalid_parameter, "goal_bias must be in [0, 1]");
        if (roadmap.neighbors == 0)
            throw error(errc::invalid_parameter, "k neighbours must be >= 1");
        if (!(roadmap.max_edge_length > 0.0))
            throw error(errc::non_positive_radius, "roadmap max_edge_length must be > 0 (or inf)");
        if (max_dry_attempts == 0)
            throw error(errc::invalid_parameter, "max_dry_attempts must be >= 1");
    }
};

} // namespace pcaprm
