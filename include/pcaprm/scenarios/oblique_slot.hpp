#pragma once
// A synthetic narrow-passage problem no planner solves by luck: a point robot in the unit cube
// [0,1]^d, a thick wall across the whole cube, and cut into the wall a narrow slot, open on the
// start's side and closed at the far end, where the goal sits. Wall and slot are *oblique*: their
// frame is a fixed pseudo-random rotation, so no axis-aligned sampler is favoured.
//
// In the slot frame (u = axis, n_1..n_m = narrow normals, rotation R):
//   wall: 0 <= u.(x - a) <= length + cap          slot: 0 <= u.(x - a) <= length, |n_i.(x - a)| <=
//   width/2 a point collides if it is in the wall and not in the slot.
// The slot is narrow in m directions (m = 1 in 2-D: a corridor; a "slot" narrow in 1 or 2
// directions in higher dimension) and spans the cube in the others.
#include <cmath>
#include <cstddef>
#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/QR>

#include "../error.hpp"

namespace pcaprm::scenarios {

template <int Dim = Eigen::Dynamic>
class oblique_slot {
public:
    using configuration = Eigen::Matrix<double, Dim, 1>;
    using matrix = Eigen::Matrix<double, Dim, Dim>;

    struct options {
        double width = 0.03;      // slot width (cube side 1)
        double length = 0.15;     // from the opening to the closed end, along u
        double cap = 0.1;         // wall thickness beyond the closed end
        int narrow_dims = 1;      // m
        double goal_depth = 0.01; // goal this far before the closed end
        unsigned rotation_seed = 7;
    };

    explicit oblique_slot(std::size_t dim = Dim == Eigen::Dynamic ? 0 : Dim, options opt = {})
        : opt_(opt), rotation_(make_rotation(dim, opt.rotation_seed)),
          origin_(configuration::Constant(static_cast<Eigen::Index>(dim), 0.5)) {
        if (dim < 2) throw error(errc::invalid_parameter, "oblique_slot needs dimension >= 2");
        if (opt.narrow_dims < 1 || opt.narrow_dims > static_cast<int>(dim) - 1)
            throw error(errc::invalid_parameter, "oblique_slot narrow_dims must be in [1, d-1]");
        detail::require_positive(opt.width, "slot width");
        detail::require_positive(opt.length, "slot length");
        // The opening sits at the cube centre; the wall runs along +u.
        origin_ -= 0.5 * (opt.length + opt.cap) * axis();
        const auto inside = [](const configuration& q) {
            return (q.array() >= 0.0).all() && (q.array() <= 1.0).all();
        };
        if (!inside(start()) || !inside(goal()))
            throw error(errc::invalid_parameter,
                        "oblique_slot: start or goal outside the cube for this rotation_seed");
    }

    [[nodiscard]] bool is_valid(const configuration& q) const noexcept {
        const double t = axis().dot(q - origin_);
        if (t < 0.0 || t > opt_.length + opt_.cap) return true; // not in the wall
        if (t > opt_.length) return false;                      // wall behind the closed end
        for (int i = 1; i <= opt_.narrow_dims; ++i)
            if (std::abs(rotation_.col(i).dot(q - origin_)) > 0.5 * opt_.width) return false;
        return true;
    }

    // Goal: in the slot, goal_depth before its closed end. Start: well in front of the opening.
    [[nodiscard]] configuration goal() const {
        return origin_ + (opt_.length - opt_.goal_depth) * axis();
    }
    // Off the slot axis, so the straight segment start-goal hits the wall.
    [[nodiscard]] configuration start() const {
        return origin_ - 0.25 * axis() + 0.25 * rotation_.col(1);
    }

    [[nodiscard]] auto axis() const { return rotation_.col(0); }
    [[nodiscard]] const matrix& rotation() const noexcept { return rotation_; }
    [[nodiscard]] const options& settings() const noexcept { return opt_; }

private:
    static matrix make_rotation(std::size_t dim, unsigned seed) {
        std::mt19937_64 rng(seed);
        std::normal_distribution<double> n(0.0, 1.0);
        matrix m(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(dim));
        for (Eigen::Index i = 0; i < m.size(); ++i)
            m.data()[i] = n(rng);
        matrix q = Eigen::HouseholderQR<matrix>(m).householderQ();
        // Keep the axis pointing into the cube's positive octant half so the start is inside.
        if (q.col(0).sum() < 0) q.col(0) *= -1.0;
        return q;
    }

    options opt_;
    matrix rotation_;
    configuration origin_;
};

} // namespace pcaprm::scenarios
