#pragma once
// Running mean and covariance of a growing sample set (Welford's algorithm, vector form).
// Adding a sample costs O(d^2) and recomputing the PCA box needs no pass over the samples, which
// is what makes re-estimating V_S after every new free sample (Algorithm 1) cheap.
#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "../error.hpp"

namespace pcaprm {

template <int Dim = Eigen::Dynamic>
class incremental_covariance {
public:
    using vector = Eigen::Matrix<double, Dim, 1>;
    using matrix = Eigen::Matrix<double, Dim, Dim>;

    explicit incremental_covariance(std::size_t dim = Dim == Eigen::Dynamic ? 0 : Dim)
        : mean_(vector::Zero(static_cast<Eigen::Index>(dim))),
          m2_(matrix::Zero(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(dim))),
          delta_(static_cast<Eigen::Index>(dim)) {
        if (dim == 0) throw error(errc::invalid_parameter, "incremental_covariance of dimension 0");
        if (Dim != Eigen::Dynamic && static_cast<int>(dim) != Dim)
            throw error(errc::dimension_mismatch, "incremental_covariance(" + std::to_string(dim) +
                                                      ") for dimension " + std::to_string(Dim));
    }

    // Welford update: mean += d/n; M2 += d (x - mean_new)^T. Allocation-free.
    void add(const vector& x) {
        detail::require_dimension(x, mean_.size(), "sample added to the PCA set");
        detail::require_finite(x, "sample added to the PCA set");
        ++n_;
        delta_ = x - mean_;
        mean_.noalias() += delta_ / static_cast<double>(n_);
        m2_.noalias() += delta_ * (x - mean_).transpose();
    }

    void clear() noexcept {
        n_ = 0;
        mean_.setZero();
        m2_.setZero();
    }

    [[nodiscard]] std::size_t count() const noexcept { return n_; }
    [[nodiscard]] std::size_t dim() const noexcept {
        return static_cast<std::size_t>(mean_.size());
    }
    [[nodiscard]] const vector& mean() const noexcept { return mean_; }
    // Unbiased sample covariance (divides by n - 1, as Matlab's princomp in the authors' code).
    [[nodiscard]] matrix covariance() const {
        if (n_ < 2) throw error(errc::too_few_samples, "covariance needs at least 2 samples");
        matrix c = m2_ / static_cast<double>(n_ - 1);
        return 0.5 * (c + c.transpose()); // symmetrise away rounding
    }

private:
    std::size_t n_ = 0;
    vector mean_;
    matrix m2_;
    vector delta_; // scratch, so add() does not allocate for dynamic sizes
};

} // namespace pcaprm
