// Fuzz target: the samplable regions of include/pcaprm/region/: projected_ball (identity
// projection, and a projection onto the first coordinates with a lift), box_region and pca_box
// (built directly from a centre, axes and half-widths), with parameters from the bytes.
//
// Invariants: construction throws pcaprm::error for bad parameters (NaN / Inf, a radius or a
// half-width <= 0, lower > upper, a region too large for its draws to be finite numbers, a ball
// centre or radius above 1e150, axes that are not orthonormal); otherwise every draw is finite and
// lies in the region: its own contains(), or within rounding of it (a tolerance of a few ulps of
// the region's magnitude). contains() must also accept points well inside (no overflow in its own
// arithmetic).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>

#include <Eigen/Core>
#include <Eigen/QR>

#include <pcaprm/region/box_region.hpp>
#include <pcaprm/region/pca_box.hpp>
#include <pcaprm/region/projected_ball.hpp>

#include "fuzz_input.hpp"

namespace {

constexpr int draws = 12;

// |v| without overflow or underflow (the reference for the balls' contains()).
template <class V>
double safe_norm(const V& v) {
    const double s = v.cwiseAbs().maxCoeff();
    if (!(s > 0.0) || !std::isfinite(s)) return s;
    return s * (v / s).norm();
}

template <int Dim>
using vec = Eigen::Matrix<double, Dim, 1>;

template <int Dim>
vec<Dim> make_vector(fuzz::input& in, Eigen::Index d, double lo, double hi) {
    vec<Dim> v(d);
    for (Eigen::Index j = 0; j < d; ++j)
        v[j] = in.number(lo, hi);
    return v;
}

// pos(c) = the first K coordinates; the lift writes the point into them and keeps the centre's
// other coordinates; it fails (nullopt) with the given probability, as an IK lift may.
template <int K>
struct head_projection {
    template <class Q>
    [[nodiscard]] Eigen::Matrix<double, K, 1> operator()(const Q& q) const {
        return q.template head<K>();
    }
};
template <int K>
struct head_lift {
    double fail_probability = 0.0;
    template <class Q, pcaprm::random_engine Rng>
    [[nodiscard]] std::optional<Q> operator()(const Eigen::Matrix<double, K, 1>& x, const Q& centre,
                                              Rng& rng) const {
        if (pcaprm::uniform01(rng) < fail_probability) return std::nullopt;
        Q q = centre;
        q.template head<K>() = x;
        return q;
    }
};

// --- projected_ball ----------------------------------------------------------------------------
template <class Q, class Ball, class Pos>
void check_ball_draws(const Ball& ball, const Pos& pos, const Q& centre, double r,
                      std::mt19937_64& rng) {
    const auto p = pos(centre).eval();
    FUZZ_CHECK(ball.radius() == r, "ball_radius");
    FUZZ_CHECK(ball.centre() == p, "ball_centre");
    FUZZ_CHECK(ball.contains(centre), "ball_rejects_its_centre");
    const double tol =
        fuzz::ulp_tol(r + p.cwiseAbs().maxCoeff(), 8.0 * static_cast<double>(p.size() + 1));
    for (int i = 0; i < draws; ++i) {
        const auto q = ball.sample(rng);
        if (!q) continue; // a failing lift
        FUZZ_CHECK_MSG(q->size() == centre.size(), "ball_draw_dimension", q->size());
        FUZZ_CHECK_MSG(q->allFinite(), "ball_draw_not_finite", q->transpose());
        const double dist = safe_norm((pos(*q) - p).eval());
        FUZZ_CHECK_MSG(dist <= r + tol, "ball_draw_outside",
                       "distance " << dist << " radius " << r << " tol " << tol);
        // Its own test may differ from the exact one only by rounding.
        if (dist <= r - tol) {
            FUZZ_CHECK_MSG(ball.contains(*q), "ball_contains_rejects_inside_point",
                           "distance " << dist << " radius " << r << " draw " << q->transpose());
        }
        // The projection's other coordinates come from the centre configuration.
        if (p.size() < centre.size()) {
            FUZZ_CHECK(q->tail(centre.size() - p.size()) == centre.tail(centre.size() - p.size()),
                       "ball_lift_changed_other_coordinates");
        }
    }
}

// Refused by projected_ball: NaN / Inf, a radius <= 0, a centre pos(c) or a radius above
// max_ball_extent = 1e150 in magnitude (docs/errors.md: the distances would overflow).
template <class P>
bool bad_ball(const P& p, double r) {
    return !p.allFinite() || !(r > 0.0) || !std::isfinite(r) || !(r <= pcaprm::max_ball_extent) ||
           (p.size() > 0 && !(p.cwiseAbs().maxCoeff() <= pcaprm::max_ball_extent));
}

template <class Q>
void fuzz_ball(fuzz::input& in, Eigen::Index d) {
    const Q centre = make_vector<Q::RowsAtCompileTime>(in, d, -2.0, 2.0);
    const double r = in.number(0.0, 1.5);
    std::mt19937_64 rng(in.seed());
    const bool projected = d >= 2 && in.flag();
    fuzz::note("projected_ball d ", d, " projected ", projected, " centre ", centre.transpose(),
               " radius ", r);
    if (!projected) {
        std::optional<pcaprm::projected_ball<Q>> ball;
        const auto err = fuzz::catch_error([&] { ball.emplace(centre, r); });
        if (bad_ball(centre, r)) {
            FUZZ_CHECK_MSG(err.has_value(), "ball_accepts_bad_parameters", "radius " << r);
            return;
        }
        if (d == 0) { // a 0-D ball: refused, or its draw refuses (it must not loop for ever)
            if (err) return;
            const auto e = fuzz::catch_error([&] { (void)ball->sample(rng); });
            FUZZ_CHECK(e.has_value(), "ball_0d_draw");
            return;
        }
        FUZZ_CHECK_MSG(!err, "ball_spurious_error", err->what);
        check_ball_draws(*ball, pcaprm::identity_projection{}, centre, r, rng);
        return;
    }
    // pos(c) = c.head<2>(), lift into the centre configuration; fails 1/4 of the time.
    using ball_t = pcaprm::projected_ball<Q, head_projection<2>, head_lift<2>>;
    const head_lift<2> lift{in.flag() ? 0.25 : 0.0};
    std::optional<ball_t> ball;
    const auto err =
        fuzz::catch_error([&] { ball.emplace(centre, r, head_projection<2>{}, lift); });
    if (bad_ball(centre.template head<2>().eval(), r)) {
        FUZZ_CHECK_MSG(err.has_value(), "ball_accepts_bad_parameters", "radius " << r);
        return;
    }
    FUZZ_CHECK_MSG(!err, "ball_spurious_error", err->what);
    if (!centre.allFinite()) return; // NaN outside pos(c) is the lift's business, not the ball's
    check_ball_draws(*ball, head_projection<2>{}, centre, r, rng);
}

// --- box_region --------------------------------------------------------------------------------
template <int Dim>
void fuzz_box_region(fuzz::input& in, Eigen::Index d) {
    const vec<Dim> a = make_vector<Dim>(in, d, -2.0, 2.0);
    vec<Dim> b = a;
    for (Eigen::Index j = 0; j < d; ++j) {
        switch (in.byte() % 8) {
        case 0: // a flat coordinate
            break;
        case 1: // anything, maybe below a
            b[j] = in.number(-2.0, 2.0);
            break;
        default:
            b[j] = a[j] + in.number(0.0, 3.0);
        }
    }
    std::mt19937_64 rng(in.seed());
    fuzz::note("box_region d ", d, " lower ", a.transpose(), " upper ", b.transpose());
    std::optional<pcaprm::box_region<Dim>> box;
    const auto err = fuzz::catch_error([&] { box.emplace(a, b); });
    const bool bad =
        !a.allFinite() || !b.allFinite() || !(b.array() >= a.array()).all() || !(b - a).allFinite();
    if (bad) {
        FUZZ_CHECK(err.has_value(), "box_region_accepts_bad_bounds");
        return;
    }
    FUZZ_CHECK_MSG(!err, "box_region_spurious_error", err->what);
    FUZZ_CHECK(box->lower() == a && box->upper() == b, "box_region_bounds");
    for (int i = 0; i < draws; ++i) {
        const auto q = box->sample(rng);
        FUZZ_CHECK(q.has_value(), "box_region_draw_empty");
        FUZZ_CHECK_MSG(q->allFinite(), "box_region_draw_not_finite", q->transpose());
        FUZZ_CHECK_MSG(box->contains(*q), "box_region_draw_outside",
                       "draw " << q->transpose() << " lower " << a.transpose() << " upper "
                               << b.transpose());
    }
}

// --- pca_box -----------------------------------------------------------------------------------
template <int Dim>
void fuzz_pca_box(fuzz::input& in, Eigen::Index d) {
    using mat = Eigen::Matrix<double, Dim, Dim>;
    const vec<Dim> c = make_vector<Dim>(in, d, -2.0, 2.0);
    mat axes = mat::Identity(d, d);
    const std::uint8_t axes_kind = in.byte() % 8;
    if (axes_kind != 0) {
        mat m(d, d);
        for (Eigen::Index i = 0; i < d; ++i)
            for (Eigen::Index j = 0; j < d; ++j)
                m(i, j) = axes_kind == 7 ? in.number(-1.0, 1.0) : in.real(-1.0, 1.0);
        if (axes_kind == 7) {
            axes = m; // raw: usually not orthonormal, maybe not finite
        } else {
            // An orthonormal basis (to rounding) from the QR decomposition of a random matrix;
            // a permutation or sign flips when the matrix is singular.
            Eigen::HouseholderQR<mat> qr(m);
            axes = qr.householderQ();
        }
    }
    vec<Dim> h(d);
    for (Eigen::Index j = 0; j < d; ++j)
        h[j] = in.number(1e-3, 2.0);
    std::mt19937_64 rng(in.seed());
    fuzz::note("pca_box d ", d, " centre ", c.transpose(), " half-widths ", h.transpose(),
               " axes kind ", int(axes_kind), "\n", axes);
    std::optional<pcaprm::pca_box<Dim>> box;
    const auto err = fuzz::catch_error([&] { box.emplace(c, axes, h); });
    const bool bad =
        !c.allFinite() || !axes.allFinite() || !(h.array() > 0.0).all() || !h.allFinite();
    if (bad) {
        FUZZ_CHECK(err.has_value(), "pca_box_accepts_bad_parameters");
        return;
    }
    const double orth = (axes.transpose() * axes - mat::Identity(d, d)).cwiseAbs().maxCoeff();
    if (err) {
        // Allowed: a box whose draws cannot be finite, or axes that are not orthonormal.
        const bool huge =
            !(2.0 * h).allFinite() || !(c.cwiseAbs() + axes.cwiseAbs() * h).allFinite();
        FUZZ_CHECK_MSG((huge && err->code == pcaprm::errc::not_finite) || orth > 1e-9,
                       "pca_box_spurious_error", err->what);
        return;
    }
    FUZZ_CHECK_MSG(orth <= 1e-6, "pca_box_accepts_non_orthonormal_axes",
                   "|A^T A - I| = " << orth
                                    << ": contains() measures A^T (q - c), sample() draws c + A u");
    FUZZ_CHECK(box->centre() == c && box->axes() == axes && box->half_widths() == h,
               "pca_box_members");
    const double scale = c.cwiseAbs().maxCoeff() + h.sum();
    const double tol =
        fuzz::ulp_tol(scale, 8.0 * static_cast<double>(d + 1)) * static_cast<double>(d + 1) +
        orth * h.sum();
    for (int i = 0; i < draws; ++i) {
        const auto q = box->sample(rng);
        FUZZ_CHECK(q.has_value(), "pca_box_draw_empty");
        FUZZ_CHECK_MSG(q->allFinite(), "pca_box_draw_not_finite", q->transpose());
        if (box->contains(*q)) continue;
        const vec<Dim> u = axes.transpose() * (*q - c);
        const double out = (u.cwiseAbs() - h).maxCoeff();
        FUZZ_CHECK_MSG(out <= tol, "pca_box_draw_outside",
                       "box coordinates " << u.transpose() << " excess " << out << " > " << tol);
    }
}

template <int Dim>
void run(fuzz::input& in, Eigen::Index d) {
    switch (in.byte() % 3) {
    case 0:
        fuzz_ball<vec<Dim>>(in, d);
        break;
    case 1:
        fuzz_box_region<Dim>(in, d);
        break;
    default:
        if (d > 0) fuzz_pca_box<Dim>(in, d);
        break;
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run(data, size, [](fuzz::input& in) {
        switch (in.byte() % 4) {
        case 0:
        case 1:
            run<Eigen::Dynamic>(in, in.chance(8) ? 0 : in.in_range<Eigen::Index>(1, 6));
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
