// Fuzz target: differential test of pcaprm::nanoflann_index<Q> against
// pcaprm::brute_force_index<Q>, and of both against a direct model (a vector of points).
//
// Input: Q (Eigen::VectorXd of dimension 1..5, Eigen::Vector2d or Eigen::Vector3d), then up to 80
// operations: add(p), k_nearest(q, k), within_radius(q, r). Coordinates are mostly on a grid of
// halves (many exact ties and duplicates), sometimes any double (NaN, Inf, huge, tiny); radii are
// often exactly the distance to a stored point (or one ulp off it), 0, +inf, negative or NaN.
//
// The contract (include/pcaprm/neighbors/neighbor_index.hpp, docs/errors.md):
//  * add and every query throw pcaprm::error for a point of the wrong dimension, with NaN / Inf
//    or with a coordinate above max_index_coordinate = 1e150 in magnitude; within_radius throws
//    for r < 0 or NaN; an add that throws adds nothing;
//  * otherwise: ids are insertion indices; the distance of a neighbour is (q - p).norm();
//    k_nearest returns the min(k, n) smallest by (distance, id); within_radius returns every point
//    with distance <= r (inclusive; r = +inf means all), sorted by (distance, id).
// Both indices must throw in exactly the cases above and otherwise return identical vectors.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <pcaprm/neighbors/brute_force_index.hpp>
#include <pcaprm/neighbors/nanoflann_index.hpp>
#include <pcaprm/neighbors/neighbor_index.hpp>

#include "fuzz_input.hpp"

namespace {

using pcaprm::neighbor;

template <class Q>
struct model {
    std::vector<Q> points;

    [[nodiscard]] std::vector<neighbor> all(const Q& q) const {
        std::vector<neighbor> out;
        for (std::size_t i = 0; i < points.size(); ++i)
            out.push_back({i, (q - points[i]).norm()});
        std::sort(out.begin(), out.end(), [](const neighbor& a, const neighbor& b) {
            return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
        });
        return out;
    }
    // A finite query whose squared distance to some stored point overflows or comes near
    // DBL_MAX (a coordinate difference above 1e150): (q - p).norm() is inf or nanoflann's
    // squared sums (kd-tree bounds included) may overflow.
    [[nodiscard]] bool overflows(const Q& q) const {
        return std::any_of(points.begin(), points.end(),
                           [&](const Q& p) { return !((q - p).cwiseAbs().maxCoeff() <= 1e150); });
    }
    [[nodiscard]] std::vector<neighbor> k_nearest(const Q& q, std::size_t k) const {
        auto out = all(q);
        if (out.size() > k) out.resize(k);
        return out;
    }
    [[nodiscard]] std::vector<neighbor> within_radius(const Q& q, double r) const {
        auto out = all(q);
        out.erase(std::remove_if(out.begin(), out.end(),
                                 [r](const neighbor& n) { return !(n.distance <= r); }),
                  out.end());
        return out;
    }
};

std::string show(const std::vector<neighbor>& v) {
    std::ostringstream os;
    os.precision(17);
    os << "[";
    for (const auto& n : v)
        os << " (" << n.id << ", " << n.distance << ")";
    os << " ]";
    return os.str();
}

template <class Q>
std::string show(const Q& q) {
    std::ostringstream os;
    os.precision(17);
    os << "(" << q.transpose() << ")";
    return os.str();
}

double coordinate(fuzz::input& in) {
    switch (in.byte() % 8) {
    case 5:
    case 6:
        return in.number(-4.0, 4.0);
    case 7:
        return in.real(-4.0, 4.0);
    default:
        return 0.5 * static_cast<double>(static_cast<int>(in.byte() % 17) - 8);
    }
}

// A point or query: on the grid, a stored point, a stored point one ulp away, any double, or (for
// a dynamic Q) the wrong dimension.
template <class Q>
Q make_point(fuzz::input& in, Eigen::Index dim, const model<Q>& m) {
    const std::uint8_t kind = in.byte() % 16;
    if ((kind == 0 || kind == 1) && !m.points.empty())
        return m.points[in.in_range<std::size_t>(0, m.points.size() - 1)];
    if (kind == 2 && !m.points.empty()) {
        Q q = m.points[in.in_range<std::size_t>(0, m.points.size() - 1)];
        const auto j = in.in_range<Eigen::Index>(0, dim - 1);
        q[j] = std::nextafter(q[j], in.flag() ? 1e300 : -1e300);
        return q;
    }
    Eigen::Index size = dim;
    if constexpr (Q::RowsAtCompileTime == Eigen::Dynamic)
        if (kind == 3) size = in.in_range<Eigen::Index>(0, dim + 1);
    Q q(size);
    for (Eigen::Index j = 0; j < size; ++j)
        q[j] = coordinate(in);
    return q;
}

template <class Q>
double make_radius(fuzz::input& in, const Q& q, const model<Q>& m) {
    const std::uint8_t kind = in.byte() % 8;
    const bool comparable =
        q.size() == static_cast<Eigen::Index>(m.points.empty() ? -1 : m.points[0].size());
    if (kind <= 3 && comparable) {
        const double d = (q - m.points[in.in_range<std::size_t>(0, m.points.size() - 1)]).norm();
        if (kind == 3) return std::nextafter(d, in.flag() ? 1e300 : -1e300);
        return d;
    }
    switch (kind) {
    case 4:
        return std::sqrt(static_cast<double>(in.byte() % 40));
    case 5:
        return in.number(-1.0, 6.0);
    case 6:
        return 0.0;
    default:
        return std::numeric_limits<double>::infinity();
    }
}

std::size_t make_k(fuzz::input& in) {
    switch (in.byte() % 8) {
    case 6:
        return in.in_range<std::size_t>(0, 100);
    case 7:
        return in.flag() ? std::numeric_limits<std::size_t>::max() : in.u64();
    default:
        return in.in_range<std::size_t>(0, 12);
    }
}

template <class Q>
void run(fuzz::input& in, Eigen::Index dim) {
    fuzz::note("Q rows ", Q::RowsAtCompileTime, " dim ", dim);
    pcaprm::nanoflann_index<Q> kd(static_cast<std::size_t>(dim));
    pcaprm::brute_force_index<Q> bf(static_cast<std::size_t>(dim));
    model<Q> m;
    std::vector<neighbor> a, b;
    const int ops = in.in_range(1, 80);
    for (int op = 0; op < ops && !in.empty(); ++op) {
        const std::uint8_t kind = in.byte() % 8;
        const Q q = make_point(in, dim, m);
        // Refused: a wrong dimension, NaN / Inf, a coordinate above max_index_coordinate (1e150).
        const bool bad_point =
            q.size() != dim || !q.allFinite() ||
            (q.size() > 0 && !(q.cwiseAbs().maxCoeff() <= pcaprm::max_index_coordinate));
        if (kind < 4 && m.points.size() < 80) {
            fuzz::note("add ", show(q));
            std::size_t ia = 0, ib = 0;
            const auto ea = fuzz::catch_error([&] { ia = kd.add(q); });
            const auto eb = fuzz::catch_error([&] { ib = bf.add(q); });
            FUZZ_CHECK_MSG(ea.has_value() == bad_point, "nanoflann_add_contract",
                           "bad point " << bad_point << ", threw " << ea.has_value());
            FUZZ_CHECK_MSG(eb.has_value() == bad_point, "brute_force_add_contract",
                           "bad point " << bad_point << ", threw " << eb.has_value());
            if (!bad_point) {
                FUZZ_CHECK_MSG(ia == m.points.size() && ib == m.points.size(), "add_id",
                               "nanoflann " << ia << " brute force " << ib << " expected "
                                            << m.points.size());
                m.points.push_back(q);
            }
            FUZZ_CHECK(kd.size() == m.points.size() && bf.size() == m.points.size(), "index_size");
        } else if (kind < 6) {
            const std::size_t k = make_k(in);
            fuzz::note("k_nearest ", show(q), " k ", k);
            const auto ea = fuzz::catch_error([&] { kd.k_nearest(q, k, a); });
            const auto eb = fuzz::catch_error([&] { bf.k_nearest(q, k, b); });
            FUZZ_CHECK_MSG(ea.has_value() == bad_point, "nanoflann_query_contract",
                           "bad query " << bad_point << ", threw " << ea.has_value());
            FUZZ_CHECK_MSG(eb.has_value() == bad_point, "brute_force_query_contract",
                           "bad query " << bad_point << ", threw " << eb.has_value());
            if (bad_point) continue;
            const auto expected = m.k_nearest(q, k);
            FUZZ_CHECK_MSG(
                a == b || !m.overflows(q), "distance_overflow_k_nearest",
                "finite points whose squared distance overflows or nears DBL_MAX\n     nanoflann   "
                    << show(a) << "\n     brute force " << show(b));
            FUZZ_CHECK_MSG(a == b, "k_nearest_nanoflann_vs_brute_force",
                           "nanoflann   " << show(a) << "\n     brute force " << show(b)
                                          << "\n     model       " << show(expected));
            FUZZ_CHECK_MSG(a == expected, "k_nearest_nanoflann_vs_model",
                           "index " << show(a) << "\n     model " << show(expected));
            FUZZ_CHECK_MSG(b == expected, "k_nearest_brute_force_vs_model",
                           "index " << show(b) << "\n     model " << show(expected));
        } else {
            const double r = make_radius(in, q, m);
            fuzz::note("within_radius ", show(q), " r ", r);
            const bool bad = bad_point || std::isnan(r) || r < 0.0;
            const auto ea = fuzz::catch_error([&] { kd.within_radius(q, r, a); });
            const auto eb = fuzz::catch_error([&] { bf.within_radius(q, r, b); });
            FUZZ_CHECK_MSG(ea.has_value() == bad, "nanoflann_query_contract",
                           "bad query " << bad_point << " r " << r << ", threw " << ea.has_value());
            FUZZ_CHECK_MSG(eb.has_value() == bad, "brute_force_query_contract",
                           "bad query " << bad_point << " r " << r << ", threw " << eb.has_value());
            if (bad) continue;
            const auto expected = m.within_radius(q, r);
            FUZZ_CHECK_MSG(
                a == b || !m.overflows(q), "distance_overflow_within_radius",
                "finite points whose squared distance overflows or nears DBL_MAX\n     nanoflann   "
                    << show(a) << "\n     brute force " << show(b));
            FUZZ_CHECK_MSG(a == b, "within_radius_nanoflann_vs_brute_force",
                           "nanoflann   " << show(a) << "\n     brute force " << show(b)
                                          << "\n     model       " << show(expected));
            FUZZ_CHECK_MSG(a == expected, "within_radius_nanoflann_vs_model",
                           "index " << show(a) << "\n     model " << show(expected));
            FUZZ_CHECK_MSG(b == expected, "within_radius_brute_force_vs_model",
                           "index " << show(b) << "\n     model " << show(expected));
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run(data, size, [](fuzz::input& in) {
        switch (in.byte() % 4) {
        case 0:
            run<Eigen::VectorXd>(in, in.in_range<Eigen::Index>(1, 5));
            break;
        case 1:
            run<Eigen::Vector2d>(in, 2);
            break;
        default:
            run<Eigen::Vector3d>(in, 3);
            break;
        }
    });
}
