#pragma once
// What fills the V_S slot of Algorithm 2, chosen at compile time by the planner's Strategy type:
//  * pca_sampling      the paper's method: V_S from the PCA of S (I_S until |S| is enough);
//  * gaussian_sampling Boor 1999 in G_S;
//  * bridge_sampling   Hsu 2003 in G_S;
//  * growth_region_sampling  the plain baseline: M_S only (uniform in M_S through its lift, not
//                            uniform over C-space; formerly uniform_sampling).
// A strategy sees the planner through its search context (search_context below, modelled by
// region_prm_context): the space, the counted checker and the regions I_S, M_S, G_S of the current
// search. Write your own by providing the three members of goal_sampling_strategy; region_prm
// checks them at the class, so a wrong strategy fails where the planner is declared.
//
// When the planner calls a strategy (Algorithm 2):
//   reset(ctx)              once per solve(), before anything else;
//   observe(ctx, goal, true) then, for the goal (S = {c_goal});
//   sample(ctx, rng)        k_VS times per round (the V_S slot); nullopt = nothing free;
//   observe(ctx, q, joins)  for every new roadmap node q (from any region), with joins = pos(q)
//                           in R_S and q in the goal's component (then q joins S).
#include <concepts>
#include <optional>
#include <random>
#include <type_traits>

#include <Eigen/Core>

#include "../sampling/adaptive_pca_sampler.hpp"
#include "../sampling/bridge_sampler.hpp"
#include "../sampling/gaussian_sampler.hpp"
#include "../sampling/uniform_sampler.hpp"
#include "../settings/enum_names.hpp"
#include "../space/configuration_space.hpp"
#include "../validity/state_validity_checker.hpp"
#include "parameters.hpp"

namespace pcaprm {

// What a strategy may use of the search state it is given.
template <class Ctx, class Rng = std::mt19937_64>
concept search_context = requires(Ctx& c, const Ctx& cc, Rng& rng) {
    typename Ctx::configuration;
    requires configuration_space<std::remove_cvref_t<decltype(cc.space())>>;
    // The checker to test draws with; it counts every call (the paper's "Samples").
    requires validity_predicate < std::remove_cvref_t<decltype(c.checker())>,
    typename Ctx::configuration > ;
    { cc.parameters() } -> std::same_as<const region_prm_parameters&>;
    { cc.goal() } -> std::convertible_to<const typename Ctx::configuration&>;
    c.initial_region(rng);           // I_S
    c.growth_region(rng);            // M_S(delta_M)
    c.component_region(rng);         // G_S of eq. 7
    c.authors_component_region(rng); // the authors' G_S
    cc.goal_region();                // a fixed ball around the goal (not the paper's)
    c.graph();                       // the roadmap (read it; the planner adds the nodes)
};

template <class S, class Ctx, class Rng = std::mt19937_64>
concept goal_sampling_strategy = requires(S& s, Ctx& ctx, Rng& rng,
                                          const typename Ctx::configuration& q, bool joins) {
    s.reset(ctx); // a new search starts (S = {goal})
    { s.sample(ctx, rng) } -> std::same_as<std::optional<typename Ctx::configuration>>;
    s.observe(ctx, q, joins); // q became a roadmap node; joins: in R_S and goal component
};

template <int Dim = Eigen::Dynamic>
class pca_sampling {
public:
    // window: 0 (the paper: every member of S weighs the same) or the effective size of a
    // forgetting S, so that V_S follows the most recent free samples.
    explicit pca_sampling(pca_box_options box = {}, std::size_t min_samples = 0,
                          std::size_t window = 0)
        : box_(box), min_samples_(min_samples), window_(window) {}

    template <class Ctx>
    void reset(Ctx& ctx) {
        sampler_.emplace(ctx.space().dim(), box_, min_samples_, window_);
    }
    template <class Ctx, random_engine Rng>
    [[nodiscard]] std::optional<typename Ctx::configuration> sample(Ctx& ctx, Rng& rng) {
        if (sampler_->ready()) return sampler_->sample(ctx.space(), ctx.checker(), rng);
        return uniform_sampler{}.sample(ctx.initial_region(rng), ctx.space(), ctx.checker(), rng);
    }
    template <class Ctx>
    void observe(Ctx&, const typename Ctx::configuration& q, bool joins_set) {
        if (joins_set) sampler_->add(q);
    }

    [[nodiscard]] const adaptive_pca_sampler<Dim>& sampler() const { return *sampler_; }
    [[nodiscard]] std::size_t set_size() const { return sampler_ ? sampler_->set_size() : 0; }

private:
    pca_box_options box_;
    std::size_t min_samples_;
    std::size_t window_;
    std::optional<adaptive_pca_sampler<Dim>> sampler_;
};

// Where the baselines draw their first configuration:
//  * component_ball (default): G_S(delta_I) of the paper's eq. 7, B(pos(c_cg), delta_I) with c_cg
//        a random node of ConnComp(c_goal), sampled "as done from M_S" (hand over its range);
//  * authors_2013: the authors' code: centre the goal (goal_bias) or a random component node,
//        radius delta_I times a uniform draw, lifted like M_S;
//  * fixed_goal_ball: NOT the paper's: a fixed ball of radius delta_G (default delta_R) around
//        the goal, lifted like I_S (hand near the goal's posture). Kept for comparison: it is what
//        pcaprm used before eq. 7 was followed, and solves far less (docs/paper.md).
enum class baseline_region { component_ball, authors_2013, fixed_goal_ball };
inline constexpr std::array<std::string_view, 3> baseline_region_names{
    "component_ball", "authors_2013", "fixed_goal_ball"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(baseline_region) noexcept {
    return baseline_region_names;
}

[[nodiscard]] constexpr const char* to_string(baseline_region r) noexcept {
    return name_of(r).data();
}

// A baseline in the V_S slot: a region sampler (Gaussian or bridge test) drawing its first
// configuration in the baseline region. It keeps no state across draws.
template <class Sampler>
class baseline_sampling {
public:
    explicit baseline_sampling(Sampler sampler,
                               baseline_region where = baseline_region::component_ball)
        : sampler_(std::move(sampler)), where_(where) {}
    template <class Ctx>
    void reset(Ctx&) {}
    template <class Ctx, random_engine Rng>
    [[nodiscard]] std::optional<typename Ctx::configuration> sample(Ctx& ctx, Rng& rng) {
        switch (where_) {
        case baseline_region::component_ball:
            return sampler_.sample(ctx.component_region(rng), ctx.space(), ctx.checker(), rng);
        case baseline_region::authors_2013:
            return sampler_.sample(ctx.authors_component_region(rng), ctx.space(), ctx.checker(),
                                   rng);
        case baseline_region::fixed_goal_ball:
            break;
        }
        return sampler_.sample(ctx.goal_region(), ctx.space(), ctx.checker(), rng);
    }
    [[nodiscard]] baseline_region region() const noexcept { return where_; }
    template <class Ctx>
    void observe(Ctx&, const typename Ctx::configuration&, bool) {}

private:
    Sampler sampler_;
    baseline_region where_;
};

template <int Dim = Eigen::Dynamic>
struct gaussian_sampling : baseline_sampling<gaussian_sampler<Dim>> {
    explicit gaussian_sampling(Eigen::Matrix<double, Dim, 1> sigma,
                               baseline_region where = baseline_region::component_ball)
        : baseline_sampling<gaussian_sampler<Dim>>(gaussian_sampler<Dim>(std::move(sigma)), where) {
    }
};

template <int Dim = Eigen::Dynamic>
struct bridge_sampling : baseline_sampling<bridge_sampler<Dim>> {
    explicit bridge_sampling(Eigen::Matrix<double, Dim, 1> sigma, int bridge_points = 1,
                             baseline_region where = baseline_region::component_ball)
        : baseline_sampling<bridge_sampler<Dim>>(
              bridge_sampler<Dim>(std::move(sigma), bridge_points), where) {}
};

// The V_S slot filled from M_S: no PCA, no Gaussian or bridge test.
struct growth_region_sampling {
    template <class Ctx>
    void reset(Ctx&) {}
    template <class Ctx, random_engine Rng>
    [[nodiscard]] std::optional<typename Ctx::configuration> sample(Ctx& ctx, Rng& rng) {
        return uniform_sampler{}.sample(ctx.growth_region(rng), ctx.space(), ctx.checker(), rng);
    }
    template <class Ctx>
    void observe(Ctx&, const typename Ctx::configuration&, bool) {}
};

// The former name, which read as "uniform over C-space".
using uniform_sampling [[deprecated("named growth_region_sampling: it samples M_S, not C-space")]] =
    growth_region_sampling;

} // namespace pcaprm
