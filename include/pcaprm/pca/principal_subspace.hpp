#pragma once
// Dimension reduction with PCA: keep the first m principal directions and map between the full
// space and the m coordinates along them. This is what the hand's principal motion directions
// (PMDs) are: the SAH's 13 joint dof driven by 4 PMD coordinates (robots/sah.hpp).
#include <string>

#include <Eigen/Core>

#include "../error.hpp"
#include "principal_components.hpp"

namespace pcaprm {

template <int Dim = Eigen::Dynamic, int M = Eigen::Dynamic>
class principal_subspace {
public:
    using full_vector = Eigen::Matrix<double, Dim, 1>;
    using reduced_vector = Eigen::Matrix<double, M, 1>;
    using basis_matrix = Eigen::Matrix<double, Dim, M>;

    principal_subspace(const principal_components<Dim>& pc, int m = M)
        : mean_(pc.mean), basis_(pc.axes.leftCols(check_m(pc, m))), sigmas_(pc.sigmas.head(m)) {}

    // Coordinates along the kept directions: z = B^T (q - mean).
    [[nodiscard]] reduced_vector project(const full_vector& q) const {
        detail::require_dimension(q, mean_.size(), "configuration to project");
        return basis_.transpose() * (q - mean_);
    }
    // Back to the full space: q = mean + B z (exact for q in the subspace).
    [[nodiscard]] full_vector reconstruct(const reduced_vector& z) const {
        detail::require_dimension(z, basis_.cols(), "reduced coordinates");
        return mean_ + basis_ * z;
    }

    [[nodiscard]] int reduced_dim() const noexcept { return static_cast<int>(basis_.cols()); }
    [[nodiscard]] const basis_matrix& basis() const noexcept { return basis_; }
    [[nodiscard]] const full_vector& mean() const noexcept { return mean_; }
    // Fraction of the total variance the kept directions explain.
    [[nodiscard]] double explained_variance(const principal_components<Dim>& pc) const {
        const double total = pc.sigmas.squaredNorm();
        return total > 0.0 ? sigmas_.squaredNorm() / total : 1.0;
    }

private:
    static int check_m(const principal_components<Dim>& pc, int m) {
        if (m < 1 || m > static_cast<int>(pc.dim()))
            throw error(errc::invalid_parameter, "principal_subspace keeps " + std::to_string(m) +
                                                     " of " + std::to_string(pc.dim()) +
                                                     " directions");
        if (M != Eigen::Dynamic && m != M)
            throw error(errc::dimension_mismatch, "principal_subspace<.., M> with m != M");
        return m;
    }

    full_vector mean_;
    basis_matrix basis_;
    reduced_vector sigmas_;
};

} // namespace pcaprm
