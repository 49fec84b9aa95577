#pragma once
// B(p, delta): a ball of radius delta around a point p of a *projected* space, seen in
// configuration space through a projection pos(c) (the wrist position for the hand-arm system,
// the identity for a point robot):  B = { c : |pos(c) - p| <= delta }.
//
// Sampling draws a point uniformly in the projected ball and maps it back with a lift, which may
// also use the configuration the ball was centred on (the hand-arm lift solves IK on that
// configuration's branch and perturbs its orientation and hand controls). The paper's regions
// I_S, R_S, M_S(delta_M) and the baselines' G_S are all such balls.
#include <concepts>
#include <optional>
#include <type_traits>

#include <Eigen/Core>

#include "../error.hpp"
#include "../random.hpp"
#include "../space/configuration_space.hpp"
#include "region.hpp"

namespace pcaprm {

// pos(c): a map from configurations to a (usually lower-dimensional) Eigen vector space.
template <class P, class Q>
using projected_t =
    std::remove_cvref_t<decltype(std::declval<const P&>()(std::declval<const Q&>()).eval())>;

template <class P, class Q>
concept projection = requires(const P& p, const Q& q) {
    p(q).eval();
}
&&eigen_vector<projected_t<P, Q>>;

// lift(point, centre_configuration, rng) -> optional configuration whose projection is `point`.
template <class L, class P, class Q, class Rng = std::mt19937_64>
concept lift = requires(const L& l, const projected_t<P, Q>& x, const Q& centre, Rng& rng) {
    { l(x, centre, rng) } -> std::same_as<std::optional<Q>>;
};

// pos(c) = c.
struct identity_projection {
    template <class Q>
    [[nodiscard]] const Q& operator()(const Q& q) const noexcept {
        return q;
    }
};

// For identity_projection: the point is the configuration.
struct identity_lift {
    template <class Q, random_engine Rng>
    [[nodiscard]] std::optional<Q> operator()(const Q& x, const Q&, Rng&) const {
        return x;
    }
};

inline constexpr double max_ball_extent = 1e150;

template <eigen_vector Q, projection<Q> Projection = identity_projection,
          lift<Projection, Q> Lift = identity_lift>
class projected_ball {
public:
    using configuration = Q;
    using point = projected_t<Projection, Q>;

    projected_ball(const Q& centre, double radius, Projection pos = {}, Lift lift_ = {})
        : centre_config_(centre), pos_(std::move(pos)), lift_(std::move(lift_)),
          centre_(pos_(centre).eval()), radius_(radius) {
        detail::require_positive(radius, "ball radius");
        detail::require_finite(centre_, "ball centre");
        // Distances in the projected space are Euclidean norms: keep them clear of overflow
        // (squares above DBL_MAX), so every draw is finite and contains() stays exact.
        if (!(radius <= max_ball_extent) ||
            (centre_.size() > 0 && !(centre_.cwiseAbs().maxCoeff() <= max_ball_extent)))
            throw error(
                errc::out_of_bounds,
                "ball centre or radius above 1e150 in magnitude (distances would overflow)");
    }

    [[nodiscard]] bool contains(const Q& q) const { return (pos_(q) - centre_).norm() <= radius_; }

    template <random_engine Rng>
    [[nodiscard]] std::optional<Q> sample(Rng& rng) const {
        point x(centre_.size());
        fill_uniform_in_unit_ball(x, rng);
        x = centre_ + radius_ * x;
        return lift_(x, centre_config_, rng);
    }

    [[nodiscard]] const point& centre() const noexcept { return centre_; }
    [[nodiscard]] const Q& centre_configuration() const noexcept { return centre_config_; }
    [[nodiscard]] double radius() const noexcept { return radius_; }

private:
    Q centre_config_;
    Projection pos_;
    Lift lift_;
    point centre_;
    double radius_;
};

} // namespace pcaprm
