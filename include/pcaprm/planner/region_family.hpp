#pragma once
// Concept: the family of regions Algorithm 2 samples, all defined through pos(c) (Section 4.2):
//  * initial_region(c, delta_I)  I_S: around the goal or a node of its component, configurations
//                                close to c (the hand-arm keeps the hand near c's posture);
//  * growth_region(c, delta_M)   M_S: around a node c of the goal's component, wide in the
//                                remaining coordinates (the hand over its whole range);
//  * goal_region(c_goal, delta)  R_S / G_S: around the goal; where V_S collects its samples and
//                                where the Gaussian and bridge-test baselines draw (eq. 7).
// ball_regions builds all three as projected balls from a projection and lifts; the hand-arm
// flagship supplies IK-based lifts, a point robot the identity.
#include <concepts>
#include <optional>

#include <Eigen/Core>

#include "../region/projected_ball.hpp"

namespace pcaprm {

template <class F, class Q>
concept region_family = requires(const F& f, const Q& q, double r) {
    { f.pos(q) } -> std::convertible_to<Eigen::VectorXd>;
    f.initial_region(q, r);
    f.growth_region(q, r);
    f.goal_region(q, r);
}
&&samplable_region<decltype(std::declval<const F&>().initial_region(std::declval<const Q&>(), 1.0)),
                   Q>&&
    samplable_region<
        decltype(std::declval<const F&>().growth_region(std::declval<const Q&>(), 1.0)), Q>&&
        samplable_region<
            decltype(std::declval<const F&>().goal_region(std::declval<const Q&>(), 1.0)), Q>;

template <eigen_vector Q, projection<Q> Projection = identity_projection,
          lift<Projection, Q> InitialLift = identity_lift,
          lift<Projection, Q> GrowthLift = InitialLift>
class ball_regions {
public:
    ball_regions() = default;
    explicit ball_regions(Projection pos, InitialLift initial = {}, GrowthLift growth = {})
        : pos_(std::move(pos)), initial_(std::move(initial)), growth_(std::move(growth)) {}

    [[nodiscard]] auto pos(const Q& q) const { return pos_(q).eval(); }
    [[nodiscard]] projected_ball<Q, Projection, InitialLift> initial_region(const Q& c,
                                                                            double r) const {
        return {c, r, pos_, initial_};
    }
    [[nodiscard]] projected_ball<Q, Projection, GrowthLift> growth_region(const Q& c,
                                                                          double r) const {
        return {c, r, pos_, growth_};
    }
    [[nodiscard]] projected_ball<Q, Projection, InitialLift> goal_region(const Q& c,
                                                                         double r) const {
        return {c, r, pos_, initial_};
    }

private:
    Projection pos_{};
    InitialLift initial_{};
    GrowthLift growth_{};
};

} // namespace pcaprm
