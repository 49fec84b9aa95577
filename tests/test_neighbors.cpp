// nanoflann's dynamic kd-tree gives the same neighbours as brute force, 2-D and 11-D.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <pcaprm/pcaprm.hpp>

using namespace pcaprm;

namespace {
template <int D>
void compare_indices(unsigned seed) {
    using Q = Eigen::Matrix<double, D, 1>;
    std::mt19937_64 rng(seed);
    nanoflann_index<Q> kd;
    brute_force_index<Q> bf;
    std::vector<neighbor> a, b;
    int queries = 0;
    for (int i = 0; i < 3000; ++i) {
        Q q;
        for (int j = 0; j < D; ++j)
            q[j] = uniform01(rng);
        REQUIRE(kd.add(q) == bf.add(q));
        if (i % 97 == 0 || i < 12) {
            Q x;
            for (int j = 0; j < D; ++j)
                x[j] = uniform01(rng);
            for (std::size_t k : {1u, 5u, 10u, 30u}) {
                kd.k_nearest(x, k, a);
                bf.k_nearest(x, k, b);
                REQUIRE(a.size() == b.size());
                for (std::size_t n = 0; n < a.size(); ++n) {
                    CHECK(a[n].id == b[n].id);
                    CHECK(a[n].distance == doctest::Approx(b[n].distance).epsilon(1e-12));
                }
            }
            const double r = D == 2 ? 0.05 : 0.6;
            kd.within_radius(x, r, a);
            bf.within_radius(x, r, b);
            REQUIRE(a.size() == b.size());
            for (std::size_t n = 0; n < a.size(); ++n)
                CHECK(a[n].id == b[n].id);
            ++queries;
        }
    }
    CHECK(kd.size() == 3000);
    CHECK(queries > 40);
}
} // namespace

TEST_CASE("nanoflann == brute force in 2-D") {
    compare_indices<2>(1);
}
TEST_CASE("nanoflann == brute force in 11-D") {
    compare_indices<11>(2);
}
TEST_CASE("nanoflann with a run-time dimension") {
    nanoflann_index<Eigen::VectorXd> kd(4);
    std::vector<neighbor> out;
    kd.k_nearest(Eigen::VectorXd::Zero(4), 3, out);
    CHECK(out.empty());
    kd.add(Eigen::VectorXd::Zero(4));
    kd.add(Eigen::VectorXd::Ones(4));
    kd.k_nearest(Eigen::VectorXd::Constant(4, 0.9), 5, out);
    REQUIRE(out.size() == 2);
    CHECK(out[0].id == 1);
    CHECK(out[0].distance == doctest::Approx(0.2));
    CHECK_THROWS_AS(kd.add(Eigen::VectorXd::Zero(3)), pcaprm::error);
}

namespace {
template <class Q>
void expect_same(const nanoflann_index<Q>& kd, const brute_force_index<Q>& bf, const Q& x,
                 std::size_t k, double r) {
    std::vector<neighbor> a, b;
    kd.k_nearest(x, k, a);
    bf.k_nearest(x, k, b);
    REQUIRE(a == b); // ids and distances bit for bit, ties ordered by id
    kd.within_radius(x, r, a);
    bf.within_radius(x, r, b);
    REQUIRE(a == b);
}
} // namespace

TEST_CASE("nanoflann and brute force agree exactly on a grid with ties and duplicates") {
    using Q = Eigen::Vector3d;
    nanoflann_index<Q> kd;
    brute_force_index<Q> bf;
    // A 6x6x6 integer grid, every point added twice: many exactly equal distances.
    for (int rep = 0; rep < 2; ++rep)
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                for (int l = 0; l < 6; ++l)
                    REQUIRE(kd.add(Q(i, j, l)) == bf.add(Q(i, j, l)));
    std::mt19937_64 rng(3);
    int cases = 0;
    for (int t = 0; t < 300; ++t) {
        // Queries on grid points and half-way points: ties at every k and at radius r.
        Q x;
        for (int j = 0; j < 3; ++j)
            x[j] = 0.5 * static_cast<double>(std::uniform_int_distribution<int>(0, 10)(rng));
        const std::size_t k = std::uniform_int_distribution<std::size_t>(1, 40)(rng);
        const double r =
            std::sqrt(static_cast<double>(std::uniform_int_distribution<int>(0, 12)(rng)));
        expect_same(kd, bf, x, k, r);
        ++cases;
    }
    CHECK(cases == 300);
}

TEST_CASE("within_radius is inclusive in both indices; r = 0 finds the point itself") {
    nanoflann_index<Eigen::Vector2d> kd;
    brute_force_index<Eigen::Vector2d> bf;
    kd.add({0.0, 0.0});
    kd.add({3.0, 4.0}); // at distance exactly 5
    bf.add({0.0, 0.0});
    bf.add({3.0, 4.0});
    std::vector<neighbor> a, b;
    kd.within_radius({0.0, 0.0}, 5.0, a);
    bf.within_radius({0.0, 0.0}, 5.0, b);
    CHECK(a.size() == 2);
    CHECK(a == b);
    kd.within_radius({3.0, 4.0}, 0.0, a);
    REQUIRE(a.size() == 1);
    CHECK(a[0].id == 1);
    kd.within_radius({0.0, 0.0}, std::nextafter(5.0, 0.0), a);
    CHECK(a.size() == 1);
    kd.within_radius({0.0, 0.0}, std::numeric_limits<double>::infinity(), a);
    CHECK(a.size() == 2);
}

TEST_CASE("both indices refuse a wrong dimension, NaN and a negative radius") {
    using X = Eigen::VectorXd;
    nanoflann_index<X> kd(3);
    brute_force_index<X> bf(3);
    kd.add(X::Zero(3));
    bf.add(X::Zero(3));
    std::vector<neighbor> out;
    const X nan_point = X::Constant(3, std::nan(""));
    for (const auto& c : std::vector<std::pair<std::string, std::function<void()>>>{
             {"kd k_nearest 2-D", [&] { kd.k_nearest(X::Zero(2), 1, out); }},
             {"bf k_nearest 2-D", [&] { bf.k_nearest(X::Zero(2), 1, out); }},
             {"kd within_radius 4-D", [&] { kd.within_radius(X::Zero(4), 1.0, out); }},
             {"bf within_radius 4-D", [&] { bf.within_radius(X::Zero(4), 1.0, out); }},
             {"kd add NaN", [&] { (void)kd.add(nan_point); }},
             {"bf add NaN", [&] { (void)bf.add(nan_point); }},
             {"kd query NaN", [&] { kd.k_nearest(nan_point, 1, out); }},
             {"bf query NaN", [&] { bf.within_radius(nan_point, 1.0, out); }},
             {"kd r < 0", [&] { kd.within_radius(X::Zero(3), -1.0, out); }},
             {"bf r < 0", [&] { bf.within_radius(X::Zero(3), -1.0, out); }},
             {"kd r NaN", [&] { kd.within_radius(X::Zero(3), std::nan(""), out); }},
         }) {
        const std::string& name = c.first;
        CAPTURE(name);
        CHECK_THROWS_AS(c.second(), pcaprm::error);
    }
    CHECK(kd.size() == 1);
    CHECK(bf.size() == 1);
    CHECK_THROWS_AS((brute_force_index<Eigen::Vector3d>(4)), pcaprm::error);
}
