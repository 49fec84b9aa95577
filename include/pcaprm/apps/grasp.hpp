#pragma once
// The hand-arm grasp planner as an application of the library (the tx90_sah_grasp demo, the
// benchmarks and the tests): the TX90 + SAH model, its hand-arm regions (robots/), the FCL scene
// of a task (apps/tx90_sah_checker.hpp) and region_prm, put together with named options.
//
//   plan_grasp(task, sampler_kind::pca, rng, grasp_options_for(task))   // FCL checker inside
//   plan_grasp(my_checker, task, kind, rng, options)                      // any checker
//   verify_path(task, self_collision::full, path, strict_verification_resolution)
#include <Eigen/Core>
#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string_view>
#include <utility>
#include <vector>

#include "pcaprm/apps/packages/tx90_sah/settings.hpp"
#include "pcaprm/apps/plan.hpp"
#include "pcaprm/apps/tx90_sah_checker.hpp"
#include "pcaprm/neighbors/nanoflann_index.hpp"
#include "pcaprm/planner/goal_sampling.hpp"
#include "pcaprm/planner/parameters.hpp"
#include "pcaprm/planner/path_tools.hpp"
#include "pcaprm/planner/region_prm.hpp"
#include "pcaprm/planner/result.hpp"
#include "pcaprm/random.hpp"
#include "pcaprm/region/pca_box.hpp"
#include "pcaprm/robots/tx90_sah/model.hpp"
#include "pcaprm/robots/tx90_sah/regions.hpp"
#include "pcaprm/space/box_space.hpp"
#include "pcaprm/tasks/task.hpp"
#include "pcaprm/validity/motion_validator.hpp"
#include "pcaprm/validity/state_validity_checker.hpp"

namespace pcaprm::apps {

using robots::self_collision;
using robots::tx90_sah;
using configuration = tx90_sah::configuration;
inline constexpr int dimension = tx90_sah::dimension;

[[nodiscard]] constexpr const char* to_string(self_collision l) noexcept {
    return name_of(l).data();
}

[[nodiscard]] inline std::optional<self_collision> self_collision_from_name(std::string_view n) {
    return enum_from_name<self_collision>(n);
}

// The edge metric (edge_metric, setting metric): apps/packages/tx90_sah/settings.hpp.

// Joint-space distance of two configurations [rad].
[[nodiscard]] inline double joint_distance(const configuration& a,
                                           const configuration& b) noexcept {
    const double arm = (tx90_sah::arm_joints(a) - tx90_sah::arm_joints(b)).squaredNorm();
    const double hand = (tx90_sah::hand_joints(a) - tx90_sah::hand_joints(b)).squaredNorm();
    return std::sqrt(arm + hand);
}

struct tx90_sah_edge_metric {
    edge_metric kind = edge_metric::controls;
    template <class Space>
    [[nodiscard]] double operator()(const Space& s, const configuration& a,
                                    const configuration& b) const {
        return kind == edge_metric::controls ? s.distance(a, b) : joint_distance(a, b);
    }
};

// The strict re-check every reported path gets, whatever the profile: every waypoint and every
// segment at 0.0005 control units, full self-collision, on a fresh checker.
inline constexpr double strict_verification_resolution = 0.0005;

struct grasp_options {
    region_prm_parameters prm = default_prm();
    double half_width_sigmas = 3.0; // PCA box half-width (authors' code: 3)
    double min_half_width = 1e-3;
    std::size_t pca_window = 0; // forgetting S (incremental_covariance); 0: the paper's S
    // Self-collision level. Default `full` (every pair of tx90_sah_self_pairs), as the authors'
    // Kautham planner does (Robot::collisionCheck calls autocollision() on every check).
    // Measured on t-object, PCA sampler, seeds 1..30, 40,000 samples: full 29/30 solved,
    // arm_only 19/30, none 19/30 (every path re-verified at resolution / 10).
    self_collision level = self_collision::full;
    // The planner checker's pair tests (collision/fcl_checker.hpp): the analytic ones agree with
    // FCL's but within FCL's own ~1e-6 m tolerance (test_narrow_phase, docs/benchmarks.md) and are
    // cheaper; verify_path keeps FCL's, whatever this says.
    collision::narrow_phase narrow = collision::narrow_phase::analytic;
    robots::hand_arm_region_options regions{};
    edge_metric metric = edge_metric::controls;
    // How a returned path is checked before it is called verified (setting verification).
    path_check verification = path_check::certified;
    baseline_region baseline = baseline_region::component_ball; // eq. 7
    configuration gaussian_sigma = robots::default_baseline_sigma();
    configuration bridge_sigma = robots::default_baseline_sigma();
    int bridge_points = 1;

    // The paper's Table 1 values, motion resolution 0.005 control units.
    [[nodiscard]] static region_prm_parameters default_prm() {
        region_prm_parameters p;
        p.resolution = 0.005;
        return p;
    }
};

// The paper's parameters of a task (Table 1) as grasp_options.
[[nodiscard]] inline grasp_options grasp_options_for(const tasks::task& t) {
    grasp_options o;
    o.prm.delta_r = t.paper.delta_r;
    o.prm.delta_i = t.paper.delta_i;
    o.prm.k_vs = t.paper.k_vs;
    o.prm.k_ms = t.paper.k_ms;
    o.prm.max_samples = static_cast<std::size_t>(t.paper.max_samples);
    o.prm.roadmap.neighbors = static_cast<std::size_t>(t.paper.neighbours);
    o.half_width_sigmas = t.paper.lambda_sigma;
    return o;
}

// The hand self-collision checker the lifts' redraws use (o.regions.self_collision_redraws > 0),
// shared by the copies of one query's lifts; empty without redraws.
using hand_self_checker = apps::tx90_sah_checker;

[[nodiscard]] inline std::shared_ptr<hand_self_checker>
make_hand_self_checker(const robots::tx90_sah& model, const grasp_options& o) {
    if (o.regions.self_collision_redraws <= 0) return {};
    return std::make_shared<hand_self_checker>(apps::make_tx90_sah_hand_self_checker(model));
}

using grasp_regions = robots::hand_arm_regions<hand_self_checker>;

// The regions of the task's query under o.
[[nodiscard]] inline grasp_regions make_grasp_regions(const tasks::task& t,
                                                      const grasp_options& o) {
    const auto model = apps::make_tx90_sah(t);
    return robots::make_hand_arm_regions(model, t.goal, o.regions,
                                         make_hand_self_checker(model, o));
}

// What a query leaves besides its result, for a viewer (apps/view_file.hpp).
using grasp_trace = plan_trace<dimension>;

// Plans the task's query with the given sampler in the V_S slot, checking with `checker` (any
// checker of the task's scene: the FCL one of make_tx90_sah_checker, or a wrapper around it that
// times or counts) and drawing from rng only. With `trace`, also records the roadmap and V_S.
template <class Checker, random_engine Rng>
requires state_validity_checker<Checker, configuration>
[[nodiscard]] plan_result<configuration> plan_grasp(Checker& checker, const tasks::task& t,
                                                    sampler_kind kind, Rng& rng,
                                                    const grasp_options& o,
                                                    grasp_trace* trace = nullptr) {
    const auto space = box_space<dimension>::unit_cube();
    const auto regions = make_grasp_regions(t, o);
    strategy_options<dimension> s{o.half_width_sigmas, o.min_half_width, o.pca_window,   o.baseline,
                                  o.gaussian_sigma,    o.bridge_sigma,   o.bridge_points};
    return plan_query(space, checker, regions, t.init, t.goal, kind, rng, o.prm, s,
                      tx90_sah_edge_metric{o.metric}, trace);
}

// Plans the task's query on a fresh checker of the task (self-collision o.level, narrow phase
// o.narrow).
template <random_engine Rng>
[[nodiscard]] plan_result<configuration> plan_grasp(const tasks::task& t, sampler_kind kind,
                                                    Rng& rng, const grasp_options& o) {
    auto checker = apps::make_tx90_sah_checker(t, o.level, o.narrow);
    return plan_grasp(checker, t, kind, rng, o);
}

// Same, with a std::mt19937_64 seeded with `seed`.
[[nodiscard]] inline plan_result<configuration>
plan_grasp(const tasks::task& t, sampler_kind kind, std::uint64_t seed, const grasp_options& o) {
    std::mt19937_64 rng(seed);
    return plan_grasp(t, kind, rng, o);
}

// Re-checks a path on a fresh checker of the task: every waypoint, and every segment at
// `resolution` (control units).
[[nodiscard]] inline path_verification verify_path(const tasks::task& t, self_collision level,
                                                   const std::vector<configuration>& path,
                                                   double resolution) {
    const auto space = box_space<dimension>::unit_cube();
    auto checker = make_tx90_sah_checker(t, level);
    return pcaprm::verify_path(space, checker, path, resolution);
}

// A path checked on a fresh checker of the task (FCL's exact tests, self-collision `level`):
// certified (every waypoint, every segment proved free) or sampled at
// strict_verification_resolution.
[[nodiscard]] inline path_verification check_path(const tasks::task& t, self_collision level,
                                                  const std::vector<configuration>& path,
                                                  path_check mode = path_check::certified) {
    return collision::check_path(box_space<dimension>::unit_cube(), make_tx90_sah_checker(t, level),
                                 path, mode, strict_verification_resolution);
}

// Random shortcutting of a path on a fresh checker of the task (pcaprm::shortcut_path).
template <random_engine Rng>
std::size_t shortcut(std::vector<configuration>& path, const tasks::task& t, self_collision level,
                     double resolution, std::size_t tries, Rng& rng) {
    const auto space = box_space<dimension>::unit_cube();
    auto checker = make_tx90_sah_checker(t, level);
    return pcaprm::shortcut_path(space, checker, path, resolution, tries, rng);
}

// Path length in control space.
[[nodiscard]] inline double path_length(const std::vector<configuration>& path) noexcept {
    double l = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        l += (path[i + 1] - path[i]).norm();
    return l;
}

} // namespace pcaprm::apps

// With PCAPRM_SEPARATE_COMPILATION, the planner instances of the project's programs are
// compiled once elsewhere (apps/impl/instances.hpp).
#ifdef PCAPRM_SEPARATE_COMPILATION
#include "pcaprm/apps/impl/instances.hpp"
#include "pcaprm/validity/timed_checker.hpp"
PCAPRM_GRASP_PROGRAM_INSTANCES(extern template)
#endif
