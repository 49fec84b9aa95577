#pragma once
// PCA(S): mean, orthonormal principal directions and standard deviations of a sample set,
// from the covariance with Eigen's SelfAdjointEigenSolver. Directions are sorted by decreasing
// standard deviation.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "../error.hpp"
#include "incremental_covariance.hpp"

namespace pcaprm {

template <int Dim = Eigen::Dynamic>
struct principal_components {
    using vector = Eigen::Matrix<double, Dim, 1>;
    using matrix = Eigen::Matrix<double, Dim, Dim>;
    vector mean;   // centre of the samples
    matrix axes;   // column j = j-th principal direction (orthonormal)
    vector sigmas; // standard deviation along each direction, decreasing
    std::size_t sample_count = 0;

    [[nodiscard]] std::size_t dim() const noexcept { return static_cast<std::size_t>(mean.size()); }
};

namespace detail {
template <int Dim>
[[nodiscard]] principal_components<Dim> decompose(const Eigen::Matrix<double, Dim, 1>& mean,
                                                  const Eigen::Matrix<double, Dim, Dim>& cov,
                                                  std::size_t n) {
    // Finite samples can still overflow the sums (|x| near 1e154 and above): say so.
    if (!mean.allFinite() || !cov.allFinite())
        throw error(errc::not_finite, "PCA: the sample mean or covariance overflowed (" +
                                          std::to_string(n) + " samples; values too large)");
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, Dim, Dim>> solver(cov);
    if (solver.info() != Eigen::Success)
        throw error(errc::not_finite, "eigen-decomposition of the sample covariance failed");
    const auto d = mean.size();
    principal_components<Dim> pc{mean, Eigen::Matrix<double, Dim, Dim>(d, d),
                                 Eigen::Matrix<double, Dim, 1>(d), n};
    // Eigen sorts ascending; reverse so the first axis carries the largest variance.
    for (Eigen::Index j = 0; j < d; ++j) {
        const Eigen::Index src = d - 1 - j;
        pc.axes.col(j) = solver.eigenvectors().col(src);
        pc.sigmas[j] = std::sqrt(std::max(0.0, solver.eigenvalues()[src]));
    }
    return pc;
}

inline void require_enough_samples(std::size_t n, std::size_t d) {
    if (n < std::max<std::size_t>(d, 2))
        throw error(errc::too_few_samples, "PCA in " + std::to_string(d) + "-D needs at least " +
                                               std::to_string(std::max<std::size_t>(d, 2)) +
                                               " samples, got " + std::to_string(n));
}
} // namespace detail

// PCA of the samples accumulated in a running covariance: O(d^3), no pass over the samples.
template <int Dim>
[[nodiscard]] principal_components<Dim> pca(const incremental_covariance<Dim>& acc) {
    detail::require_enough_samples(acc.count(), acc.dim());
    return detail::decompose<Dim>(acc.mean(), acc.covariance(), acc.count());
}

// Batch PCA (two-pass, numerically the reference the incremental one is tested against).
template <int Dim>
[[nodiscard]] principal_components<Dim>
pca(const std::vector<Eigen::Matrix<double, Dim, 1>>& samples) {
    if (samples.empty()) throw error(errc::too_few_samples, "PCA of an empty sample set");
    const auto d = samples.front().size();
    if (d == 0) throw error(errc::dimension_mismatch, "PCA of 0-D samples");
    detail::require_enough_samples(samples.size(), static_cast<std::size_t>(d));
    Eigen::Matrix<double, Dim, 1> mean = Eigen::Matrix<double, Dim, 1>::Zero(d);
    for (const auto& s : samples) {
        detail::require_dimension(s, d, "PCA sample");
        detail::require_finite(s, "PCA sample");
        mean += s;
    }
    mean /= static_cast<double>(samples.size());
    Eigen::Matrix<double, Dim, Dim> cov = Eigen::Matrix<double, Dim, Dim>::Zero(d, d);
    for (const auto& s : samples)
        cov.noalias() += (s - mean) * (s - mean).transpose();
    cov /= static_cast<double>(samples.size() - 1);
    return detail::decompose<Dim>(mean, cov, samples.size());
}

} // namespace pcaprm
