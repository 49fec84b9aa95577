// nanoflann's dynamic kd-tree gives the same neighbours as brute force, 2-D and 11-D.
#include <doctest/doctest.h>

#include <random>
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
