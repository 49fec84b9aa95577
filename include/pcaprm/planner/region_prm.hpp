#pragma once
// The region-based PRM of the paper: Algorithm 2 (PCA-based PRM) and Algorithm 3
// (Sample-and-Solve), generic over the space, the checker, the regions (through pos(c)) and the
// strategy that fills the V_S slot (pca_sampling, or a baseline: gaussian_sampling,
// bridge_sampling, growth_region_sampling).
//
//   Algorithm 2                                  Algorithm 3: sample_and_solve(c)
//   add c_ini, c_goal; S = {c_goal}; dM = dI      PRM-ADD(c)
//   while samples < MaxTrials:                    if pos(c) in R_S and c in CONN-COMP(c_goal):
//     [authors' code: 3 samples around the          S = S + {c}   (V_S is recomputed from S)
//      init-goal line, radius dM]                 PRM-SOLVE(c_ini, c_goal)
//     k_VS free samples from V_S (or G_S): sample_and_solve(c)
//     k_MS free samples from M_S(dM) around a random node of the goal's component
//     dM += dI; restart dM = dI when dM > dist(pos(c_ini), pos(c_goal))
//
// MaxTrials counts collision-checked samples. No virtual calls: every component is a template
// parameter, so a sampler composition is a compile-time expression.
#include <chrono>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "../error.hpp"
#include "../neighbors/nanoflann_index.hpp"
#include "../random.hpp"
#include "../roadmap/roadmap.hpp"
#include "../sampling/uniform_sampler.hpp"
#include "../validity/motion_validator.hpp"
#include "goal_sampling.hpp"
#include "parameters.hpp"
#include "region_family.hpp"
#include "result.hpp"

namespace pcaprm {

// The default stop condition of a query: none (the sample budget ends it).
struct never_stop {
    [[nodiscard]] constexpr bool operator()() const noexcept { return false; }
};

// A wall-clock budget: stops the query once steady_clock reaches `deadline` (one clock read per
// draw). Default-constructed it never stops.
struct deadline_stop {
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    [[nodiscard]] static deadline_stop after(double seconds) {
        if (!(seconds < 1e9)) return {}; // ~30 years (and NaN): never; no duration overflow
        return {std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(seconds))};
    }
    [[nodiscard]] bool operator()() const noexcept {
        return std::chrono::steady_clock::now() >= deadline;
    }
};

// The default roadmap visitor of a query: nothing.
struct ignore_roadmap {
    template <class Roadmap>
    constexpr void operator()(const Roadmap&) const noexcept {}
};

// The search state of one region_prm query, and what a strategy sees of it (the
// search_context concept in goal_sampling.hpp): the space, the counted checker, the parameters,
// the roadmap, the goal, and the regions I_S, M_S, G_S of this search. It does not depend on the
// strategy, so region_prm can check its Strategy against it at the class. Algorithms 2 and 3
// are its run() and sample_and_solve().
template <configuration_space Space, class Checker, class Regions,
          class Index = nanoflann_index<configuration_t<Space>>, class EdgeMetric = space_distance>
class region_prm_context {
public:
    using configuration = configuration_t<Space>;
    using result_type = plan_result<configuration>;
    using vertex = typename roadmap<Space, Index>::vertex;

    region_prm_context(const Space& space, Checker& checker, const Regions& regions,
                       const region_prm_parameters& params, const EdgeMetric& metric)
        : space_(&space), checker_(&checker), regions_(&regions), params_(&params),
          counted_(checker, samples_),
          motion_(space, checker, params.resolution, params.subdivision, metric,
                  params.max_checks_per_motion),
          fine_(space, checker, params.resolution / params.verify_factor,
                motion_subdivision::resolution, metric, params.max_checks_per_motion),
          screen_(space, checker, params.resolution * params.lazy_screen, params.subdivision,
                  metric, params.max_checks_per_motion),
          roadmap_(space, params.roadmap), delta_m_(params.delta_i) {}
    region_prm_context(const region_prm_context&) = delete; // the roadmap is not copyable
    region_prm_context& operator=(const region_prm_context&) = delete;

    [[nodiscard]] const Space& space() const noexcept { return *space_; }
    [[nodiscard]] counted_checker<Checker>& checker() noexcept { return counted_; }
    [[nodiscard]] const region_prm_parameters& parameters() const noexcept { return *params_; }
    [[nodiscard]] roadmap<Space, Index>& graph() noexcept { return roadmap_; }
    [[nodiscard]] const configuration& goal() const noexcept { return roadmap_[goal_]; }
    [[nodiscard]] vertex goal_vertex() const noexcept { return goal_; }
    [[nodiscard]] vertex init_vertex() const noexcept { return init_; }

    // I_S: radius delta_I around the goal (goal_bias) or a random node of its component.
    template <random_engine Rng>
    [[nodiscard]] auto initial_region(Rng& rng) {
        const configuration& c =
            uniform01(rng) < parameters().goal_bias ? goal() : random_goal_node(rng);
        return regions_->initial_region(c, parameters().delta_i);
    }
    // M_S: radius delta_M around a random node of the goal's component.
    template <random_engine Rng>
    [[nodiscard]] auto growth_region(Rng& rng) {
        return regions_->growth_region(random_goal_node(rng), delta_m_);
    }
    // G_S(delta_I) of eq. 7: radius delta_I around c_cg, a random node of ConnComp(c_goal)
    // (the goal is one of them), sampled as M_S is (the hand over its whole range).
    template <random_engine Rng>
    [[nodiscard]] auto component_region(Rng& rng) {
        return regions_->growth_region(random_goal_node(rng), parameters().delta_i);
    }
    // The authors' code (prmPCAhandarmplanner.cpp, 2013) for G_S: centre the goal with
    // probability goal_bias, else a random node of its component; radius delta_I times a
    // uniform draw in (0, 1]; lifted like M_S.
    template <random_engine Rng>
    [[nodiscard]] auto authors_component_region(Rng& rng) {
        const configuration& c =
            uniform01(rng) < parameters().goal_bias ? goal() : random_goal_node(rng);
        const double u = 1.0 - uniform01(rng); // (0, 1]: a ball needs a positive radius
        return regions_->growth_region(c, parameters().delta_i * u);
    }
    // Not the paper's G_S: a fixed ball of radius delta_G (default delta_R) around the goal,
    // lifted like I_S (hand near the goal's posture).
    [[nodiscard]] auto goal_region() const {
        const double r = parameters().delta_g > 0.0 ? parameters().delta_g : parameters().delta_r;
        return regions_->goal_region(roadmap_[goal_], r);
    }

    template <random_engine Rng>
    [[nodiscard]] const configuration& random_goal_node(Rng& rng) {
        const auto& members = roadmap_.component_members(goal_);
        const auto i = std::uniform_int_distribution<std::size_t>(0, members.size() - 1)(rng);
        return roadmap_[members[i]];
    }

    // Algorithm 2 with `strategy` in the V_S slot; `stop()` is polled before every draw.
    template <class Strategy, random_engine Rng, class Stop = never_stop>
    result_type run(Strategy& strategy, const configuration& init, const configuration& goal,
                    Rng& rng, Stop&& stop = {}) {
        result_type r;
        if (parameters().motion_check == motion_checking::certified) {
            if constexpr (!motion_certifying<Checker, configuration>)
                throw error(errc::invalid_parameter,
                            "motion_check certified: this checker cannot certify motions (it needs "
                            "motion_certified(a, b), e.g. collision::fcl_checker of a robot with a "
                            "kinematic tree)");
            if constexpr (requires { checker_->certification_counts(); })
                certification_before_ = checker_->certification_counts();
        }
        std::size_t end_checks = 0;
        counted_checker<Checker> ends(*checker_, end_checks);
        if (!ends.is_valid(init))
            return finish(strategy, r, plan_status::invalid_start,
                          "start configuration is in collision", end_checks);
        if (!ends.is_valid(goal))
            return finish(strategy, r, plan_status::invalid_goal,
                          "goal configuration is in collision", end_checks);

        init_ = roadmap_.add_vertex(init);
        goal_ = add(goal);
        const auto& prm = parameters();
        goal_pos_ = regions_->pos(goal);
        delta_m_max_ = prm.restart == delta_m_restart::query_distance
                           ? (regions_->pos(init) - goal_pos_).norm()
                           : prm.delta_r;
        if (delta_m_max_ < prm.delta_i) delta_m_max_ = prm.delta_i;
        strategy.reset(*this);
        strategy.observe(*this, goal, true);
        if (try_solve(r)) return finish(strategy, r, plan_status::solved, "", end_checks);

        std::size_t dry = 0;
        // Returns true when the search must stop (solved, budget, stall).
        // An attempt that checked anything is one sample in the authors' count.
        auto attempt = [&](sample_source from, auto&& draw) {
            const std::size_t before = samples_;
            auto q = draw();
            if (samples_ != before) ++attempts_;
            if (q && sample_and_solve(strategy, *q, from, r, rng)) return true;
            dry = samples_ == before ? dry + 1 : 0;
            return budget_used() >= prm.max_samples || dry >= prm.max_dry_attempts;
        };
        bool stopped = false;
        const auto stop_now = [&] {
            if (solved_ || budget_used() >= prm.max_samples || dry >= prm.max_dry_attempts)
                return true;
            stopped = stopped || static_cast<bool>(stop());
            return stopped;
        };
        // k samples from draw: k free ones (at most draws_per_free * k attempts) or k draws.
        const auto fill = [&](int k, bool count_free, sample_source from, auto&& draw) {
            if (!count_free) {
                for (int i = 0; i < k && !stop_now(); ++i)
                    if (attempt(from, draw)) return true;
                return stop_now();
            }
            const std::size_t cap = static_cast<std::size_t>(k) * prm.draws_per_free;
            int got = 0;
            for (std::size_t a = 0; got < k && a < cap && !stop_now(); ++a) {
                const std::size_t before = free_;
                if (attempt(from, draw)) return true;
                got += free_ > before;
            }
            return stop_now();
        };
        const int n_interp = prm.interpolated_samples;
        while (!stop_now()) {
            // Around the init-goal line (authors' code), then V_S (or G_S), then M_S.
            for (int i = 0; i < n_interp && !stop_now(); ++i) {
                const double t = n_interp == 1 ? 0.5 : double(i) / double(n_interp - 1);
                const configuration centre = space().interpolate(init, goal, t);
                attempt(sample_source::line, [&] {
                    return uniform_sampler{}.sample(regions_->initial_region(centre, delta_m_),
                                                    space(), counted_, rng);
                });
            }
            if (stop_now()) break;
            if (fill(prm.k_vs, prm.count_free_vs, sample_source::vs,
                     [&] { return strategy.sample(*this, rng); }))
                break;
            if (fill(prm.k_ms, prm.count_free_ms, sample_source::ms, [&] {
                    return uniform_sampler{}.sample(growth_region(rng), space(), counted_, rng);
                }))
                break;
            // delta_M schedule: start at delta_I, grow by delta_I each round, restart above
            // the limit (query distance, or delta_R for the authors' variant).
            delta_m_ += prm.delta_i;
            if (delta_m_ > delta_m_max_) delta_m_ = prm.delta_i;
        }
        if (solved_) return finish(strategy, r, plan_status::solved, "", end_checks);
        if (stopped)
            return finish(strategy, r, plan_status::stopped,
                          "stopped by the caller after " + std::to_string(budget_used()) +
                              (prm.budget == sample_counting::attempts
                                   ? " sampler attempts"
                                   : " collision-checked samples"),
                          end_checks);
        if (dry >= prm.max_dry_attempts)
            return finish(strategy, r, plan_status::sampling_stalled,
                          std::to_string(dry) + " consecutive draws produced nothing to check "
                                                "(regions outside the bounds, or lifts failing)",
                          end_checks);
        return finish(strategy, r, plan_status::budget_exhausted,
                      "no path within " + std::to_string(prm.max_samples) +
                          (prm.budget == sample_counting::attempts ? " sampler attempts"
                                                                   : " collision-checked samples"),
                      end_checks);
    }

private:
    [[nodiscard]] std::size_t budget_used() const noexcept {
        return parameters().budget == sample_counting::attempts ? attempts_ : samples_;
    }
    // Algorithm 3.
    template <class Strategy, random_engine Rng>
    bool sample_and_solve(Strategy& strategy, const configuration& q, sample_source from,
                          result_type& r, Rng& rng) {
        ++free_;
        const vertex v = add(q);
        if ((parameters().connect_query_sources & static_cast<unsigned>(from)) != 0 &&
            parameters().connect_query_probability > 0.0 &&
            uniform01(rng) < parameters().connect_query_probability) {
            connect(init_, v);
            connect(goal_, v);
        }
        const bool in_rs = (regions_->pos(q) - goal_pos_).norm() <= parameters().delta_r;
        strategy.observe(*this, q, in_rs && roadmap_.same_component(v, goal_));
        return try_solve(r);
    }
    [[nodiscard]] bool lazy() const noexcept {
        return parameters().edges != edge_evaluation::eager;
    }
    // PRM-ADD and the direct start / goal attempts, with the edges of parameters().edges.
    vertex add(const configuration& q) {
        return with_edge_motion([&](auto& m) { return roadmap_.add(q, m); });
    }
    void connect(vertex u, vertex v) {
        with_edge_motion([&](auto& m) { return roadmap_.connect(u, v, m); });
    }
    template <class F>
    decltype(auto) with_edge_motion(F&& f) {
        switch (parameters().edges) {
        case edge_evaluation::screened: {
            screened_motion<motion_type> screened{&screen_};
            return f(screened);
        }
        case edge_evaluation::lazy: {
            deferred_motion deferred;
            return f(deferred);
        }
        case edge_evaluation::eager:
            break;
        }
        return f(motion_);
    }
    // Lazy edges: checks the unchecked edges of `path`, alternately from the start and the goal
    // end (OMPL's LazyPRM order), and removes the first that fails. With certified motions, the
    // edge is certified (and so verified); else at the final-path resolution when there is one
    // (the edge is then verified too), else at the planning one.
    bool check_lazy_edges(const std::vector<vertex>& path) {
        const bool certified = parameters().motion_check == motion_checking::certified;
        const bool fine = certified || parameters().verify_factor > 1.0;
        std::size_t lo = 1, hi = path.size() - 1;
        for (bool front = true; lo <= hi; front = !front) {
            const std::size_t i = front ? lo++ : hi--;
            const vertex u = path[i - 1], v = path[i];
            auto& e = roadmap_.edge(u, v);
            if (e.checked) continue;
            const bool ok = certified ? final_edge_free(roadmap_[u], roadmap_[v])
                                      : (fine ? fine_ : motion_).is_valid(roadmap_[u], roadmap_[v]);
            if (!ok) {
                roadmap_.remove_edge(u, v);
                ++lazy_rejected_edges_;
                return false;
            }
            e.checked = true;
            e.verified = fine;
        }
        return true;
    }
    // PRM-SOLVE (lazy edges of the path checked first), then the path's edges re-checked at the
    // fine resolution (once per edge); an edge that fails is removed and A* runs again on what
    // is left.
    bool try_solve(result_type& r) {
        while (roadmap_.same_component(init_, goal_)) {
            auto path = roadmap_.solve(init_, goal_);
            if (!path) return false;
            if (lazy() && !check_lazy_edges(*path)) {
                roadmap_.rebuild_components();
                continue;
            }
            bool valid = true;
            for (std::size_t i = 1; i < path->size(); ++i) {
                const vertex u = (*path)[i - 1], v = (*path)[i];
                auto& e = roadmap_.edge(u, v);
                if (e.verified) continue;
                if (final_edge_free(roadmap_[u], roadmap_[v])) {
                    e.verified = true;
                } else {
                    roadmap_.remove_edge(u, v);
                    ++rejected_edges_;
                    valid = false;
                }
            }
            if (valid) {
                r.path = roadmap_.configurations(*path);
                solved_ = true;
                return true;
            }
            roadmap_.rebuild_components(); // removals may have split a component
        }
        return false;
    }
    // The final-path check of one edge (parameters().motion_check).
    bool final_edge_free(const configuration& a, const configuration& b) {
        if (parameters().motion_check == motion_checking::certified) {
            if constexpr (motion_certifying<Checker, configuration>) {
                ++certified_motions_;
                return static_cast<bool>(checker_->motion_certified(a, b));
            }
        }
        return parameters().verify_factor <= 1.0 || fine_.is_valid(a, b);
    }
    template <class Strategy>
    result_type& finish(const Strategy& strategy, result_type& r, plan_status s, std::string msg,
                        std::size_t end_checks) {
        r.certified_motions = certified_motions_;
        if constexpr (requires { checker_->certification_counts(); })
            if (parameters().motion_check == motion_checking::certified) {
                const auto now = checker_->certification_counts();
                r.certification_queries = now.first - certification_before_.first;
                r.certification_configurations = now.second - certification_before_.second;
            }
        r.status = s;
        r.message = std::move(msg);
        r.samples = samples_;
        r.attempts = attempts_;
        r.free_samples = free_;
        r.nodes = roadmap_.num_vertices();
        r.edges = roadmap_.num_edges();
        r.motion_checks = motion_.motions() + fine_.motions() + screen_.motions();
        r.motion_config_checks = motion_.checks() + fine_.checks() + screen_.checks();
        r.failed_motions =
            motion_.failed_motions() + fine_.failed_motions() + screen_.failed_motions();
        r.failed_motion_config_checks =
            motion_.failed_checks() + fine_.failed_checks() + screen_.failed_checks();
        r.collision_checks = samples_ + r.motion_config_checks + end_checks;
        r.rejected_edges = rejected_edges_;
        r.lazy_rejected_edges = lazy_rejected_edges_;
        if constexpr (requires(const Strategy& st) { st.set_size(); })
            r.pca_set_size = strategy.set_size();
        return r;
    }

    const Space* space_;
    Checker* checker_;
    const Regions* regions_;
    const region_prm_parameters* params_;
    std::size_t samples_ = 0, attempts_ = 0, free_ = 0;
    counted_checker<Checker> counted_;
    using motion_type = discrete_motion_validator<Space, Checker, EdgeMetric>;
    motion_type motion_;
    motion_type fine_;   // final-path verification
    motion_type screen_; // lazy edges' screen

    std::size_t rejected_edges_ = 0, lazy_rejected_edges_ = 0, certified_motions_ = 0;
    std::pair<std::size_t, std::size_t> certification_before_{0, 0}; // queries, configurations
    roadmap<Space, Index> roadmap_;
    vertex init_{}, goal_{};
    Eigen::VectorXd goal_pos_;
    double delta_m_, delta_m_max_ = 0.0;
    bool solved_ = false;
};

template <configuration_space Space, class Checker, class Regions, class Strategy,
          class Index = nanoflann_index<configuration_t<Space>>, class EdgeMetric = space_distance>
requires state_validity_checker<Checker, configuration_t<Space>> &&
    region_family<Regions, configuration_t<Space>> &&
    neighbor_index<Index, configuration_t<Space>> &&
    goal_sampling_strategy<Strategy, region_prm_context<Space, Checker, Regions, Index, EdgeMetric>>
class region_prm {
public:
    using configuration = configuration_t<Space>;
    using result_type = plan_result<configuration>;
    // The search state a strategy sees (one per solve()).
    using context = region_prm_context<Space, Checker, Regions, Index, EdgeMetric>;

    // edge_metric: the distance an edge is cut into checked points by (the space's metric by
    // default; the hand-arm's Kautham emulation measures joint radians).
    region_prm(const Space& space, Checker& checker, Regions regions, Strategy strategy,
               region_prm_parameters params = {}, EdgeMetric edge_metric = {})
        : space_(&space), checker_(&checker), regions_(std::move(regions)),
          strategy_(std::move(strategy)), params_(params), metric_(std::move(edge_metric)) {
        params_.validate();
    }
    // The planner keeps a pointer to the space (and the checker): a temporary would dangle.
    region_prm(const Space&&, Checker&, Regions, Strategy, region_prm_parameters = {},
               EdgeMetric = {}) = delete;

    // One planning query. Dimension, NaN and bounds problems throw pcaprm::error; a colliding
    // start or goal returns status invalid_start / invalid_goal.
    //  * stop: a callable () -> bool polled before every draw (e.g. a deadline, OMPL's
    //    termination condition); true ends the query with status `stopped`;
    //  * visit: called with the final roadmap (const roadmap<Space, Index>&) before it is freed;
    //    vertex 0 is the start and vertex 1 the goal when both were valid.
    template <random_engine Rng, class Stop = never_stop, class Visit = ignore_roadmap>
    requires std::predicate<Stop&> && std::invocable < Visit&, const roadmap<Space, Index>
    & > [[nodiscard]] result_type solve(const configuration& init, const configuration& goal,
                                        Rng& rng, Stop stop = {}, Visit visit = {}) {
        static_assert(goal_sampling_strategy<Strategy, context, Rng>,
                      "Strategy must provide reset(ctx), sample(ctx, rng) -> optional<Q>, "
                      "observe(ctx, q, bool) for this engine type");
        validate_query(init, "start configuration");
        validate_query(goal, "goal configuration");
        const auto t0 = std::chrono::steady_clock::now();
        context ctx(*space_, *checker_, regions_, params_, metric_);
        result_type r = ctx.run(strategy_, init, goal, rng, stop);
        visit(std::as_const(ctx.graph()));
        r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
    }

    [[nodiscard]] const region_prm_parameters& parameters() const noexcept { return params_; }
    [[nodiscard]] const Strategy& strategy() const noexcept { return strategy_; }
    [[nodiscard]] const Regions& regions() const noexcept { return regions_; }

private:
    void validate_query(const configuration& q, const char* what) const {
        detail::require_dimension(q, static_cast<long>(space_->dim()), what);
        detail::require_finite(q, what);
        if (!in_bounds(*space_, q))
            throw error(errc::out_of_bounds, std::string(what) + " is outside the space bounds");
    }

    const Space* space_;
    Checker* checker_;
    Regions regions_;
    Strategy strategy_;
    region_prm_parameters params_;
    EdgeMetric metric_;
};

} // namespace pcaprm
