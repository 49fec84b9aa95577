#pragma once
// One query of the region PRM for any robot: a configuration space, a checker, a region family
// (the robot's pos(c) and lifts) and the strategy in the V_S slot, picked by name at run time.
// The flagship (apps/grasp.hpp) and URDF robots (apps/robot_planning.hpp) both plan through it.
//
//   strategy_options<Dim> s{...};                              // PCA box, baselines' sigmas
//   plan_query(space, checker, regions, init, goal, sampler_kind::pca, rng, prm, s, metric, &trace)
//
// No collision library and no file format here: the checker is the caller's.
#include <Eigen/Core>
#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "pcaprm/error.hpp"
#include "pcaprm/neighbors/nanoflann_index.hpp"
#include "pcaprm/planner/goal_sampling.hpp"
#include "pcaprm/planner/parameters.hpp"
#include "pcaprm/planner/region_prm.hpp"
#include "pcaprm/planner/result.hpp"
#include "pcaprm/random.hpp"
#include "pcaprm/region/pca_box.hpp"
#include "pcaprm/settings/enum_names.hpp"
#include "pcaprm/validity/state_validity_checker.hpp"

namespace pcaprm::apps {

// The strategies in the V_S slot, one list: X(enumerator, name, ...) for each, in order. The
// enum, its names (to_string, sampler_kind_from_name, the programs' --sampler choices), the
// switch of plan_query and the planner instances (apps/impl/instances.hpp) are all made from it;
// a fifth strategy is one line here and one strategy_of specialisation below. growth_region: M_S
// only (growth_region_sampling; "uniform" is its old name, still accepted by
// sampler_kind_from_name). Extra arguments are passed on to X.
#define PCAPRM_STRATEGIES(X, ...)                                                                  \
    X(pca, "pca", __VA_ARGS__)                                                                     \
    X(gaussian, "gaussian", __VA_ARGS__)                                                           \
    X(bridge, "bridge", __VA_ARGS__)                                                               \
    X(growth_region, "growth-region", __VA_ARGS__)

#define PCAPRM_STRATEGY_ENUMERATOR(e, name, ...) e,
#define PCAPRM_STRATEGY_NAME(e, name, ...) name,
enum class sampler_kind { PCAPRM_STRATEGIES(PCAPRM_STRATEGY_ENUMERATOR) };

inline constexpr std::string_view sampler_kind_names[] = {PCAPRM_STRATEGIES(PCAPRM_STRATEGY_NAME)};
#undef PCAPRM_STRATEGY_ENUMERATOR
#undef PCAPRM_STRATEGY_NAME

[[nodiscard]] constexpr std::span<const std::string_view> enum_names(sampler_kind) noexcept {
    return sampler_kind_names;
}

[[nodiscard]] constexpr const char* to_string(sampler_kind k) noexcept {
    return name_of(k).data();
}

[[nodiscard]] inline std::optional<sampler_kind> sampler_kind_from_name(std::string_view n) {
    if (n == "uniform") return sampler_kind::growth_region;
    return enum_from_name<sampler_kind>(n);
}

// What the strategies in the V_S slot are made with.
template <int Dim>
struct strategy_options {
    using vector = Eigen::Matrix<double, Dim, 1>;
    double half_width_sigmas = 3.0; // PCA box half-width (authors' code: 3)
    double min_half_width = 1e-3;
    std::size_t pca_window = 0; // forgetting S (incremental_covariance); 0: the paper's S
    baseline_region baseline = baseline_region::component_ball; // eq. 7
    vector gaussian_sigma;                                      // per coordinate
    vector bridge_sigma;
    int bridge_points = 1;
};

// The strategy of each sampler_kind, as made from strategy_options (plan_query's switch and the
// instances read it).
template <sampler_kind K, int Dim>
struct strategy_of;
template <int Dim>
struct strategy_of<sampler_kind::pca, Dim> {
    using type = pca_sampling<Dim>;
    [[nodiscard]] static type make(const strategy_options<Dim>& s) {
        return type{pca_box_options{s.half_width_sigmas, s.min_half_width}, 0, s.pca_window};
    }
};
template <int Dim>
struct strategy_of<sampler_kind::gaussian, Dim> {
    using type = gaussian_sampling<Dim>;
    [[nodiscard]] static type make(const strategy_options<Dim>& s) {
        return type{s.gaussian_sigma, s.baseline};
    }
};
template <int Dim>
struct strategy_of<sampler_kind::bridge, Dim> {
    using type = bridge_sampling<Dim>;
    [[nodiscard]] static type make(const strategy_options<Dim>& s) {
        return type{s.bridge_sigma, s.bridge_points, s.baseline};
    }
};
template <int Dim>
struct strategy_of<sampler_kind::growth_region, Dim> {
    using type = growth_region_sampling;
    [[nodiscard]] static type make(const strategy_options<Dim>&) { return type{}; }
};

// What a query leaves besides its result, for a viewer (apps/view_file.hpp): the final roadmap
// and, with the PCA sampler, the final V_S. Recording it draws nothing: the run is the same.
template <int Dim>
struct plan_trace {
    using configuration = Eigen::Matrix<double, Dim, 1>;
    std::vector<configuration> nodes; // vertex order: 0 the start, 1 the goal
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    std::vector<std::size_t> goal_component;   // vertices connected to the goal
    std::optional<pca_box<Dim>> final_pca_box; // V_S of the final S (pca, |S| ready)
    std::size_t pca_set_size = 0;              // |S|
};

namespace plan_detail {
template <class Roadmap, class Trace>
void record_roadmap(const Roadmap& g, Trace& trace) {
    const std::size_t n = g.num_vertices();
    trace.nodes.clear();
    trace.nodes.reserve(n);
    for (std::size_t v = 0; v < n; ++v)
        trace.nodes.push_back(g[v]);
    trace.edges.clear();
    for (auto [e, end] = boost::edges(g.graph()); e != end; ++e)
        trace.edges.emplace_back(boost::source(*e, g.graph()), boost::target(*e, g.graph()));
    trace.goal_component.clear();
    if (n >= 2) {
        const auto& members = g.component_members(1);
        trace.goal_component.assign(members.begin(), members.end());
        std::sort(trace.goal_component.begin(), trace.goal_component.end());
    }
}
} // namespace plan_detail

namespace plan_detail {
// One query with one strategy in the V_S slot: what plan_query runs for each sampler_kind. A
// class with its function defined out of line, so that one explicit instantiation declaration
// (`extern template struct strategy_run<...>;`) keeps a translation unit from instantiating the
// planner: apps/impl/instances.hpp lists the programs' instances, compiled once (CMake option
// PCAPRM_SEPARATE_COMPILATION).
template <class Space, class Checker, class Regions, class Strategy, class Metric, class Rng,
          class Stop>
struct strategy_run {
    using configuration = typename Space::configuration;
    [[nodiscard]] static plan_result<configuration>
    run(const Space& space, Checker& checker, const Regions& regions, const configuration& init,
        const configuration& goal, Strategy strategy, Rng& rng, const region_prm_parameters& prm,
        const Metric& metric, plan_trace<Space::dimension>* trace, Stop stop);
};

template <class Space, class Checker, class Regions, class Strategy, class Metric, class Rng,
          class Stop>
plan_result<typename Space::configuration>
strategy_run<Space, Checker, Regions, Strategy, Metric, Rng, Stop>::run(
    const Space& space, Checker& checker, const Regions& regions, const configuration& init,
    const configuration& goal, Strategy strategy, Rng& rng, const region_prm_parameters& prm,
    const Metric& metric, plan_trace<Space::dimension>* trace, Stop stop) {
    region_prm<Space, Checker, Regions, Strategy, nanoflann_index<configuration>, Metric> planner(
        space, checker, regions, std::move(strategy), prm, metric);
    if (!trace) return planner.solve(init, goal, rng, stop);
    auto r =
        planner.solve(init, goal, rng, stop, [trace](const auto& g) { record_roadmap(g, *trace); });
    trace->final_pca_box.reset();
    trace->pca_set_size = 0;
    if constexpr (requires { planner.strategy().sampler(); }) {
        trace->pca_set_size = planner.strategy().set_size();
        if (trace->pca_set_size > 0 && planner.strategy().sampler().ready()) {
            auto sampler = planner.strategy().sampler(); // box() recomputes lazily: a copy
            trace->final_pca_box = sampler.box();
        }
    }
    return r;
}
} // namespace plan_detail

// Plans init -> goal with the strategy `kind` in the V_S slot, drawing from rng only. With
// `trace`, also records the roadmap and V_S; `stop` (a callable () -> bool, e.g. a deadline, see
// deadline_stop) is polled before every draw and ends the query with status `stopped`.
template <class Space, class Checker, class Regions, class Metric, random_engine Rng,
          class Stop = never_stop>
requires state_validity_checker<Checker, typename Space::configuration>
[[nodiscard]] plan_result<typename Space::configuration>
plan_query(const Space& space, Checker& checker, const Regions& regions,
           const typename Space::configuration& init, const typename Space::configuration& goal,
           sampler_kind kind, Rng& rng, const region_prm_parameters& prm,
           const strategy_options<Space::dimension>& s, const Metric& metric,
           plan_trace<Space::dimension>* trace = nullptr, Stop stop = {}) {
    constexpr int Dim = Space::dimension;
    const auto run = [&](auto strategy) {
        return plan_detail::strategy_run<Space, Checker, Regions, decltype(strategy), Metric, Rng,
                                         Stop>::run(space, checker, regions, init, goal,
                                                    std::move(strategy), rng, prm, metric, trace,
                                                    stop);
    };
    switch (kind) {
#define PCAPRM_STRATEGY_CASE(e, name, ...)                                                         \
    case sampler_kind::e:                                                                          \
        return run(strategy_of<sampler_kind::e, Dim>::make(s));
        PCAPRM_STRATEGIES(PCAPRM_STRATEGY_CASE)
#undef PCAPRM_STRATEGY_CASE
    }
    throw error(errc::invalid_parameter,
                "plan_query: unknown sampler_kind " + std::to_string(static_cast<int>(kind)));
}

} // namespace pcaprm::apps
