// Fuzz target: PCA of a point set (pcaprm::pca), the running covariance
// (pcaprm::incremental_covariance, with and without the forgetting window) fed the same points,
// and the box V_S (pcaprm::pca_box) built from the results and sampled.
//
// Input: Dim (dynamic 1..6, or fixed 2 / 3), the number of points (<= 48), how they are made
// (offset + spread * u, duplicates, collinear points, a wrong-dimension point, NaN / Inf, huge
// and tiny magnitudes), the window, the box options and the seed of the draws.
//
// Invariants:
//  * bad input (fewer than max(d, 2) samples, NaN / Inf, a wrong dimension, window 1, box
//    options <= 0 or not finite) throws pcaprm::error; finite data may throw not_finite only when
//    its magnitude can overflow a sum of squares; nothing else is thrown;
//  * otherwise everything is finite; axes orthonormal, sigmas >= 0 and decreasing;
//  * batch and incremental (no window) mean and covariance agree with a long-double two-pass
//    reference within a tolerance scaled to the data (n eps |x|max |x - mean|max);
//  * with a window: identical to the no-window set while n <= window; afterwards the mean is in
//    the points' bounding box and the covariance is symmetric, PSD and bounded by the range^2;
//  * pca_box: centre = mean, axes = PCA axes, half-widths = max(k sigma, min) > 0 and finite;
//    draws are finite and inside the box (its own contains(), or within rounding of it).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <pcaprm/pca/incremental_covariance.hpp>
#include <pcaprm/pca/principal_components.hpp>
#include <pcaprm/region/pca_box.hpp>

#include "fuzz_input.hpp"

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
// Magnitudes above which a sum of squares of n <= 48 terms may overflow (or a sum may).
constexpr double overflow_scale = 1e150;

template <int Dim>
using vec = Eigen::Matrix<double, Dim, 1>;
template <int Dim>
using mat = Eigen::Matrix<double, Dim, Dim>;

// Equal coefficient by coefficient, NaN equal to NaN (huge data overflows to NaN the same way).
template <class A, class B>
bool identical(const A& a, const B& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() &&
           ((a.array() == b.array()) || (a.array().isNaN() && b.array().isNaN())).all();
}

template <int Dim>
bool all_finite(const std::vector<vec<Dim>>& pts) {
    return std::all_of(pts.begin(), pts.end(), [](const auto& p) { return p.allFinite(); });
}

// Two-pass mean and covariance in long double (the reference).
template <int Dim>
struct reference {
    vec<Dim> mean;
    mat<Dim> cov;
    double max_abs = 0.0;  // max |x_ij|
    double max_dev = 0.0;  // max |x_ij - mean_j|
    vec<Dim> lo, hi;       // bounding box of the points
    bool reliable = false; // no overflow in the reference itself
};

template <int Dim>
reference<Dim> make_reference(const std::vector<vec<Dim>>& pts, Eigen::Index d) {
    reference<Dim> r;
    const auto n = static_cast<long double>(pts.size());
    Eigen::Matrix<long double, Dim, 1> m = Eigen::Matrix<long double, Dim, 1>::Zero(d);
    r.lo = pts.front();
    r.hi = pts.front();
    for (const auto& p : pts) {
        m += p.template cast<long double>();
        r.max_abs = std::max(r.max_abs, p.cwiseAbs().maxCoeff());
        r.lo = r.lo.cwiseMin(p);
        r.hi = r.hi.cwiseMax(p);
    }
    m /= n;
    Eigen::Matrix<long double, Dim, Dim> c = Eigen::Matrix<long double, Dim, Dim>::Zero(d, d);
    for (const auto& p : pts) {
        const Eigen::Matrix<long double, Dim, 1> x = p.template cast<long double>() - m;
        c += x * x.transpose();
        r.max_dev = std::max(r.max_dev, static_cast<double>(x.cwiseAbs().maxCoeff()));
    }
    c /= n - 1;
    r.mean = m.template cast<double>();
    r.cov = c.template cast<double>();
    r.reliable = r.mean.allFinite() && r.cov.allFinite() && r.max_abs < overflow_scale;
    return r;
}

// Rounding allowed in a covariance of n points (double, one or two passes): n eps |x|max
// |x - mean|max for the products, plus the square of the mean's own error (n eps |x|max), which
// is all there is when the points coincide.
template <int Dim>
double cov_tol(const reference<Dim>& r, std::size_t n) {
    const double nn = static_cast<double>(n);
    const double e_mean = nn * eps * r.max_abs;
    return 16.0 * nn * eps * r.max_abs * r.max_dev + 16.0 * e_mean * e_mean +
           4.0 * std::numeric_limits<double>::min();
}

// Invariants of any principal_components the library returned.
template <int Dim>
void check_components(const pcaprm::principal_components<Dim>& pc, Eigen::Index d, std::size_t n,
                      const char* which) {
    fuzz::note("checking principal components of ", which);
    FUZZ_CHECK(pc.mean.size() == d && pc.axes.rows() == d && pc.axes.cols() == d &&
                   pc.sigmas.size() == d,
               "pca_result_dimensions");
    FUZZ_CHECK(pc.sample_count == n, "pca_result_sample_count");
    FUZZ_CHECK_MSG(pc.mean.allFinite() && pc.axes.allFinite() && pc.sigmas.allFinite(),
                   "pca_result_not_finite",
                   which << ": mean " << pc.mean.transpose() << " sigmas "
                         << pc.sigmas.transpose());
    FUZZ_CHECK((pc.sigmas.array() >= 0.0).all(), "pca_sigma_negative");
    for (Eigen::Index j = 1; j < d; ++j)
        FUZZ_CHECK_MSG(pc.sigmas[j] <= pc.sigmas[j - 1], "pca_sigmas_not_decreasing",
                       which << ": " << pc.sigmas.transpose());
    const double orth =
        (pc.axes.transpose() * pc.axes - mat<Dim>::Identity(d, d)).cwiseAbs().maxCoeff();
    FUZZ_CHECK_MSG(orth <= 1e-10 * static_cast<double>(d), "pca_axes_not_orthonormal",
                   which << ": |A^T A - I| = " << orth);
}

// mean and covariance of the library (double) against the reference, when it is reliable.
template <int Dim>
void check_against_reference(const vec<Dim>& mean, const std::optional<mat<Dim>>& cov,
                             const reference<Dim>& ref, std::size_t n, const char* which) {
    if (!ref.reliable) return;
    const double nn = static_cast<double>(n);
    const double tol_mean = fuzz::ulp_tol(ref.max_abs, 8.0 * nn);
    const double err_mean = (mean - ref.mean).cwiseAbs().maxCoeff();
    FUZZ_CHECK_MSG(err_mean <= tol_mean, "pca_mean_mismatch",
                   which << ": |mean - ref| = " << err_mean << " > " << tol_mean << "\n mean "
                         << mean.transpose() << "\n ref  " << ref.mean.transpose());
    if (!cov) return;
    const double scale = ref.max_abs * ref.max_dev;
    if (!(scale < 1e300)) return;
    const double tol_cov = cov_tol(ref, n);
    const double err_cov = (*cov - ref.cov).cwiseAbs().maxCoeff();
    FUZZ_CHECK_MSG(err_cov <= tol_cov, "pca_covariance_mismatch",
                   which << ": |cov - ref| = " << err_cov << " > " << tol_cov << "\n cov\n"
                         << *cov << "\n ref\n"
                         << ref.cov);
}

// Box built from a PCA result, then sampled.
template <int Dim>
void check_box(fuzz::input& in, const pcaprm::principal_components<Dim>& pc, Eigen::Index d,
               const char* which) {
    pcaprm::pca_box_options opt;
    opt.half_width_sigmas = in.mostly(0.5, 5.0);
    opt.min_half_width = in.mostly(1e-6, 0.1);
    const bool bad_options = !(opt.half_width_sigmas > 0.0) ||
                             !std::isfinite(opt.half_width_sigmas) || !(opt.min_half_width > 0.0) ||
                             !std::isfinite(opt.min_half_width);
    fuzz::note("pca_box from ", which, ": half_width_sigmas ", opt.half_width_sigmas,
               " min_half_width ", opt.min_half_width);
    std::optional<pcaprm::pca_box<Dim>> box;
    const auto err = fuzz::catch_error([&] { box.emplace(pc, opt); });
    if (bad_options) {
        FUZZ_CHECK_MSG(err.has_value(), "pca_box_accepts_bad_options",
                       "half_width_sigmas " << opt.half_width_sigmas << " min_half_width "
                                            << opt.min_half_width);
        return;
    }
    // The documented half-widths: max(k sigma_j, min_half_width).
    const vec<Dim> h = (opt.half_width_sigmas * pc.sigmas.array()).max(opt.min_half_width).matrix();
    if (err) {
        // Allowed only if the box really is not finite (k sigma or its corners overflow).
        const bool overflow = !(2.0 * h).allFinite() || !(pc.mean + pc.axes * h).allFinite() ||
                              !(pc.mean - pc.axes * h).allFinite();
        FUZZ_CHECK_MSG(overflow && err->code == pcaprm::errc::not_finite, "pca_box_spurious_error",
                       err->what);
        return;
    }
    FUZZ_CHECK(box->centre() == pc.mean, "pca_box_centre");
    FUZZ_CHECK(box->axes() == pc.axes, "pca_box_axes");
    FUZZ_CHECK_MSG(box->half_widths() == h, "pca_box_half_widths",
                   box->half_widths().transpose() << " vs " << h.transpose());
    FUZZ_CHECK_MSG(box->half_widths().allFinite() && (box->half_widths().array() > 0.0).all(),
                   "pca_box_half_widths_not_finite_positive", box->half_widths().transpose());

    std::mt19937_64 rng(in.seed());
    const double scale = box->centre().cwiseAbs().maxCoeff() + box->half_widths().sum();
    // Rounding, plus what the axes' own departure from orthonormality (accepted up to 1e-10 d
    // above) does to A^T A u.
    const double orth =
        (pc.axes.transpose() * pc.axes - mat<Dim>::Identity(d, d)).cwiseAbs().maxCoeff();
    const double tol =
        fuzz::ulp_tol(scale, 8.0 * static_cast<double>(d + 1)) * static_cast<double>(d + 1) +
        orth * box->half_widths().sum();
    for (int i = 0; i < 8; ++i) {
        const auto q = box->sample(rng);
        FUZZ_CHECK(q.has_value(), "pca_box_draw_empty");
        FUZZ_CHECK_MSG(q->allFinite(), "pca_box_draw_not_finite", q->transpose());
        if (box->contains(*q)) continue;
        // Outside by the box's own test: allowed by rounding only.
        const vec<Dim> u = box->axes().transpose() * (*q - box->centre());
        const double out = (u.cwiseAbs() - box->half_widths()).maxCoeff();
        FUZZ_CHECK_MSG(out <= tol, "pca_box_draw_outside",
                       "box coordinates " << u.transpose() << " half-widths "
                                          << box->half_widths().transpose() << " excess " << out
                                          << " > " << tol);
    }
}

template <int Dim>
void run(fuzz::input& in, Eigen::Index d) {
    fuzz::note("Dim ", Dim, " d ", d);
    const std::size_t n = in.in_range<std::size_t>(0, 48);
    // Points: offset + spread * u, with u from number(-1, 1); plus duplicates, collinear points,
    // a wrong-dimension point (dynamic only).
    const double offset_scale = in.flag() ? in.number(-1.0, 1.0) : 0.0;
    const double spread = in.flag() ? in.number(0.0, 2.0) : 1.0;
    vec<Dim> offset(d), dir(d);
    for (Eigen::Index j = 0; j < d; ++j)
        offset[j] = offset_scale * in.number(-1.0, 1.0);
    for (Eigen::Index j = 0; j < d; ++j)
        dir[j] = in.number(-1.0, 1.0);
    std::vector<vec<Dim>> pts;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t kind = in.byte() % 16;
        if (kind == 0 && !pts.empty()) {
            pts.push_back(pts[in.in_range<std::size_t>(0, pts.size() - 1)]);
        } else if (kind == 1) {
            pts.push_back(offset + in.number(-1.0, 1.0) * spread * dir);
        } else if (kind == 2 && Dim == Eigen::Dynamic && in.chance(64)) {
            pts.push_back(vec<Dim>::Zero(d + (in.flag() ? 1 : -1)));
        } else {
            vec<Dim> p(d);
            for (Eigen::Index j = 0; j < d; ++j)
                p[j] = offset[j] + spread * in.number(-1.0, 1.0);
            pts.push_back(p);
        }
    }
    for (const auto& p : pts)
        fuzz::note("  point ", p.transpose());
    const bool finite = all_finite(pts);
    const std::size_t need = std::max<std::size_t>(static_cast<std::size_t>(d), 2);

    // --- batch PCA -----------------------------------------------------------------------
    std::optional<pcaprm::principal_components<Dim>> batch;
    const auto batch_err = fuzz::catch_error([&] { batch.emplace(pcaprm::pca(pts)); });
    // pca(samples) takes the dimension from the first sample: it must refuse an empty or 0-D
    // set, mixed dimensions, fewer than max(d, 2) samples and NaN / Inf.
    const Eigen::Index db = pts.empty() ? d : pts.front().size();
    const bool mixed =
        std::any_of(pts.begin(), pts.end(), [&](const auto& p) { return p.size() != db; });
    const bool batch_must_throw =
        db == 0 || mixed || pts.size() < std::max<std::size_t>(static_cast<std::size_t>(db), 2) ||
        !finite;
    if (batch_must_throw) {
        FUZZ_CHECK_MSG(batch_err.has_value(), "pca_accepts_bad_input",
                       "n " << pts.size() << " d " << db << " finite " << finite
                            << " mixed dimensions " << mixed);
    }

    // The points the running covariance accepts, and their reference moments.
    std::vector<vec<Dim>> good;
    for (const auto& p : pts)
        if (p.size() == d && p.allFinite()) good.push_back(p);
    std::optional<reference<Dim>> ref;
    if (good.size() >= 2) ref = make_reference<Dim>(good, d);

    if (!batch_err) {
        check_components(*batch, db, pts.size(), "batch");
        if (ref && good.size() == pts.size())
            check_against_reference<Dim>(batch->mean, std::nullopt, *ref, good.size(), "batch");
    } else if (!batch_must_throw) {
        FUZZ_CHECK_MSG(batch_err->code == pcaprm::errc::not_finite && ref &&
                           ref->max_abs >= overflow_scale,
                       "pca_spurious_error", batch_err->what);
    }
    if (!batch_err) check_box(in, *batch, db, "batch");

    // --- running covariance, no window, then with one -------------------------------------
    const std::size_t window = in.flag() ? 0 : in.in_range<std::size_t>(1, pts.size() + 3);
    fuzz::note("window ", window);
    pcaprm::incremental_covariance<Dim> acc(static_cast<std::size_t>(d));
    std::optional<pcaprm::incremental_covariance<Dim>> accw;
    const auto werr = fuzz::catch_error([&] { accw.emplace(static_cast<std::size_t>(d), window); });
    if (window == 1) {
        FUZZ_CHECK(werr.has_value(), "incremental_covariance_accepts_window_1");
        accw.reset();
    } else {
        FUZZ_CHECK_MSG(!werr, "incremental_covariance_spurious_error", werr->what);
    }
    if (window == 0) accw.reset(); // the same as acc: nothing more to check

    std::size_t accepted = 0;
    for (const auto& p : pts) {
        const bool bad = p.size() != d || !p.allFinite();
        for (auto* a : {&acc, accw ? &*accw : nullptr}) {
            if (!a) continue;
            const auto before = a->count();
            const auto e = fuzz::catch_error([&] { a->add(p); });
            FUZZ_CHECK_MSG(e.has_value() == bad, "incremental_add_contract",
                           "bad " << bad << " threw " << e.has_value());
            FUZZ_CHECK(a->count() == before + (bad ? 0 : 1), "incremental_add_count");
        }
        accepted += bad ? 0 : 1;
        // While n <= window, the forgetting set is Welford's: bit for bit.
        if (accw && accepted <= window) {
            FUZZ_CHECK(identical(accw->mean(), acc.mean()), "window_differs_before_full");
            if (accepted >= 2) {
                FUZZ_CHECK(identical(accw->covariance(), acc.covariance()),
                           "window_differs_before_full");
            }
        }
    }
    FUZZ_CHECK(acc.count() == good.size(), "incremental_count");

    auto check_running = [&](const pcaprm::incremental_covariance<Dim>& a, const char* which) {
        std::optional<mat<Dim>> cov;
        const auto cerr = fuzz::catch_error([&] { cov.emplace(a.covariance()); });
        FUZZ_CHECK_MSG(cerr.has_value() == (a.count() < 2), "covariance_count_contract",
                       which << " n " << a.count());
        if (cerr) {
            FUZZ_CHECK(cerr->code == pcaprm::errc::too_few_samples, "covariance_error_code");
        }
        if (cov) {
            // Symmetric bit for bit (NaN, after an overflow of huge data, pairs with NaN).
            FUZZ_CHECK(identical(*cov, cov->transpose()), "covariance_not_symmetric");
            if (ref && ref->reliable) {
                FUZZ_CHECK_MSG(a.mean().allFinite() && cov->allFinite(), "covariance_not_finite",
                               which << " mean " << a.mean().transpose() << "\n"
                                     << *cov);
                // Bounded by the points: mean in their box, 0 <= var_j <= range_j^2.
                const double scale = ref->max_abs * ref->max_dev;
                const double tol_m =
                    fuzz::ulp_tol(ref->max_abs, 8.0 * static_cast<double>(a.count()));
                const double tol_c = cov_tol(*ref, a.count());
                FUZZ_CHECK_MSG((a.mean().array() >= ref->lo.array() - tol_m).all() &&
                                   (a.mean().array() <= ref->hi.array() + tol_m).all(),
                               "running_mean_outside_points",
                               which << " mean " << a.mean().transpose() << " box "
                                     << ref->lo.transpose() << " / " << ref->hi.transpose());
                const vec<Dim> range = ref->hi - ref->lo;
                for (Eigen::Index j = 0; j < d; ++j)
                    FUZZ_CHECK_MSG((*cov)(j, j) >= -tol_c &&
                                       (*cov)(j, j) <= range[j] * range[j] * (1.0 + 1e-9) + tol_c,
                                   "running_variance_out_of_range",
                                   which << " var " << (*cov)(j, j) << " range " << range[j]);
                if (scale < 1e300) {
                    Eigen::SelfAdjointEigenSolver<mat<Dim>> es(*cov, Eigen::EigenvaluesOnly);
                    const double lmin = es.eigenvalues().minCoeff();
                    FUZZ_CHECK_MSG(lmin >=
                                       -static_cast<double>(d) * tol_c - 1e3 * eps * cov->norm(),
                                   "running_covariance_not_psd", which << " lambda_min " << lmin);
                }
            }
        }
        // PCA of the running set: same contract as the batch one.
        std::optional<pcaprm::principal_components<Dim>> pc;
        const auto perr = fuzz::catch_error([&] { pc.emplace(pcaprm::pca(a)); });
        if (a.count() < need) {
            FUZZ_CHECK(perr.has_value(), "incremental_pca_accepts_too_few");
            return;
        }
        if (perr) {
            FUZZ_CHECK_MSG(perr->code == pcaprm::errc::not_finite && ref &&
                               ref->max_abs >= overflow_scale,
                           "incremental_pca_spurious_error", perr->what);
            return;
        }
        check_components(*pc, d, a.count(), which);
        if (a.window() == 0 && ref) {
            check_against_reference<Dim>(pc->mean, cov, *ref, a.count(), which);
            // Eigenvalues move by at most the covariance error (Weyl), plus the solver's error.
            if (ref->reliable && batch && good.size() == pts.size()) {
                const double scale = ref->max_abs * ref->max_dev;
                if (scale < 1e300) {
                    const double tol = static_cast<double>(d) * (2.0 * cov_tol(*ref, a.count()) +
                                                                 64.0 * eps * ref->cov.norm());
                    const vec<Dim> dv =
                        (pc->sigmas.array().square() - batch->sigmas.array().square()).matrix();
                    FUZZ_CHECK_MSG(dv.cwiseAbs().maxCoeff() <= tol, "pca_variances_mismatch",
                                   "incremental " << pc->sigmas.transpose() << " batch "
                                                  << batch->sigmas.transpose() << " tol " << tol);
                }
            }
        }
        check_box(in, *pc, d, which);
    };
    check_running(acc, "incremental");
    if (accw) check_running(*accw, "incremental+window");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run(data, size, [](fuzz::input& in) {
        switch (in.byte() % 4) {
        case 0:
        case 1:
            run<Eigen::Dynamic>(in, in.in_range<Eigen::Index>(1, 6));
            break;
        case 2:
            run<2>(in, 2);
            break;
        default:
            run<3>(in, 3);
            break;
        }
    });
}
