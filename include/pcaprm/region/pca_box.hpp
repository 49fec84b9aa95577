#pragma once
// V_S: the oriented hyper-box of a PCA. Centred at the samples' mean, axes = principal directions,
// half-width along axis j = max(half_width_sigmas * sigma_j, min_half_width).
//
// Box size, two readings (reference notes, section 6):
//  * the paper's text: "side equal to three times the standard deviation" -> +-1.5 sigma;
//  * the authors' code (Kautham): u_j in [-3 sqrt(latent_j), +3 sqrt(latent_j)] -> +-3 sigma.
// Default: +-3 sigma. Why: samples uniform in a box of half-width h have sigma = h / sqrt(3), so a
// box of +-k sigma re-estimated from its own free samples grows along free directions only when
// k > sqrt(3) ~ 1.73. At +-1.5 sigma V_S shrinks towards its centre and cannot follow a passage;
// measured on the oblique-slot problem (docs/narrow_passage.md) +-1.5 sigma solves 0-15% of the
// 6-D/11-D runs that +-3 sigma solves.
// Degenerate directions (zero variance, e.g. fewer than d+1 samples, or a coordinate pinned at a
// joint limit) get min_half_width instead of a zero-volume box, so sampling still explores them.
#include <algorithm>
#include <optional>

#include <Eigen/Core>

#include "../error.hpp"
#include "../pca/principal_components.hpp"
#include "../random.hpp"
#include "region.hpp"

namespace pcaprm {

struct pca_box_options {
    double half_width_sigmas = 3.0; // authors' code: 3.0 (default); paper's text: 1.5
    double min_half_width = 1e-3;   // in configuration units
};

template <int Dim = Eigen::Dynamic>
class pca_box {
public:
    using configuration = Eigen::Matrix<double, Dim, 1>;
    using matrix = Eigen::Matrix<double, Dim, Dim>;

    pca_box(configuration centre, matrix axes, configuration half_widths)
        : centre_(std::move(centre)), axes_(std::move(axes)), half_widths_(std::move(half_widths)) {
        const auto d = centre_.size();
        detail::require_dimension(half_widths_, d, "pca_box half-widths");
        if (axes_.rows() != d || axes_.cols() != d)
            throw error(errc::dimension_mismatch, "pca_box axes must be a d x d matrix");
        detail::require_finite(centre_, "pca_box centre");
        detail::require_finite(axes_.reshaped(), "pca_box axes");
        if (!(half_widths_.array() > 0.0).all())
            throw error(errc::non_positive_radius, "pca_box half-widths must all be > 0");
        // contains() projects on the axes with A^T: that inverts A only if A is orthonormal.
        if (!((axes_.transpose() * axes_ - matrix::Identity(d, d)).cwiseAbs().maxCoeff() <= 1e-8))
            throw error(errc::invalid_parameter, "pca_box axes must be orthonormal columns");
        // u_j ~ U(-h_j, h_j) needs 2 h_j finite, and every draw c + A u is bounded, coordinate
        // by coordinate, by |c| + |A| h: finite bound, finite draws (the corners alone are not
        // enough: A h can cancel where A u with mixed signs does not).
        if (!(2.0 * half_widths_).allFinite() ||
            !(centre_.cwiseAbs() + axes_.cwiseAbs() * half_widths_).allFinite())
            throw error(errc::not_finite, "pca_box half-widths too large (the box is not finite)");
    }

    pca_box(const principal_components<Dim>& pc, const pca_box_options& opt = {})
        : pca_box(pc.mean, pc.axes, half_widths_of(pc, opt)) {}

    [[nodiscard]] bool contains(const configuration& q) const {
        return ((axes_.transpose() * (q - centre_)).array().abs() <= half_widths_.array()).all();
    }

    // Uniform in the box: centre + sum_j u_j axis_j, u_j ~ U(-h_j, h_j).
    template <random_engine Rng>
    [[nodiscard]] std::optional<configuration> sample(Rng& rng) const {
        configuration u(centre_.size());
        for (Eigen::Index j = 0; j < u.size(); ++j)
            u[j] = uniform(rng, -half_widths_[j], half_widths_[j]);
        return configuration(centre_ + axes_ * u);
    }

    [[nodiscard]] const configuration& centre() const noexcept { return centre_; }
    [[nodiscard]] const matrix& axes() const noexcept { return axes_; }
    [[nodiscard]] const configuration& half_widths() const noexcept { return half_widths_; }
    [[nodiscard]] double volume() const noexcept { return (2.0 * half_widths_.array()).prod(); }

private:
    static configuration half_widths_of(const principal_components<Dim>& pc,
                                        const pca_box_options& opt) {
        detail::require_positive(opt.half_width_sigmas, "pca_box half_width_sigmas");
        detail::require_positive(opt.min_half_width, "pca_box min_half_width");
        return (opt.half_width_sigmas * pc.sigmas.array()).max(opt.min_half_width).matrix();
    }

    configuration centre_;
    matrix axes_;
    configuration half_widths_;
};

static_assert(samplable_region<pca_box<4>, Eigen::Vector4d>);

} // namespace pcaprm
