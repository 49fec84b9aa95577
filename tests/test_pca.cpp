// PCA on analytic cases, incremental == batch, the PCA box, dimension reduction.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <pcaprm/pcaprm.hpp>

using namespace pcaprm;

TEST_CASE("PCA of points on an oriented ellipse gives its axes and sigmas") {
    // Evenly spaced angles on x = a cos t, y = b sin t, rotated by 30 deg and shifted: the sample
    // covariance is R diag(a^2/2, b^2/2) R^T * N/(N-1) exactly.
    const double a = 3.0, b = 1.0, theta = std::numbers::pi / 6.0;
    const Eigen::Vector2d centre(0.4, -1.2);
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(theta).toRotationMatrix();
    const int n = 3600;
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i < n; ++i) {
        const double t = 2.0 * std::numbers::pi * i / n;
        pts.push_back(centre + rot * Eigen::Vector2d(a * std::cos(t), b * std::sin(t)));
    }
    const auto pc = pca(pts);
    const double scale = std::sqrt(double(n) / (n - 1));
    CHECK(pc.mean.isApprox(centre, 1e-12));
    CHECK(pc.sigmas[0] == doctest::Approx(a / std::sqrt(2.0) * scale).epsilon(1e-12));
    CHECK(pc.sigmas[1] == doctest::Approx(b / std::sqrt(2.0) * scale).epsilon(1e-12));
    CHECK(std::abs(pc.axes.col(0).dot(rot.col(0))) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(std::abs(pc.axes.col(1).dot(rot.col(1))) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK((pc.axes.transpose() * pc.axes).isIdentity(1e-12));
}

TEST_CASE("PCA recovers a known 11-D covariance from Gaussian samples") {
    std::mt19937_64 rng(42);
    Eigen::Matrix<double, 11, 11> m;
    for (int i = 0; i < m.size(); ++i)
        m.data()[i] = standard_normal(rng);
    const Eigen::Matrix<double, 11, 11> rot =
        Eigen::HouseholderQR<Eigen::Matrix<double, 11, 11>>(m).householderQ();
    Eigen::Matrix<double, 11, 1> sig;
    for (int i = 0; i < 11; ++i)
        sig[i] = 2.0 / (1.0 + i); // 2, 1, 0.67, ... distinct
    incremental_covariance<11> acc;
    for (int s = 0; s < 200000; ++s) {
        Eigen::Matrix<double, 11, 1> z;
        fill_standard_normal(z, rng);
        acc.add(rot * sig.cwiseProduct(z));
    }
    const auto pc = pca(acc);
    for (int i = 0; i < 11; ++i) {
        CHECK(pc.sigmas[i] == doctest::Approx(sig[i]).epsilon(0.02));
        CHECK(std::abs(pc.axes.col(i).dot(rot.col(i))) > 0.98);
    }
}

TEST_CASE("incremental covariance equals the batch PCA to 1e-9") {
    std::mt19937_64 rng(3);
    std::vector<Eigen::Matrix<double, 11, 1>> pts;
    incremental_covariance<11> acc;
    for (int s = 0; s < 1000; ++s) {
        Eigen::Matrix<double, 11, 1> x;
        for (int i = 0; i < 11; ++i)
            x[i] = uniform(rng, 0.0, 1.0 + i);
        pts.push_back(x);
        acc.add(x);
    }
    const auto batch = pca(pts);
    const auto inc = pca(acc);
    CHECK((batch.mean - inc.mean).cwiseAbs().maxCoeff() < 1e-9);
    CHECK((batch.sigmas - inc.sigmas).cwiseAbs().maxCoeff() < 1e-9);
    const Eigen::Matrix<double, 11, 11> cb =
        batch.axes * batch.sigmas.cwiseAbs2().asDiagonal() * batch.axes.transpose();
    CHECK((cb - acc.covariance()).cwiseAbs().maxCoeff() < 1e-9);
    acc.clear();
    CHECK(acc.count() == 0);
}

TEST_CASE("pca_box: half-widths are k sigma, degenerate directions get the minimum width") {
    std::mt19937_64 rng(5);
    std::vector<Eigen::Vector3d> plane; // z == 0.3 exactly: zero variance along z
    for (int i = 0; i < 500; ++i)
        plane.emplace_back(uniform01(rng), 2.0 * uniform01(rng), 0.3);
    const auto pc = pca(plane);
    CHECK(pc.sigmas[2] < 1e-12);
    const pca_box<3> paper(pc, {1.5, 1e-3}), code(pc, {3.0, 1e-3});
    CHECK(paper.half_widths()[0] == doctest::Approx(1.5 * pc.sigmas[0]));
    CHECK(code.half_widths()[1] == doctest::Approx(3.0 * pc.sigmas[1]));
    CHECK(paper.half_widths()[2] == doctest::Approx(1e-3));
    CHECK(std::abs(paper.axes().col(2).z()) == doctest::Approx(1.0));
    CHECK(paper.volume() > 0.0);
    CHECK(paper.contains(pc.mean));
    CHECK_FALSE(paper.contains(Eigen::Vector3d(pc.mean + Eigen::Vector3d(0, 0, 0.01))));
}

TEST_CASE("principal_subspace projects and reconstructs; explained variance") {
    // Points in a 2-D plane of R^5: two directions explain everything, reconstruction is exact.
    std::mt19937_64 rng(9);
    Eigen::Matrix<double, 5, 1> u, v, c;
    fill_standard_normal(u, rng);
    fill_standard_normal(v, rng);
    fill_standard_normal(c, rng);
    std::vector<Eigen::Matrix<double, 5, 1>> pts;
    for (int i = 0; i < 300; ++i)
        pts.push_back(c + uniform(rng, -1, 1) * u + uniform(rng, -1, 1) * v);
    const auto pc = pca(pts);
    principal_subspace<5, 2> sub(pc);
    CHECK(sub.explained_variance(pc) == doctest::Approx(1.0).epsilon(1e-9));
    for (const auto& p : pts)
        CHECK((sub.reconstruct(sub.project(p)) - p).norm() < 1e-9);
    principal_subspace<5> one(pc, 1);
    CHECK(one.explained_variance(pc) < 1.0);
    CHECK(one.explained_variance(pc) > 0.3);
    const Eigen::Matrix<double, 5, 1> off = pts[0] + 0.5 * pc.axes.col(4);
    CHECK((sub.reconstruct(sub.project(off)) - pts[0]).norm() < 1e-9); // off-plane part dropped
}

TEST_CASE("forgetting covariance: equal to Welford up to the window, then follows new samples") {
    std::mt19937_64 rng(12);
    std::normal_distribution<double> n01;
    incremental_covariance<3> plain(3), forget(3, 20);
    std::vector<Eigen::Vector3d> xs;
    for (int i = 0; i < 20; ++i) {
        const Eigen::Vector3d x(n01(rng), 2.0 * n01(rng), 0.5 * n01(rng));
        xs.push_back(x);
        plain.add(x);
        forget.add(x);
    }
    CHECK((plain.mean() - forget.mean()).norm() < 1e-12);
    CHECK((plain.covariance() - forget.covariance()).norm() < 1e-12);
    // 200 samples from a shifted, rotated distribution: the forgetting estimate moves there,
    // the plain one stays a mixture.
    for (int i = 0; i < 200; ++i) {
        const Eigen::Vector3d x(10.0 + 0.5 * n01(rng), n01(rng), 3.0 * n01(rng));
        plain.add(x);
        forget.add(x);
    }
    CHECK(std::abs(forget.mean().x() - 10.0) < 0.5);
    CHECK(std::abs(plain.mean().x() - 10.0 * 200.0 / 220.0) < 0.5);
    const Eigen::Matrix3d c = forget.covariance();
    CHECK(c(2, 2) > 3.0); // the new spread along z (variance 9, up to the window's noise)
    CHECK(c(0, 0) < 1.5); // the old mixture's spread along x (variance ~9) is forgotten
    CHECK(plain.covariance()(0, 0) > 5.0);
    CHECK(forget.window() == 20);
    CHECK(forget.count() == 220);
    CHECK_THROWS_AS(incremental_covariance<3>(3, 1), error);
}

TEST_CASE("the PCA sampler stands alone: any predicate, any engine, checked and unchecked draws") {
    using Q = Eigen::Vector3d;
    const auto space = box_space<3>::unit_cube();
    adaptive_pca_sampler<3> vs;
    std::minstd_rand rng(5); // any std::uniform_random_bit_generator
    for (int i = 0; i < 20; ++i)
        vs.add(Q(0.5 + 0.01 * i, 0.5, 0.5 + 0.002 * (i % 3)));
    REQUIRE(vs.ready());
    // A plain lambda as the validity predicate: the free half x < 0.6.
    std::size_t calls = 0;
    auto left_half = [&calls](const Q& q) {
        ++calls;
        return q.x() < 0.6;
    };
    int free = 0, draws_in_box = 0;
    for (int i = 0; i < 500; ++i) {
        if (auto q = vs.sample(space, left_half, rng)) {
            CHECK(q->x() < 0.6); // only valid states come back
            ++free;
        }
        if (auto t = vs.draw(space, rng)) { // unchecked: not counted, in V_S and the bounds
            CHECK(vs.box().contains(*t));
            CHECK(in_bounds(space, *t));
            ++draws_in_box;
        }
    }
    CHECK(calls == 500); // one predicate call per checked draw, none for draw()
    CHECK(free > 100);
    CHECK(free < 500);
    CHECK(draws_in_box == 500);
    // Algorithm 1 with a lambda: the loop counts its own checks against the budget.
    calls = 0;
    const auto got = pca_based_sampling(vs, space, left_half, rng, 300);
    CHECK(calls == 300);
    CHECK(got.size() > 50);
    // Same seed, same draws.
    adaptive_pca_sampler<3> a = vs, b = vs;
    std::minstd_rand r1(9), r2(9);
    for (int i = 0; i < 20; ++i)
        CHECK(*a.draw(space, r1) == *b.draw(space, r2));
}
