// Sampling uniformity in regions, bisection order, the motion validator.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include <pcaprm/pcaprm.hpp>

using namespace pcaprm;

TEST_CASE("the oriented PCA box is sampled uniformly (moments in box coordinates)") {
    std::mt19937_64 rng(11);
    Eigen::Matrix3d m;
    for (int i = 0; i < 9; ++i)
        m.data()[i] = standard_normal(rng);
    const Eigen::Matrix3d axes = Eigen::HouseholderQR<Eigen::Matrix3d>(m).householderQ();
    const Eigen::Vector3d centre(0.2, 0.5, -0.3), hw(0.3, 0.1, 0.02);
    const pca_box<3> box(centre, axes, hw);
    const int n = 200000;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero(), var = Eigen::Vector3d::Zero();
    double cross = 0.0;
    int inside = 0;
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d q = *box.sample(rng);
        inside += box.contains(q);
        const Eigen::Vector3d u = axes.transpose() * (q - centre); // box coordinates
        mean += u;
        var += u.cwiseAbs2();
        cross += u[0] * u[1] / (hw[0] * hw[1]);
    }
    mean /= n;
    var /= n;
    CHECK(inside == n);
    for (int j = 0; j < 3; ++j) {
        // U(-h, h): mean 0 (std h/sqrt(3n)), variance h^2/3.
        CHECK(std::abs(mean[j]) < 4.0 * hw[j] / std::sqrt(3.0 * n));
        CHECK(var[j] == doctest::Approx(hw[j] * hw[j] / 3.0).epsilon(0.01));
    }
    CHECK(std::abs(cross / n) < 0.01);
}

TEST_CASE("projected ball: draws inside, radial law r^k of a uniform k-ball") {
    std::mt19937_64 rng(12);
    const Eigen::Matrix<double, 6, 1> c = Eigen::Matrix<double, 6, 1>::Constant(0.5);
    const projected_ball<Eigen::Matrix<double, 6, 1>> ball(c, 0.2);
    int inner = 0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        const auto q = *ball.sample(rng);
        REQUIRE(ball.contains(q));
        inner += (q - c).norm() < 0.1;
    }
    CHECK(double(inner) / n == doctest::Approx(std::pow(0.5, 6)).epsilon(0.1)); // 1/64
}

namespace {
// pos(c) = first two coordinates; lift fills the third from the centre configuration.
struct first_two {
    Eigen::Vector2d operator()(const Eigen::Vector3d& q) const { return q.head<2>(); }
};
struct keep_z {
    template <class G>
    std::optional<Eigen::Vector3d> operator()(const Eigen::Vector2d& p, const Eigen::Vector3d& c,
                                              G&) const {
        return Eigen::Vector3d(p.x(), p.y(), c.z());
    }
};
} // namespace

TEST_CASE("projected ball through a projection: membership uses pos(c)") {
    std::mt19937_64 rng(1);
    const projected_ball<Eigen::Vector3d, first_two, keep_z> ball(Eigen::Vector3d(0.5, 0.5, 0.9),
                                                                  0.1);
    CHECK(ball.contains(Eigen::Vector3d(0.55, 0.5, -7.0))); // z is ignored by pos
    CHECK_FALSE(ball.contains(Eigen::Vector3d(0.65, 0.5, 0.9)));
    for (int i = 0; i < 1000; ++i) {
        const auto q = *ball.sample(rng);
        CHECK(q.z() == 0.9);
        CHECK(ball.contains(q));
    }
}

TEST_CASE("bisection order visits every interior index once, midpoint first") {
    for (std::uint64_t n : {2u, 3u, 7u, 8u, 9u, 100u, 1025u}) {
        std::vector<std::uint64_t> order;
        CHECK(for_each_bisection_index(n, [&](std::uint64_t i) {
            order.push_back(i);
            return true;
        }));
        std::set<std::uint64_t> unique(order.begin(), order.end());
        CHECK(order.size() == n - 1);
        CHECK(unique.size() == n - 1);
        CHECK(*unique.begin() == 1);
        CHECK(*unique.rbegin() == n - 1);
        // The first index is within a factor 2 of the midpoint's level: it halves the segment.
        CHECK(order.front() * 4 >= n);
        CHECK(order.front() * 4 <= 3 * n + 4);
    }
    int visited = 0;
    CHECK_FALSE(for_each_bisection_index(16, [&](std::uint64_t) { return ++visited < 3; }));
    CHECK(visited == 3);
}

namespace {
// Free except a thin wall x in [0.5, 0.5 + thickness].
struct thin_wall {
    double thickness;
    int calls = 0;
    bool is_valid(const Eigen::Vector2d& q) {
        ++calls;
        return !(q.x() >= 0.5 && q.x() <= 0.5 + thickness);
    }
};
} // namespace

TEST_CASE("discrete motion validator finds obstacles thicker than its resolution") {
    const auto space = box_space<2>::unit_cube();
    thin_wall wall{0.011};
    discrete_motion_validator mv(space, wall, 0.01);
    CHECK_FALSE(mv.is_valid(Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.9, 0.7)));
    CHECK(mv.is_valid(Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(0.45, 0.9)));
    // A free segment of length L is checked at ceil(L / resolution) - 1 interior points.
    wall.calls = 0;
    const Eigen::Vector2d a(0.0, 0.0), b(0.3, 0.4); // length 0.5
    CHECK(mv.is_valid(a, b));
    CHECK(wall.calls == 49);
    CHECK(mv.motions() == 3);
    // The midpoint is checked first: a wall at the middle costs one check.
    wall.calls = 0;
    CHECK_FALSE(mv.is_valid(Eigen::Vector2d(0.3, 0.5), Eigen::Vector2d(0.71, 0.5)));
    CHECK(wall.calls == 1);
}
