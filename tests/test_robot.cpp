// Kinematics of the TX90 + SAH hand-arm system: forward kinematics against independently derived
// cross-check values, closed-form IK round trips on every branch, and the hand control mapping.
#include "pcaprm/robots/tx90_sah/model.hpp"
#include "pcaprm/robots/tx90_sah/sah.hpp"
#include "pcaprm/robots/tx90_sah/tx90.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>

namespace {

using pcaprm::robots::tx90_sah;
namespace tx90 = pcaprm::robots::tx90;
namespace sah = pcaprm::robots::sah;

constexpr double deg = std::numbers::pi / 180.0;
constexpr double mm = 1e-3;
// Reference values are rounded to 0.1 (mm or deg).
constexpr double tol_mm = 0.15 * mm;
constexpr double tol_deg = 0.15 * deg;

static_assert(noexcept(std::declval<const tx90_sah&>().link_frames(
    std::declval<const tx90_sah::configuration&>(), std::declval<tx90_sah::frames_type&>())));
static_assert(tx90_sah::dimension == 11 && tx90_sah::link_count == 23);
static_assert(tx90::branch::from_index(5).index() == 5);

tx90_sah::configuration controls(std::array<double, 11> v) {
    tx90_sah::configuration c;
    for (int i = 0; i < 11; ++i)
        c(i) = v[static_cast<std::size_t>(i)];
    return c;
}

Eigen::Vector3d millimetres(double x, double y, double z) {
    return Eigen::Vector3d(x, y, z) * mm;
}

double wrapped_difference(double a, double b) {
    return std::abs(std::remainder(a - b, 2 * std::numbers::pi));
}

// Largest position [m] and rotation (Frobenius) difference of two poses.
std::pair<double, double> pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return {(a.translation() - b.translation()).norm(), (a.linear() - b.linear()).norm()};
}

// Task A of the paper (T-object in the shelf), goal query.
const tx90_sah t_robot = tx90_sah::placed_at(-318.5 * mm, 425.1 * mm);
const auto t_goal = controls({0.274, 0.591, 0.797, 0.487, 0.333, 0.668, 0.4, 0.851, 0.743, 1, 0.5});

} // namespace

TEST_CASE("TX90+SAH FK matches the cross-check values at the T-object goal") {
    const tx90::vector6 q = tx90_sah::arm_joints(t_goal);
    const std::array<double, 6> arm_deg{-81.4, 34.0, 86.1, -7.0, -30.1, 90.7};
    double worst_deg = 0;
    for (int i = 0; i < 6; ++i)
        worst_deg =
            std::max(worst_deg, std::abs(q(i) - arm_deg[static_cast<std::size_t>(i)] * deg));

    const sah::joints h = tx90_sah::hand_joints(t_goal);
    // Thumb, then Base, Prox, Med (= Dist) of Thumb, Index, Mid, Ring.
    const std::array<double, 13> hand_deg{-71.5, 1.6,   4.0,   -33.0, 8.2,   -51.2, -47.8,
                                          0.0,   -60.2, -49.0, -3.2,  -64.6, -44.2};
    worst_deg = std::max(worst_deg, std::abs(h(0) - hand_deg[0] * deg));
    for (std::size_t f = 0; f < 4; ++f) {
        const auto j = static_cast<Eigen::Index>(1 + 4 * f);
        for (std::size_t p = 0; p < 3; ++p)
            worst_deg = std::max(worst_deg, std::abs(h(j + static_cast<Eigen::Index>(p)) -
                                                     hand_deg[1 + 3 * f + p] * deg));
        CHECK(h(j + 3) == h(j + 2));
    }
    MESSAGE("T-object goal: worst joint error " << worst_deg / deg << " deg");
    CHECK(worst_deg < tol_deg);

    tx90_sah::frames_type frames;
    t_robot.link_frames(t_goal, frames);
    CHECK((frames[5].matrix() - t_robot.flange_pose(t_goal).matrix()).norm() < 1e-15);
    CHECK((t_robot.flange_position(t_goal) - frames[5].translation()).norm() < 1e-15);

    // Joint origins in world, indexed into link_frames.
    struct origin {
        std::size_t link;
        Eigen::Vector3d p;
    };
    const std::array<origin, 13> origins{{
        {5, millimetres(-487.4, 1163.2, 616.6)},      // flange
        {6 + 5, millimetres(-517.5, 1305.6, 656.4)},  // Index-Base
        {6 + 7, millimetres(-577.4, 1335.9, 646.7)},  // Index-Med
        {6 + 8, millimetres(-605.3, 1325.1, 644.5)},  // Index-Dist
        {6 + 9, millimetres(-514.8, 1310.8, 616.4)},  // Mid-Base
        {6 + 11, millimetres(-579.2, 1331.4, 610.7)}, // Mid-Med
        {6 + 12, millimetres(-604.7, 1315.9, 608.1)}, // Mid-Dist
        {6 + 13, millimetres(-510.2, 1306.9, 576.4)}, // Ring-Base
        {6 + 15, millimetres(-576.0, 1322.4, 571.2)}, // Ring-Med
        {6 + 16, millimetres(-601.5, 1306.9, 568.4)}, // Ring-Dist
        {6 + 1, millimetres(-588.8, 1240.8, 669.0)},  // Thumb-Base
        {6 + 3, millimetres(-640.1, 1283.6, 680.4)},  // Thumb-Med
        {6 + 4, millimetres(-649.2, 1312.2, 681.7)},  // Thumb-Dist
    }};
    double worst = 0;
    for (const origin& o : origins) {
        const double e = (frames[o.link].translation() - o.p).norm();
        worst = std::max(worst, e);
        CHECK_MESSAGE(e < tol_mm * std::sqrt(3.0),
                      "link " << o.link << " off by " << e / mm << " mm");
    }
    MESSAGE("T-object goal: worst joint-origin error " << worst / mm << " mm");
    const Eigen::Vector3d z = frames[5].linear().col(2);
    CHECK((z - Eigen::Vector3d(-0.211, 0.978, -0.004)).norm() < 1.5e-3);

    // The Prox joint shares its origin with Base; Med lies 67.8 mm from it, Dist 30 mm further.
    for (std::size_t j = 1; j < 17; j += 4) {
        CHECK((frames[6 + j].translation() - frames[7 + j].translation()).norm() < 1e-12);
        CHECK((frames[8 + j].translation() - frames[7 + j].translation()).norm() ==
              doctest::Approx(0.0678).epsilon(1e-12));
        CHECK((frames[9 + j].translation() - frames[8 + j].translation()).norm() ==
              doctest::Approx(0.030).epsilon(1e-12));
    }
}

TEST_CASE("TX90 flange positions of the two tasks' queries") {
    const tx90_sah can_robot = tx90_sah::placed_at(-200.5 * mm, 230.1 * mm);
    struct query {
        const tx90_sah* robot;
        tx90_sah::configuration c;
        Eigen::Vector3d flange;
    };
    const std::array<query, 4> queries{{
        {&t_robot, controls({0.256, 0.333, 0.969, 0.462, 0.467, 0.703, 0.708, 0.5, 0, 0.5, 0.5}),
         millimetres(-377.6, 731.9, 731.3)},
        {&t_robot, t_goal, millimetres(-487.4, 1163.2, 616.6)},
        {&can_robot, controls({0.373, 0.359, 0.969, 0.332, 0.6, 0.837, 1.0, 0.5, 0, 0.698, 0.881}),
         millimetres(-416.0, 467.6, 709.6)},
        {&can_robot,
         controls({0.271, 0.597, 0.81, 0.477, 0.304, 0.688, 0.285, 0.589, 0.302, 0.892, 0.529}),
         millimetres(-360.7, 958.0, 578.2)},
    }};
    double worst = 0;
    for (const query& qr : queries) {
        const double e = (qr.robot->flange_position(qr.c) - qr.flange).norm();
        worst = std::max(worst, e);
        CHECK(e < tol_mm * std::sqrt(3.0));
    }
    MESSAGE("task queries: worst flange error " << worst / mm << " mm");
    CHECK((t_robot.flange_position(queries[0].c) - t_robot.flange_position(t_goal)).norm() ==
          doctest::Approx(0.4595).epsilon(0.15e-3 / 0.4595));

    const tx90::vector6 q = tx90_sah::arm_joints(queries[3].c);
    const std::array<double, 6> can_goal_deg{-82.4, 35.7, 89.9, -12.4, -37.5, 101.5};
    for (int i = 0; i < 6; ++i)
        CHECK(std::abs(q(i) - can_goal_deg[static_cast<std::size_t>(i)] * deg) < tol_deg);
}

TEST_CASE("TX90 IK: FK round trip on every branch and branch recovery, 10,000 random poses") {
    std::mt19937_64 rng(20130501);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Eigen::Isometry3d& base = t_robot.base;
    constexpr int samples = 10000;
    int skipped = 0, round_trips = 0, out_of_limits = 0, unreachable = 0;
    double worst_pos = 0, worst_rot = 0, worst_q = 0;
    for (int s = 0; s < samples; ++s) {
        tx90::vector6 q;
        for (std::size_t i = 0; i < 6; ++i)
            q(static_cast<Eigen::Index>(i)) =
                tx90::lower[i] + unit(rng) * (tx90::upper[i] - tx90::lower[i]);
        const double shoulder_x =
            tx90::opw::a1 + tx90::opw::c2 * std::sin(q(1)) + tx90::opw::c3 * std::sin(q(1) + q(2));
        if (std::abs(q(4)) < 1e-3 || std::abs(q(2)) < 1e-3 || std::abs(shoulder_x) < 1e-3) {
            ++skipped;
            continue;
        }
        const Eigen::Isometry3d pose = tx90::flange_pose(q, base);
        const tx90::ik_result ik = tx90::inverse_kinematics(pose, base);
        REQUIRE(ik.status == tx90::ik_status::ok);
        for (int b = 0; b < tx90::branch_count; ++b) {
            const auto k = static_cast<std::size_t>(b);
            // With the 50 mm shoulder offset a1 the two shoulder branches differ in reach.
            if (ik.solution[k] == tx90::solution_status::unreachable) {
                ++unreachable;
                continue;
            }
            if (ik.solution[k] == tx90::solution_status::out_of_limits) {
                ++out_of_limits;
            } else {
                CHECK(tx90::within_limits(ik.q[k]));
            }
            // Out-of-limits candidates are still exact solutions: check them too.
            const auto [ep, er] = pose_error(tx90::flange_pose(ik.q[k], base), pose);
            worst_pos = std::max(worst_pos, ep);
            worst_rot = std::max(worst_rot, er);
            CHECK(tx90::branch_of(ik.q[k]).index() == b);
            ++round_trips;
        }
        const tx90::branch br = tx90::branch_of(q);
        REQUIRE(ik.valid(br));
        const tx90::vector6& mine = ik[br];
        for (int i = 0; i < 6; ++i)
            worst_q = std::max(worst_q, wrapped_difference(mine(i), q(i)));

        const auto sol = tx90::solve_branch(pose, base, br, q);
        REQUIRE(sol.has_value());
        worst_q = std::max(worst_q, (*sol - q).cwiseAbs().maxCoeff()); // no 2 pi shift allowed
    }
    MESSAGE("IK: " << round_trips << " candidate round trips (" << out_of_limits
                   << " out of limits, " << unreachable << " unreachable), " << skipped
                   << " singular samples skipped; worst " << worst_pos << " m, " << worst_rot
                   << " (rotation), " << worst_q << " rad");
    CHECK(worst_pos < 1e-9);
    CHECK(worst_rot < 1e-9);
    CHECK(worst_q < 1e-9);
    CHECK(skipped < samples / 100);
    CHECK(out_of_limits > 0); // the limits do bite on some branches
}

TEST_CASE("TX90 IK: joints 4 and 6 follow the reference; wrist singularity keeps q4") {
    const Eigen::Isometry3d& base = t_robot.base;
    tx90::vector6 q;
    q << 0.3, 0.4, 1.1, 200 * deg, 0.7, -250 * deg;
    const Eigen::Isometry3d pose = tx90::flange_pose(q, base);
    const auto sol = tx90::solve_branch(pose, base, tx90::branch_of(q), q);
    REQUIRE(sol);
    CHECK((*sol - q).cwiseAbs().maxCoeff() < 1e-9);
    const tx90::ik_result ik = tx90::inverse_kinematics(pose, base);
    CHECK(ik[tx90::branch_of(q)](3) == doctest::Approx(-160 * deg));
    CHECK(ik[tx90::branch_of(q)](5) == doctest::Approx(110 * deg));

    // Reference far from q: the other representative of q4 (200 - 360 = -160 deg) is nearer.
    tx90::vector6 ref = q;
    ref(3) = -100 * deg;
    const auto other = tx90::solve_branch(pose, base, tx90::branch_of(q), ref);
    REQUIRE(other);
    CHECK((*other)(3) == doctest::Approx(-160 * deg));

    tx90::vector6 singular;
    singular << -0.5, 0.2, 0.9, 1.3, 0.0, -0.4;
    const Eigen::Isometry3d sp = tx90::flange_pose(singular, base);
    for (const bool wrist : {false, true}) {
        const tx90::branch br{false, false, wrist};
        const auto s = tx90::solve_branch(sp, base, br, singular);
        REQUIRE(s);
        CHECK((*s)(3) == doctest::Approx(1.3));
        const auto [ep, er] = pose_error(tx90::flange_pose(*s, base), sp);
        CHECK(ep < 1e-9);
        CHECK(er < 1e-9);
        CHECK((*s - singular).cwiseAbs().maxCoeff() < 1e-9);
    }
    const tx90::ik_result sik = tx90::inverse_kinematics(sp, base);
    REQUIRE(sik.status == tx90::ik_status::ok);
    for (int b = 0; b < tx90::branch_count; ++b) {
        const auto [ep, er] =
            pose_error(tx90::flange_pose(sik.q[static_cast<std::size_t>(b)], base), sp);
        CHECK(ep < 1e-9);
        CHECK(er < 1e-9);
    }
}

TEST_CASE("TX90 IK: unreachable and out-of-limits poses") {
    const Eigen::Isometry3d& base = t_robot.base;
    Eigen::Isometry3d far = base;
    far.translation() += Eigen::Vector3d(1.2, 1.6, 0.478); // 2 m from the shoulder axis
    const tx90::ik_result ik = tx90::inverse_kinematics(far, base);
    CHECK(ik.status == tx90::ik_status::unreachable);
    for (const auto st : ik.solution)
        CHECK(st == tx90::solution_status::unreachable);
    CHECK_FALSE(tx90::solve_branch(far, base, {}, tx90::vector6::Zero()));

    // Wrist centre 60 mm from the joint-1 axis and 750 mm below the shoulder: every candidate
    // needs q2 beyond its range (about +-150 deg).
    Eigen::Isometry3d low = Eigen::Isometry3d::Identity();
    low.translation() << 0.06, 0.0, 0.478 - 0.75 + 0.1;
    low = base * low;
    const tx90::ik_result lk = tx90::inverse_kinematics(low, base);
    CHECK(lk.status == tx90::ik_status::all_out_of_limits);
    for (int b = 0; b < tx90::branch_count; ++b) {
        const auto k = static_cast<std::size_t>(b);
        CHECK(lk.solution[k] == tx90::solution_status::out_of_limits);
        const auto [ep, er] = pose_error(tx90::flange_pose(lk.q[k], base), low);
        CHECK(ep < 1e-9);
        CHECK(er < 1e-9);
        CHECK(std::abs(lk.q[k](1)) > 145 * deg);
        CHECK_FALSE(tx90::solve_branch(low, base, tx90::branch::from_index(b), lk.q[k]));
    }
}

TEST_CASE("SAH control mapping") {
    const sah::controls mid = sah::controls::Constant(0.5);
    const sah::joints p = sah::normalized_joints(mid);
    for (std::size_t j = 0; j < sah::joint_count; ++j)
        CHECK(p(static_cast<Eigen::Index>(j)) == sah::offset[j]);

    // Thumb rotation alone: 0.3055 + (h0 - 0.5), clamped.
    sah::controls h = mid;
    h(0) = 0.0;
    CHECK(sah::hand_joints(h)(0) == doctest::Approx(-90 * deg)); // clamped at 0
    h(0) = 1.0;
    CHECK(sah::hand_joints(h)(0) == doctest::Approx(-90 * deg + 0.8055 * 90 * deg));

    // Corners of the control cube: clamping happens, and matches an independent evaluation.
    bool clamped_low = false, clamped_high = false;
    for (int corner = 0; corner < 32; ++corner) {
        for (int k = 0; k < 5; ++k)
            h(k) = (corner >> k) & 1;
        const sah::joints pc = sah::normalized_joints(h);
        const sah::joints qc = sah::hand_joints(h);
        for (std::size_t j = 0; j < sah::joint_count; ++j) {
            const auto jj = static_cast<Eigen::Index>(j);
            double raw = sah::offset[j];
            for (int k = 0; k < 5; ++k)
                raw += sah::eigenvalue[static_cast<std::size_t>(k)] *
                       sah::direction[j][static_cast<std::size_t>(k)] * (h(k) - 0.5);
            clamped_low = clamped_low || raw < 0.0;
            clamped_high = clamped_high || raw > 1.0;
            CHECK(pc(jj) == doctest::Approx(std::clamp(raw, 0.0, 1.0)).epsilon(1e-14));
            CHECK(qc(jj) >= sah::lower[j]);
            CHECK(qc(jj) <= sah::upper[j]);
        }
    }
    CHECK(clamped_low);
    CHECK(clamped_high);

    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int s = 0; s < 100; ++s) {
        for (int k = 0; k < 5; ++k)
            h(k) = unit(rng);
        const sah::joints q = sah::hand_joints(h);
        for (int f = 0; f < 4; ++f)
            CHECK(q(1 + 4 * f + 2) == q(1 + 4 * f + 3));                  // Med == Dist
        CHECK(q(sah::joint_of(sah::mid_finger, sah::base_joint)) == 0.0); // Mid-Base is fixed
    }
}

TEST_CASE("TX90+SAH arm control mapping round trip") {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int s = 0; s < 1000; ++s) {
        tx90_sah::configuration c;
        for (int i = 0; i < 11; ++i)
            c(i) = unit(rng);
        const tx90::vector6 q = tx90_sah::arm_joints(c);
        CHECK(tx90::within_limits(q));
        CHECK((tx90_sah::arm_controls(q) - c.head<6>()).cwiseAbs().maxCoeff() < 1e-15);

        // with_flange_pose lands back on c (same branch, same hand controls).
        const auto back = t_robot.with_flange_pose(t_robot.flange_pose(c), t_robot.branch_of(c), c);
        REQUIRE(back);
        CHECK((*back - c).cwiseAbs().maxCoeff() < 1e-8);
    }
    tx90_sah::configuration c = tx90_sah::configuration::Zero();
    CHECK(tx90_sah::arm_joints(c)(1) == tx90::lower[1]);
    c.setOnes();
    CHECK(tx90_sah::arm_joints(c)(4) == tx90::upper[4]);
    c(2) = 1.5; // out of [0, 1]: clamped
    CHECK(tx90_sah::arm_joints(c)(2) == tx90::upper[2]);
}

TEST_CASE("z_to: the rotation of Eigen's FromTwoVectors bit for bit, and a half turn for -z") {
    namespace g = pcaprm::robots::geometry_detail;
    const auto same_as_eigen = [](const Eigen::Vector3d& d) {
        const Eigen::Matrix3d e =
            Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
        return (g::z_to(d).array() == e.array()).all();
    };
    int shapes = 0;
    const auto check_shape = [&](const g::shape_mm& s) {
        if (s.k == g::kind::box) return;
        ++shapes;
        const Eigen::Vector3d d(s.b[0] - s.a[0], s.b[1] - s.a[1], s.b[2] - s.a[2]);
        CHECK(same_as_eigen(d));
    };
    for (const auto& s : g::body_shapes)
        check_shape(s);
    check_shape(g::ring_base);
    for (std::size_t f = 0; f < 4; ++f)
        for (const auto& s : g::phalanges(f))
            check_shape(s);
    CHECK(shapes >= 10); // the capsules and cylinders of the arm and the hand
    std::mt19937_64 rng(7);
    std::normal_distribution<double> n;
    int differing = 0;
    for (int i = 0; i < 20000; ++i) {
        const Eigen::Vector3d d(n(rng), n(rng), n(rng));
        if (!same_as_eigen(d)) ++differing;
        // Near -z the quaternion's w = sqrt(2(1 + c)) / 2 is small and the error grows like
        // eps / w (Eigen's alike): 2.1e-12 seen under clang -O1 with ASan.
        CHECK((g::z_to(d) * Eigen::Vector3d::UnitZ() - d.normalized()).norm() < 1e-9);
    }
    CHECK(differing == 0);
    const Eigen::Matrix3d flip = g::z_to(Eigen::Vector3d(0.0, 0.0, -2.0));
    CHECK((flip * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0.0, 0.0, -1.0)).norm() < 1e-15);
    CHECK((flip * flip.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-15);
    CHECK(flip.determinant() == doctest::Approx(1.0));
}

// The forward kinematics computes each row's cos(alpha), sin(alpha) and the SAH mounts once
// (robots/tx90_sah/modified_dh.hpp, dh_link): the chain below recomputes them per call, as the FK
// did before, and must give the same bits for every frame.
TEST_CASE("TX90+SAH FK with cached twists and mounts: the bits of the per-call chain") {
    using pcaprm::robots::modified_dh;
    const auto mount = [](const sah::mount& m) {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translation() << m.translation[0], m.translation[1], m.translation[2];
        const Eigen::Vector3d axis(m.axis[0], m.axis[1], m.axis[2]);
        t.linear() = Eigen::AngleAxisd(m.angle, axis.normalized()).toRotationMatrix();
        return t;
    };
    const tx90_sah robot = tx90_sah::placed_at(-0.3185, 0.4251);
    std::mt19937_64 rng(18);
    std::uniform_real_distribution<double> u(-0.05, 1.05); // outside [0, 1] too: clamped
    std::size_t mismatches = 0;
    for (int n = 0; n < 20000; ++n) {
        tx90_sah::configuration c;
        for (int i = 0; i < 11; ++i)
            c(i) = u(rng);
        tx90_sah::frames_type got;
        robot.link_frames(c, got);
        std::array<Eigen::Isometry3d, 23> want;
        const auto q = tx90_sah::arm_joints(c);
        Eigen::Isometry3d t = robot.base;
        for (std::size_t i = 0; i < 6; ++i) {
            const auto& r = tx90::dh[i];
            t = t *
                modified_dh(r.alpha, r.a, r.theta_offset + q(static_cast<Eigen::Index>(i)), r.d);
            want[i] = t;
        }
        const auto h = tx90_sah::hand_joints(c);
        auto* f = want.data() + 6;
        f[0] = want[5] * mount(sah::thumb_module) * modified_dh(0.0, 0.0, h(0), 0.0);
        for (std::size_t g = 0; g < 4; ++g) {
            const std::size_t j = 1 + 4 * g;
            const auto k = static_cast<Eigen::Index>(j);
            const Eigen::Isometry3d& parent = g == 0 ? f[0] : want[5];
            f[j] = parent * mount(sah::finger_mount[g]) * modified_dh(0.0, 0.0, h(k), 0.0);
            f[j + 1] = f[j] * modified_dh(sah::prox_alpha, 0.0, h(k + 1), 0.0);
            f[j + 2] = f[j + 1] * modified_dh(0.0, sah::med_a, h(k + 2), 0.0);
            f[j + 3] =
                f[j + 2] * modified_dh(0.0, sah::dist_a, sah::dist_theta_offset + h(k + 3), 0.0);
        }
        for (std::size_t l = 0; l < 23; ++l)
            if (!(got[l].matrix().array() == want[l].matrix().array()).all()) ++mismatches;
    }
    CHECK(mismatches == 0);
}
