#pragma once
// The region PRM's settings (region_prm_parameters, planner/parameters.hpp), each declared once
// in the registry of settings/registry.hpp: the entries every interface shares (the programs'
// --set and scene files through apps/settings.hpp, RegionPRM's OMPL parameters through
// ompl/region_prm_planner.hpp).
#include <array>
#include <string_view>
#include <tuple>

#include "../settings/registry.hpp"
#include "../validity/motion_validator.hpp"
#include "goal_sampling.hpp"
#include "parameters.hpp"

namespace pcaprm {

// The entries of region_prm_parameters, reached as `prm` of an options type, in the order
// docs/settings.md and --list-settings show them.
inline constexpr auto planner_settings = [] {
    using namespace settings_detail;
    using p = region_prm_parameters;
    constexpr auto max_k = static_cast<double>(p::max_k);
    return std::tuple{
        setting{{.key = "delta_r",
                 .range = positive(),
                 .unit = "m of wrist position (projected units)",
                 .doc = "R_S radius: free samples within it, in the goal's component, form S",
                 .flag = "--delta-r"},
                PCAPRM_SETTING_MEMBER(prm.delta_r)},
        setting{{.key = "delta_i",
                 .range = positive(),
                 .unit = "m of wrist position (projected units)",
                 .doc = "I_S radius, and the start and step of delta_M",
                 .flag = "--delta-i"},
                PCAPRM_SETTING_MEMBER(prm.delta_i)},
        setting{{.key = "k_vs",
                 .type = setting_type::integer,
                 .range = between(0, max_k),
                 .unit = "samples per round",
                 .doc = "samples from V_S (or the baseline's G_S) per round",
                 .flag = "--k-vs"},
                PCAPRM_SETTING_MEMBER(prm.k_vs)},
        setting{{.key = "k_ms",
                 .type = setting_type::integer,
                 .range = between(0, max_k),
                 .unit = "samples per round",
                 .doc = "samples from M_S per round",
                 .flag = "--k-ms"},
                PCAPRM_SETTING_MEMBER(prm.k_ms)},
        setting{{.key = "count_free_vs",
                 .type = setting_type::boolean,
                 .doc = "k_VS counts free samples (true) or draws (false)"},
                PCAPRM_SETTING_MEMBER(prm.count_free_vs)},
        setting{{.key = "count_free_ms",
                 .type = setting_type::boolean,
                 .doc = "k_MS counts free samples (true) or draws (false)"},
                PCAPRM_SETTING_MEMBER(prm.count_free_ms)},
        setting{{.key = "draws_per_free",
                 .type = setting_type::integer,
                 .range = between(1, static_cast<double>(p::max_draws_per_free)),
                 .unit = "draws",
                 .doc = "at most this many draws per free sample asked for (count_free_*)"},
                PCAPRM_SETTING_MEMBER(prm.draws_per_free)},
        setting{{.key = "neighbours",
                 .type = setting_type::integer,
                 .range = between(1, 100'000),
                 .unit = "nodes",
                 .doc = "nearest neighbours a new node tries to connect to",
                 .flag = "--neighbors",
                 .alias = "neighbors"},
                PCAPRM_SETTING_MEMBER(prm.roadmap.neighbors)},
        setting{{.key = "max_samples",
                 .type = setting_type::integer,
                 .range = between(1, 1e9),
                 .unit = "samples",
                 .doc = "MaxTrials: the sample budget (what it counts: budget)",
                 .flag = "--max-samples"},
                PCAPRM_SETTING_MEMBER(prm.max_samples)},
        setting{{.key = "budget",
                 .type = setting_type::named,
                 .names = sample_counting_names,
                 .doc = "what max_samples counts: collision checks by the samplers or sampler "
                        "attempts (the authors' count)"},
                PCAPRM_SETTING_MEMBER(prm.budget)},
        setting{{.key = "interpolated_samples",
                 .type = setting_type::integer,
                 .range = between(0, static_cast<double>(p::max_interpolated_samples)),
                 .unit = "samples per round",
                 .doc = "samples around points of the init-goal line per round (0: none)"},
                PCAPRM_SETTING_MEMBER(prm.interpolated_samples)},
        setting{{.key = "connect_query_probability",
                 .range = between(0, 1),
                 .doc = "probability that a new node also tries direct edges to init and goal"},
                PCAPRM_SETTING_MEMBER(prm.connect_query_probability)},
        setting{{.key = "connect_query_sources",
                 .type = setting_type::integer,
                 .range = between(0, 7),
                 .unit = "bits: line 1, V_S 2, M_S 4",
                 .doc = "which new nodes make those attempts (bits of sample_source)"},
                PCAPRM_SETTING_MEMBER(prm.connect_query_sources)},
        setting{{.key = "goal_bias",
                 .range = between(0, 1),
                 .doc = "probability that I_S is centred at the goal (else a node of its "
                        "component)"},
                PCAPRM_SETTING_MEMBER(prm.goal_bias)},
        setting{{.key = "restart",
                 .type = setting_type::named,
                 .names = delta_m_restart_names,
                 .doc = "delta_M restarts above dist(pos(c_ini), pos(c_goal)) (paper) or above "
                        "delta_R (authors' code)"},
                PCAPRM_SETTING_MEMBER(prm.restart)},
        setting{{.key = "resolution",
                 .range = positive(),
                 .unit = "edge metric units (control units; rad with metric joint_radians)",
                 .doc = "motion check step",
                 .flag = "--resolution"},
                PCAPRM_SETTING_MEMBER(prm.resolution)},
        setting{{.key = "subdivision",
                 .type = setting_type::named,
                 .names = motion_subdivision_names,
                 .doc = "edge points: at most resolution apart, or Kautham's "
                        "2^ceil(log2(d/resolution + 2))"},
                PCAPRM_SETTING_MEMBER(prm.subdivision)},
        setting{{.key = "verify_factor",
                 .range = at_least(1),
                 .doc = "a found path is re-checked at resolution / verify_factor (1: not)"},
                PCAPRM_SETTING_MEMBER(prm.verify_factor)},
        setting{{.key = "edges",
                 .type = setting_type::named,
                 .names = edge_evaluation_names,
                 .doc = "when an edge is motion-checked: when made (eager, the paper's PRM), "
                        "screened at lazy_screen x resolution then finished on a candidate path, "
                        "or only on a candidate path (lazy)"},
                PCAPRM_SETTING_MEMBER(prm.edges)},
        setting{{.key = "motion_check",
                 .type = setting_type::named,
                 .names = motion_checking_names,
                 .doc = "how a found path's edges are proved free before it is returned: "
                        "re-checked at resolution / verify_factor (sampled) or certified by "
                        "clearance and displacement bounds (collision/certified_motion.hpp)"},
                PCAPRM_SETTING_MEMBER(prm.motion_check)},
        setting{{.key = "lazy_screen",
                 .range = at_least(1),
                 .unit = "resolutions",
                 .doc = "screened edges: the step of the check when an edge is made"},
                PCAPRM_SETTING_MEMBER(prm.lazy_screen)}};
}();

// The entries of the strategies in the V_S slot (apps/plan.hpp's strategy_options), reached as
// members of an options type: the PCA box of pca_sampling and the baselines' region and bridge
// points. The baselines' sigmas are per robot (its package's settings: the TX90 + SAH's arm and
// hand sigmas, a URDF robot's one sigma for every joint).
inline constexpr auto strategy_settings = [] {
    using namespace settings_detail;
    return std::tuple{
        setting{{.key = "half_width_sigmas",
                 .range = positive(),
                 .unit = "standard deviations",
                 .doc = "PCA box V_S half-width",
                 .flag = "--half-width-sigmas"},
                PCAPRM_SETTING_MEMBER(half_width_sigmas)},
        setting{{.key = "min_half_width",
                 .range = positive(),
                 .unit = "configuration units",
                 .doc = "smallest half-width of V_S along any axis"},
                PCAPRM_SETTING_MEMBER(min_half_width)},
        setting{{.key = "pca_window",
                 .type = setting_type::integer,
                 .range = between(0, 1e6),
                 .unit = "samples",
                 .doc = "S forgets: effective size of an exponentially weighted S (0: the "
                        "paper's S)",
                 .refused = 1,
                 .expect = "0 (no forgetting) or an integer in [2, 1000000]"},
                PCAPRM_SETTING_MEMBER(pca_window)},
        setting{{.key = "baseline",
                 .type = setting_type::named,
                 .names = baseline_region_names,
                 .doc = "G_S of the Gaussian and bridge samplers: eq. 7, the authors' code, or a "
                        "fixed ball around the goal",
                 .flag = "--baseline"},
                PCAPRM_SETTING_MEMBER(baseline)},
        setting{{.key = "bridge_points",
                 .type = setting_type::integer,
                 .range = between(1, 1000),
                 .unit = "points",
                 .doc = "bridge test: points checked between the two colliding ends (1: Hsu's "
                        "midpoint)"},
                PCAPRM_SETTING_MEMBER(bridge_points)}};
}();

// The options of a bare region PRM (RegionPRM's, ompl/region_prm_planner.hpp): the prm.* entries
// apply to it.
struct region_prm_options {
    region_prm_parameters prm;
};

} // namespace pcaprm
