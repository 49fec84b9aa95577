#pragma once
// Running mean and covariance of a growing sample set (Welford's algorithm, vector form).
// Adding a sample costs O(d^2) and recomputing the PCA box needs no pass over the samples, which
// is what makes re-estimating V_S after every new free sample (Algorithm 1) cheap.
//
// Optional forgetting (window > 0): once n > window, each new sample gets weight 1/window and
// the past decays by (1 - 1/window) (an exponentially weighted mean and covariance of effective
// size `window`), so the estimate follows the most recent samples. window = 0 (default): every
// sample weighs the same, as the paper's S.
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

    explicit incremental_covariance(std::size_t dim = Dim == Eigen::Dynamic ? 0 : Dim,
                                    std::size_t window = 0)
        : window_(window), mean_(vector::Zero(checked_dim(dim, window))),
          m2_(matrix::Zero(static_cast<Eigen::Index>(dim), static_cast<Eigen::Index>(dim))),
          delta_(static_cast<Eigen::Index>(dim)) {}

    // Welford update: mean += d/n; M2 += d (x - mean_new)^T. With forgetting, past the window:
    // mean += d/w; M2 = (1 - 1/w)(M2 + d d^T), M2 = w * (biased covariance). Allocation-free.
    void add(const vector& x) {
        detail::require_dimension(x, mean_.size(), "sample added to the PCA set");
        detail::require_finite(x, "sample added to the PCA set");
        ++n_;
        delta_ = x - mean_;
        if (window_ == 0 || n_ <= window_) {
            mean_.noalias() += delta_ / static_cast<double>(n_);
            m2_.noalias() += delta_ * (x - mean_).transpose();
            return;
        }
        const double a = 1.0 / static_cast<double>(window_);
        mean_.noalias() += a * delta_;
        m2_.noalias() += delta_ * delta_.transpose();
        m2_ *= 1.0 - a;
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
    [[nodiscard]] std::size_t window() const noexcept { return window_; }
    // Unbiased sample covariance (divides by n - 1, as Matlab's princomp in the authors' code).
    [[nodiscard]] matrix covariance() const {
        if (n_ < 2) throw error(errc::too_few_samples, "covariance needs at least 2 samples");
        const std::size_t n = window_ > 0 && n_ > window_ ? window_ : n_; // effective size
        matrix c = m2_ / static_cast<double>(n - 1);
        return 0.5 * (c + c.transpose()); // symmetrise away rounding
    }

private:
    // Runs before any member is sized, so a wrong dimension is our error, not an Eigen assertion.
    static Eigen::Index checked_dim(std::size_t dim, std::size_t window) {
        if (dim == 0) throw error(errc::invalid_parameter, "incremental_covariance of dimension 0");
        if (Dim != Eigen::Dynamic && dim != static_cast<std::size_t>(Dim))
            throw error(errc::dimension_mismatch, "incremental_covariance(" + std::to_string(dim) +
                                                      ") for dimension " + std::to_string(Dim));
        if (dim > 100'000)
            throw error(errc::invalid_parameter, "incremental_covariance of dimension " +
                                                     std::to_string(dim) + " (above 100000)");
        if (window == 1)
            throw error(errc::invalid_parameter,
                        "incremental_covariance forgetting window must be 0 (none) or >= 2");
        return static_cast<Eigen::Index>(dim);
    }

    std::size_t window_ = 0;
    std::size_t n_ = 0;
    vector mean_;
    matrix m2_;
    vector delta_; // scratch, so add() does not allocate for dynamic sizes
};

} // namespace pcaprm
