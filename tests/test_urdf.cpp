// Robots from URDF + SRDF (pcaprm/urdf/): the planar arm of examples/custom_sampler.cpp against its
// closed form, every joint type and mimic joints, the shipped Panda (limits, bodies, self pairs,
// FK against the URDF origins composed by hand, the FCL checker), the tip IK and the region lift,
// and every bad input with its message.
#include <doctest/doctest.h>

#include "pcaprm/collision/robot_checker.hpp"
#include "pcaprm/urdf/srdf.hpp"
#include "pcaprm/urdf/tip_ik.hpp"
#include "pcaprm/urdf/urdf_robot.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <set>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

using namespace pcaprm;
using robots::load_urdf_robot;
using robots::urdf_robot;
using robots::urdf_robot_options;

namespace {

const std::filesystem::path source_dir = PCAPRM_SOURCE_DIR;
const std::filesystem::path data_dir = source_dir / "tests" / "data" / "urdf";
const std::filesystem::path panda_dir = source_dir / "data" / "robots" / "panda";
constexpr double pi = std::numbers::pi;

std::string error_of(auto&& f) {
    try {
        f();
    } catch (const pcaprm::error& e) {
        return e.what();
    }
    return "no error";
}

urdf_robot planar(urdf_robot_options o = {}) {
    o.urdf = data_dir / "planar_arm.urdf";
    return load_urdf_robot(o);
}

urdf_robot panda(urdf_robot_options o = {}) {
    o.urdf = panda_dir / "panda.urdf";
    o.srdf = panda_dir / "panda.srdf";
    if (o.group.empty() && o.joints.empty()) o.group = "panda_arm";
    return load_urdf_robot(o);
}

Eigen::VectorXd random_in(const urdf_robot& r, std::mt19937_64& rng) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(r.dimension()));
    for (Eigen::Index k = 0; k < q.size(); ++k)
        q[k] = std::uniform_real_distribution<double>(r.lower()[k], r.upper()[k])(rng);
    return q;
}

Eigen::Isometry3d tf(const Eigen::Vector3d& xyz,
                     const Eigen::Vector3d& rpy = Eigen::Vector3d::Zero()) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = xyz;
    t.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return t;
}
Eigen::Isometry3d rot(const Eigen::Vector3d& axis, double a) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::AngleAxisd(a, axis.normalized()).toRotationMatrix();
    return t;
}

// The Panda's link8 pose, composed from the <origin> values of panda.urdf written out here.
Eigen::Isometry3d panda_link8_by_hand(const Eigen::VectorXd& q) {
    const double h = 1.57079632679;
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    return tf({0, 0, 0.333}) * rot(z, q[0]) *                   // joint1
           tf({0, 0, 0}, {-h, 0, 0}) * rot(z, q[1]) *           // joint2
           tf({0, -0.316, 0}, {h, 0, 0}) * rot(z, q[2]) *       // joint3
           tf({0.0825, 0, 0}, {h, 0, 0}) * rot(z, q[3]) *       // joint4
           tf({-0.0825, 0.384, 0}, {-h, 0, 0}) * rot(z, q[4]) * // joint5
           tf({0, 0, 0}, {h, 0, 0}) * rot(z, q[5]) *            // joint6
           tf({0.088, 0, 0}, {h, 0, 0}) * rot(z, q[6]) *        // joint7
           tf({0, 0, 0.107});                                   // joint8 (fixed)
}

} // namespace

// ---------------------------------------------------------------------------------------------
// The planar arm

TEST_CASE("urdf: the planar arm's FK is the closed form of examples/custom_sampler.cpp") {
    const auto arm = planar();
    static_assert(robots::robot<urdf_robot>);
    CHECK(arm.name() == "planar_arm");
    CHECK(arm.dimension() == 3);
    CHECK(arm.link_count() == 5);
    CHECK(arm.link_names() == std::vector<std::string>{"base", "link1", "link2", "link3", "tip"});
    CHECK(arm.coordinate_names() == std::vector<std::string>{"joint1", "joint2", "joint3"});
    CHECK(arm.tip_name() == "tip"); // down from link3 through its one fixed joint
    for (int k = 0; k < 3; ++k) {
        CHECK(arm.lower()[k] == doctest::Approx(-pi).epsilon(1e-15));
        CHECK(arm.upper()[k] == doctest::Approx(pi).epsilon(1e-15));
    }
    std::mt19937_64 rng(7);
    urdf_robot::frames_type frames;
    double worst = 0.0;
    for (int n = 0; n < 200; ++n) {
        const Eigen::VectorXd q = random_in(arm, rng);
        arm.link_frames(q, frames);
        REQUIRE(frames.size() == 5);
        const double a1 = q[0], a2 = q[0] + q[1], a3 = q[0] + q[1] + q[2];
        const Eigen::Vector3d elbow(std::cos(a1), std::sin(a1), 0.0);
        const Eigen::Vector3d wrist = elbow + 0.8 * Eigen::Vector3d(std::cos(a2), std::sin(a2), 0);
        const Eigen::Vector3d tip = wrist + 0.4 * Eigen::Vector3d(std::cos(a3), std::sin(a3), 0);
        worst =
            std::max({worst, (frames[2].translation() - elbow).norm(),
                      (frames[3].translation() - wrist).norm(),
                      (frames[4].translation() - tip).norm(), (arm.tip_position(q) - tip).norm(),
                      (frames[3].linear() -
                       Eigen::AngleAxisd(a3, Eigen::Vector3d::UnitZ()).toRotationMatrix())
                          .norm()});
        CHECK(arm.tip_pose(q).isApprox(frames[4], 1e-14));
    }
    CHECK(worst < 1e-12);
}

TEST_CASE("urdf: link frames with a base pose; no allocation once the frames are sized") {
    urdf_robot_options o;
    o.base = tf({1, 2, 3}, {0.3, -0.2, 1.0});
    const auto moved = planar(o);
    const auto plain = planar();
    const Eigen::VectorXd q = Eigen::Vector3d(0.3, -1.2, 2.0);
    urdf_robot::frames_type f1, f2(5);
    const auto* data = f2.data();
    moved.link_frames(q, f1);
    plain.link_frames(q, f2);
    CHECK(f2.data() == data);
    for (std::size_t i = 0; i < 5; ++i)
        CHECK(f1[i].isApprox(o.base * f2[i], 1e-12));
    CHECK(error_of([&] {
              plain.link_frames(Eigen::Vector2d(0, 0), f2);
          }).find("configuration has dimension 2, expected 3") != std::string::npos);
}

TEST_CASE("urdf: planar arm bodies and self pairs without SRDF: adjacent and rigid pairs skipped") {
    const auto arm = planar();
    const auto& bodies = arm.collision_bodies();
    REQUIRE(bodies.size() == 4);
    CHECK(bodies[0].shape.name == "base");
    CHECK(bodies[0].shape.kind == geometry::shape_kind::cylinder);
    CHECK(bodies[0].shape.size.head<2>().isApprox(Eigen::Vector2d(0.05, 0.02)));
    CHECK(bodies[1].link == 1);
    CHECK(bodies[1].shape.kind == geometry::shape_kind::box);
    CHECK(bodies[1].shape.size.isApprox(Eigen::Vector3d(1.0, 0.02, 0.02)));
    CHECK(bodies[1].shape.pose.translation().isApprox(Eigen::Vector3d(0.5, 0, 0)));
    // 4 links with bodies, 6 pairs; base-link1, link1-link2, link2-link3 adjacent.
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (const auto& p : arm.self_collision_pairs())
        pairs.insert({p.a, p.b});
    CHECK(pairs == std::set<std::pair<std::size_t, std::size_t>>{{0, 2}, {0, 3}, {1, 3}});
    const std::string& notes = arm.self_collision_notes();
    CHECK(notes.find("3 of 6 pairs of the 4 links with collision bodies checked") !=
          std::string::npos);
    CHECK(notes.find("no SRDF: skipped 3 adjacent (one active joint apart): base-link1, "
                     "link1-link2, link2-link3") != std::string::npos);
    // Joint 3 held: link2 and link3 become one rigid body, link1-link3 adjacent.
    urdf_robot_options o;
    o.joints = {"joint1", "joint2"};
    o.fixed = {{"joint3", 0.5}};
    const auto two = planar(o);
    CHECK(two.dimension() == 2);
    CHECK(two.self_collision_pairs().size() == 2); // base-link2, base-link3
    CHECK(two.self_collision_notes().find("rigidly connected (no active joint between them): "
                                          "link2-link3") != std::string::npos);
    CHECK(two.tip_position(Eigen::Vector2d(0.2, 0.4))
              .isApprox(arm.tip_position(Eigen::Vector3d(0.2, 0.4, 0.5)), 1e-14));
}

TEST_CASE("urdf: SRDF groups (chain, joints, links, nested), states and disabled pairs") {
    urdf_robot_options o;
    o.srdf = data_dir / "planar_arm.srdf";
    o.group = "arm";
    const auto arm = planar(o);
    CHECK(arm.coordinate_names() == std::vector<std::string>{"joint1", "joint2", "joint3"});
    CHECK(arm.tip_name() == "tip");
    CHECK(arm.named_state("up").isApprox(Eigen::Vector3d(pi / 2, 0, 0)));
    CHECK(arm.tip_position(arm.named_state("up")).isApprox(Eigen::Vector3d(0, 2.2, 0), 1e-12));
    CHECK(arm.named_states() == std::vector<std::string>{"up"});
    CHECK(error_of([&] {
              (void)arm.named_state("down");
          }).find("unknown named state 'down' (known: 'up')") != std::string::npos);
    // 6 pairs, 4 disabled: link1-link3 and base-link2 remain.
    std::set<std::pair<std::size_t, std::size_t>> pairs;
    for (const auto& p : arm.self_collision_pairs())
        pairs.insert({p.a, p.b});
    CHECK(pairs == std::set<std::pair<std::size_t, std::size_t>>{{0, 2}, {1, 3}});
    CHECK(arm.self_collision_notes().find("skipped 4 more disabled in") != std::string::npos);

    o.group = "nested"; // shoulder (joint1) + links link2, link3 (their parent joints)
    const auto nested = planar(o);
    CHECK(nested.coordinate_names() == std::vector<std::string>{"joint1", "joint2", "joint3"});
    CHECK(nested.tip_name() == "tip"); // no chain: down from link3
    o.group = "shoulder";
    o.fixed = {{"joint2", 0.25}};
    const auto shoulder = planar(o);
    CHECK(shoulder.dimension() == 1);
    CHECK(shoulder.tip_name() == "tip");
    CHECK(shoulder.named_states() == std::vector<std::string>{"up", "shoulder_only"});
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.3);
    CHECK(shoulder.tip_position(q).isApprox(arm.tip_position(Eigen::Vector3d(0.3, 0.25, 0.0)),
                                            1e-14));
    o.tip = "link2";
    CHECK(planar(o).tip_position(q).isApprox(Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0),
                                             1e-14));
}

TEST_CASE("urdf: continuous, prismatic, mimic joints; several bodies per link; mesh lookup") {
    urdf_robot_options o;
    o.urdf = data_dir / "mixed_joints.urdf";
    o.package_path = {data_dir / "pkgroot"};
    const auto r = load_urdf_robot(o);
    CHECK(r.coordinate_names() == std::vector<std::string>{"spin", "slide", "wrist"});
    CHECK(r.lower().isApprox(Eigen::Vector3d(-pi, 0.0, -1.0))); // hard limits, not safety
    CHECK(r.upper().isApprox(Eigen::Vector3d(pi, 0.5, 1.0)));
    CHECK(r.tip_name() == "d");
    std::mt19937_64 rng(3);
    for (int n = 0; n < 50; ++n) {
        const Eigen::VectorXd q = random_in(r, rng);
        const double follow = -0.5 * q[0] + 0.2;
        const Eigen::Isometry3d c = tf({0, 0, 0.5}, {0.1, 0.2, 0.3}) *
                                    rot(Eigen::Vector3d::UnitZ(), q[0]) * tf({0.3 + q[1], 0, 0}) *
                                    tf({0, 0, 0.2}, {0, -0.4, 0}) *
                                    rot(Eigen::Vector3d::UnitY(), follow);
        const Eigen::Isometry3d d = c * tf({0.1, 0, 0}) * rot(Eigen::Vector3d::UnitX(), q[2]);
        urdf_robot::frames_type f;
        r.link_frames(q, f);
        CHECK((f[3].matrix() - c.matrix()).norm() < 1e-12);
        CHECK((r.tip_pose(q).matrix() - d.matrix()).norm() < 1e-12);
    }
    const auto& b = r.collision_bodies();
    REQUIRE(b.size() == 6);
    CHECK(b[1].shape.name == "a");
    CHECK(b[2].shape.name == "a#1");
    CHECK(b[3].shape.name == "a#2");
    CHECK(b[1].shape.pose.translation().isApprox(Eigen::Vector3d(0.1, 0, 0)));
    REQUIRE(b[2].shape.mesh);
    CHECK(b[2].shape.mesh == b[3].shape.mesh); // one file, one scale: read once
    CHECK(b[2].shape.mesh->scale.isApprox(Eigen::Vector3d::Constant(0.1)));
    REQUIRE(b[4].shape.kind == geometry::shape_kind::mesh);
    CHECK(b[4].shape.mesh->scale.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
    CHECK(b[4].shape.size.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));

    // The resolution order.
    const auto c = robots::resolve_mesh_candidates("package://pkg/m/x.obj", "/r/u", {"/p"});
    REQUIRE(c.size() == 5);
    CHECK(c[0] == "/r/u/m/x.obj");
    CHECK(c[1] == "/r/m/x.obj");
    CHECK(c[2] == "/r/u/pkg/m/x.obj");
    CHECK(c[3] == "/p/pkg/m/x.obj");
    CHECK(c[4] == "/p/m/x.obj");
    CHECK(robots::resolve_mesh_candidates("file:///abs/x.stl", "/r/u", {"/p"}) ==
          std::vector<std::filesystem::path>{"/abs/x.stl"});
    CHECK(robots::resolve_mesh_candidates("m/x.stl", "/r/u", {"/p"}) ==
          std::vector<std::filesystem::path>{"/r/u/m/x.stl", "/p/m/x.stl"});
}

TEST_CASE("urdf: the planar arm in the world of examples/custom_sampler.cpp (FCL)") {
    const auto arm = planar();
    // The example's blocks (2-D rectangles [lo, hi]) as boxes 0.5 thick about z = 0.
    const double blocks[4][4] = {{1.35, 0.78, 1.9, 1.2},
                                 {1.35, 0.30, 1.9, 0.72},
                                 {1.9, 0.30, 2.0, 1.2},
                                 {0.45, 1.45, 0.85, 1.95}};
    std::vector<geometry::primitive> scene;
    for (const auto& b : blocks)
        scene.push_back(geometry::primitive::box(
            {b[2] - b[0], b[3] - b[1], 0.5}, tf({0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), 0.0})));
    auto checker = collision::make_robot_checker(arm, scene);
    // The example's start (straight up) and goal (wrist at (1.2, 0.75) elbow up, tool level in the
    // slot, its tip at (1.6, 0.75)).
    CHECK(checker.is_valid(Eigen::Vector3d(pi / 2, 0, 0)));
    const double l1 = 1.0, l2 = 0.8;
    const Eigen::Vector2d w(1.2, 0.75);
    const double q2 = std::acos((w.squaredNorm() - l1 * l1 - l2 * l2) / (2 * l1 * l2));
    const double q1 =
        std::atan2(w.y(), w.x()) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
    const Eigen::Vector3d goal(q1, q2, -(q1 + q2));
    CHECK(arm.tip_position(goal).isApprox(Eigen::Vector3d(1.6, 0.75, 0), 1e-12));
    CHECK(checker.is_valid(goal));
    // The tool tilted by 0.1 rad hits a wall of the 0.06-high slot; the arm folded back onto
    // itself (link 2 along link 1, link 3 over link 1: a checked pair).
    CHECK_FALSE(checker.is_valid(Eigen::Vector3d(q1, q2, -(q1 + q2) + 0.1)));
    CHECK_FALSE(checker.is_valid(Eigen::Vector3d(pi / 2, pi - 0.01, 0.0))); // link3 on link1
}

// ---------------------------------------------------------------------------------------------
// The Panda

TEST_CASE("urdf: the shipped Panda: joints, hard limits, bodies, 21 self pairs") {
    const auto p = panda();
    CHECK(p.dimension() == 7);
    CHECK(p.link_count() == 13);
    CHECK(p.link_names().front() == "panda_link0");
    CHECK(p.tip_name() == "panda_link8");
    const Eigen::VectorXd lo =
        (Eigen::VectorXd(7) << -2.9671, -1.8326, -2.9671, -3.1416, -2.9671, -0.0873, -2.9671)
            .finished();
    const Eigen::VectorXd hi =
        (Eigen::VectorXd(7) << 2.9671, 1.8326, 2.9671, 0.0873, 2.9671, 3.8223, 2.9671).finished();
    CHECK(p.lower() == lo);
    CHECK(p.upper() == hi);
    CHECK(p.collision_bodies().size() == 11);
    std::set<const geometry::triangle_mesh*> distinct;
    for (const auto& b : p.collision_bodies()) {
        CHECK(b.shape.kind == geometry::shape_kind::mesh);
        distinct.insert(b.shape.mesh.get());
    }
    CHECK(distinct.size() == 10); // the two fingers share finger.obj
    // 11 links with bodies: 55 pairs; 34 disabled in the SRDF (6 of them also rigid).
    CHECK(p.self_collision_pairs().size() == 21);
    CHECK(p.self_collision_notes().find("21 of 55 pairs of the 11 links") != std::string::npos);
    CHECK(p.self_collision_notes().find("skipped 6 rigidly connected") != std::string::npos);
    CHECK(p.self_collision_notes().find("skipped 28 more disabled") != std::string::npos);
    CHECK(p.named_states() == std::vector<std::string>{"ready", "extended", "transport"});
    // Without a group: every movable joint (the fingers are fixed in this URDF), tip down to the
    // hand.
    urdf_robot_options all;
    all.urdf = panda_dir / "panda.urdf";
    const auto q = load_urdf_robot(all);
    CHECK(q.dimension() == 7);
    CHECK(q.tip_name() == "panda_hand");
}

TEST_CASE("urdf: Panda FK equals the URDF origins composed by hand") {
    const auto p = panda();
    const Eigen::VectorXd ready = p.named_state("ready");
    CHECK(ready.isApprox((Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished()));
    const Eigen::Isometry3d t = panda_link8_by_hand(ready);
    CHECK((p.tip_pose(ready).matrix() - t.matrix()).norm() < 1e-12);
    // The ready pose: the flange 0.307 m ahead of the base, 0.590 m up, pointing down.
    CHECK((t.translation() - Eigen::Vector3d(0.307, 0.0, 0.590)).norm() < 1e-3);
    CHECK(t.linear().col(2).dot(-Eigen::Vector3d::UnitZ()) > 0.999);
    std::mt19937_64 rng(11);
    for (int n = 0; n < 20; ++n) {
        const Eigen::VectorXd q = random_in(p, rng);
        CHECK((p.tip_pose(q).matrix() - panda_link8_by_hand(q).matrix()).norm() < 1e-12);
    }
}

TEST_CASE("urdf: the FCL checker of the Panda: ready is free, a folded arm hits itself") {
    const auto p = panda();
    auto checker = collision::make_robot_checker(p, {});
    CHECK(checker.is_valid(p.named_state("ready")));
    CHECK(checker.is_valid(p.named_state("extended")));
    // Elbow folded (joint 4 near its lower limit) and the wrist turned back onto the upper arm.
    const Eigen::VectorXd folded =
        (Eigen::VectorXd(7) << 0.0, 0.0, 0.0, -3.0, 0.0, 0.0, 0.0).finished();
    CHECK_FALSE(checker.is_valid(folded));
    const auto hit = checker.closest(folded);
    CHECK(hit.self);
    std::printf("urdf: folded Panda: %s hits %s\n", std::string(hit.robot_shape).c_str(),
                std::string(hit.other_shape).c_str());
    // Random configurations in the limits: some collide, some are free (printed with the time).
    std::mt19937_64 rng(17);
    int free = 0;
    const int n = 300;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < n; ++k)
        free += checker.is_valid(random_in(p, rng)) ? 1 : 0;
    const double us =
        1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
    std::printf("urdf: Panda self-collision check (21 pairs, meshes): %d/%d random configurations "
                "free, %.1f us per check\n",
                free, n, us);
    CHECK(free > n / 4);
    CHECK(free < n);
    CHECK(hit.distance <= 0.0);
}

TEST_CASE("urdf: a Panda mesh's bounding capsule holds every vertex, no larger than its box's") {
    const auto p = panda();
    const auto volume = [](const collision::fcl_detail::placed& s) {
        return s.r * s.r * (2.0 * s.half + 4.0 / 3.0 * s.r);
    };
    int tighter = 0;
    for (const auto& b : p.collision_bodies()) {
        if (b.shape.kind != geometry::shape_kind::mesh) continue;
        CAPTURE(b.shape.name);
        collision::fcl_detail::placed box_only, fitted;
        for (auto* s : {&box_only, &fitted}) {
            s->kind = b.shape.kind;
            s->size = b.shape.size;
            s->offset = b.shape.offset;
            s->init_bounds();
        }
        fitted.fit_mesh_capsule(b.shape.mesh->vertices);
        CHECK(volume(fitted) <= volume(box_only));
        tighter += volume(fitted) < 0.8 * volume(box_only);
        // In the shape's frame (tf identity): every vertex within r of the segment.
        fitted.update_bounds();
        for (const auto& v : b.shape.mesh->vertices)
            REQUIRE(geometry::narrow::segment_distance2(v, v, fitted.p0, fitted.p1) <=
                    fitted.r * fitted.r);
    }
    CHECK(tighter >= 8); // of 11: the links are rounder than their boxes
}

TEST_CASE("urdf: the analytic narrow phase gives the Panda FCL's verdicts with fewer FCL calls") {
    const auto p = panda();
    // A table, a post, a ball and a shelf board around the arm (MotionBenchMaker's primitives).
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    std::vector<geometry::primitive> scene;
    t.translation() = Eigen::Vector3d(0.55, 0.0, 0.2);
    scene.push_back(geometry::primitive::box(Eigen::Vector3d(0.4, 0.8, 0.05), t, "table"));
    t.translation() = Eigen::Vector3d(0.0, 0.45, 0.4);
    scene.push_back(geometry::primitive::cylinder(0.05, 0.8, t, "post"));
    scene.push_back(geometry::primitive::sphere(0.1, Eigen::Vector3d(0.3, -0.35, 0.6), "ball"));
    t = Eigen::Isometry3d(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
    t.translation() = Eigen::Vector3d(-0.2, -0.4, 0.7);
    scene.push_back(geometry::primitive::box(Eigen::Vector3d(0.3, 0.5, 0.02), t, "board"));
    auto reference = collision::make_robot_checker(p, scene);
    auto analytic = collision::make_robot_checker(p, scene);
    analytic.set_narrow_phase(collision::narrow_phase::analytic);
    // The narrow phases alone: without the sphere tier before them (test_covering_spheres.cpp).
    reference.set_sphere_tier(false);
    analytic.set_sphere_tier(false);
    std::mt19937_64 rng(23);
    const Eigen::VectorXd ready = p.named_state("ready");
    int disagreements = 0, colliding = 0;
    const int n = 6000;
    for (int k = 0; k < n; ++k) {
        // Uniform in the limits, and along segments from "ready" (the close calls of an edge).
        Eigen::VectorXd q = random_in(p, rng);
        if (k % 2) q = ready + std::uniform_real_distribution<double>(0, 1)(rng) * (q - ready);
        const bool a = reference.is_valid(q), b = analytic.is_valid(q);
        disagreements += a != b;
        colliding += !a;
    }
    MESSAGE("Panda, 4 primitives: ", colliding, "/", n, " colliding; FCL calls ",
            reference.fcl_calls(), " (fcl) against ", analytic.fcl_calls(), " (analytic)");
    CHECK(disagreements == 0);
    CHECK(colliding > n / 10);
    CHECK(colliding < n * 9 / 10);
    CHECK(static_cast<double>(analytic.fcl_calls()) <
          0.8 * static_cast<double>(reference.fcl_calls()));
}

TEST_CASE("urdf: the tip Jacobian equals finite differences (revolute, prismatic, mimic)") {
    urdf_robot_options o;
    o.urdf = data_dir / "mixed_joints.urdf";
    o.package_path = {data_dir / "pkgroot"};
    const auto mixed = load_urdf_robot(o);
    const auto p = panda();
    std::mt19937_64 rng(23);
    for (const urdf_robot* r : {&mixed, &p}) {
        const auto d = static_cast<Eigen::Index>(r->dimension());
        for (int n = 0; n < 10; ++n) {
            const Eigen::VectorXd q = random_in(*r, rng);
            urdf_robot::frames_type f;
            r->link_frames(q, f);
            Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, d);
            r->tip_jacobian(f, j);
            const Eigen::Isometry3d t = r->tip_pose(q);
            const double h = 1e-6;
            for (Eigen::Index k = 0; k < d; ++k) {
                Eigen::VectorXd qh = q;
                qh[k] += h;
                const Eigen::Isometry3d th = r->tip_pose(qh);
                const Eigen::AngleAxisd w(th.linear() * t.linear().transpose());
                const Eigen::Vector3d linear = (th.translation() - t.translation()) / h;
                const Eigen::Vector3d angular = w.angle() * w.axis() / h;
                CHECK((j.col(k).head<3>() - linear).norm() < 1e-5);
                CHECK((j.col(k).tail<3>() - angular).norm() < 1e-5);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// IK and the lift

TEST_CASE("urdf: tip IK reaches random reachable positions and poses, refuses 5 m away") {
    const auto p = panda();
    std::mt19937_64 rng(2026);
    const robots::ik_options opt;
    int solved = 0, solved_pose = 0;
    const int n = 60;
    for (int k = 0; k < n; ++k) {
        const Eigen::VectorXd goal = random_in(p, rng);
        const Eigen::Isometry3d t = p.tip_pose(goal);
        const Eigen::VectorXd seed = p.named_state("ready");
        if (const auto x = robots::solve_tip(p, t.translation(), std::nullopt, seed, rng, opt)) {
            ++solved;
            CHECK(p.in_limits(*x));
            CHECK((p.tip_position(*x) - t.translation()).norm() <= opt.position_tolerance);
        }
        const Eigen::Quaterniond q(t.linear());
        if (const auto x = robots::solve_tip(p, t.translation(), q, seed, rng, opt)) {
            ++solved_pose;
            CHECK(p.in_limits(*x));
            const Eigen::Isometry3d s = p.tip_pose(*x);
            CHECK((s.translation() - t.translation()).norm() <= opt.position_tolerance);
            CHECK(Eigen::AngleAxisd(s.linear() * t.linear().transpose()).angle() <=
                  opt.orientation_tolerance);
        }
    }
    CHECK(solved == n);
    CHECK(solved_pose >= n - 2);
    CHECK_FALSE(robots::solve_tip(p, Eigen::Vector3d(5, 0, 0), std::nullopt, p.named_state("ready"),
                                  rng, opt));
    // The planar arm (3 joints, 2-D reach): a tip at (1.2, 0.75, 0) from straight up.
    const auto arm = planar();
    const auto x = robots::solve_tip(arm, Eigen::Vector3d(1.2, 0.75, 0), std::nullopt,
                                     Eigen::Vector3d(pi / 2, 0, 0), rng);
    REQUIRE(x);
    CHECK((arm.tip_position(*x) - Eigen::Vector3d(1.2, 0.75, 0)).norm() <= 1e-4);
}

TEST_CASE("urdf: IK success rate and time on 1000 random Panda targets (printed)") {
    const auto p = panda();
    std::mt19937_64 rng(99);
#ifdef NDEBUG
    const int n = 1000;
#else
    const int n = 100; // unoptimised (sanitizer) builds: about 0.2 s per target
#endif
    // Position (3-D) and pose (6-D) from a random seed; the lift's short descent from a seed
    // 0.1 rad around the target's own configuration.
    int ok3 = 0, ok6 = 0, ok_lift = 0;
    double s3 = 0.0, s6 = 0.0, s_lift = 0.0;
    const robots::tip_position_lift lift{std::make_shared<const urdf_robot>(p)};
    const auto timed = [](double& sum, auto&& f) {
        const auto t0 = std::chrono::steady_clock::now();
        auto r = f();
        sum += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
    };
    for (int k = 0; k < n; ++k) {
        const Eigen::VectorXd goal = random_in(p, rng);
        const Eigen::Isometry3d t = p.tip_pose(goal);
        const Eigen::VectorXd seed = random_in(p, rng);
        const auto x3 = timed(
            s3, [&] { return robots::solve_tip(p, t.translation(), std::nullopt, seed, rng); });
        if (x3 && p.in_limits(*x3) && (p.tip_position(*x3) - t.translation()).norm() <= 1e-4) ++ok3;
        const Eigen::Quaterniond q(t.linear());
        const auto x6 =
            timed(s6, [&] { return robots::solve_tip(p, t.translation(), q, seed, rng); });
        if (x6 && p.in_limits(*x6) && (p.tip_position(*x6) - t.translation()).norm() <= 1e-4 &&
            Eigen::AngleAxisd(p.tip_pose(*x6).linear() * t.linear().transpose()).angle() <= 1e-3)
            ++ok6;
        const auto xl = timed(s_lift, [&] { return lift(t.translation(), goal, rng); });
        if (xl && p.in_limits(*xl) && (p.tip_position(*xl) - t.translation()).norm() <= 1e-4)
            ++ok_lift;
    }
    std::printf("urdf IK on %d random Panda targets: position %d solved, %.1f us per solve; "
                "pose %d, %.1f us; lift %d, %.1f us\n",
                n, ok3, 1e6 * s3 / n, ok6, 1e6 * s6 / n, ok_lift, 1e6 * s_lift / n);
    CHECK(ok3 >= n - n / 200);
    CHECK(ok6 >= n - n / 20);
    CHECK(ok_lift >= n - n / 20);
}

TEST_CASE("urdf: the tip lift and regions: configurations within limits at p") {
    auto p = std::make_shared<const urdf_robot>(panda());
    const auto regions = robots::make_tip_regions(p);
    static_assert(region_family<robots::urdf_tip_regions, Eigen::VectorXd>);
    const Eigen::VectorXd ready = p->named_state("ready");
    CHECK(regions.pos(ready).isApprox(p->tip_position(ready)));
    std::mt19937_64 rng(5);
    const robots::tip_position_lift lift{p};
    int lifted = 0;
    for (int k = 0; k < 200; ++k) {
        Eigen::Vector3d d;
        fill_uniform_in_unit_ball(d, rng);
        const Eigen::Vector3d target = p->tip_position(ready) + 0.1 * d;
        if (const auto x = lift(target, ready, rng)) {
            ++lifted;
            CHECK(p->in_limits(*x));
            CHECK((p->tip_position(*x) - target).norm() <= lift.ik.position_tolerance);
            CHECK((*x - ready).cwiseAbs().maxCoeff() < 1.5); // near the centre
        }
    }
    std::printf("urdf lift: %d/200 points within 0.1 m of the ready tip lifted from ready\n",
                lifted);
    CHECK(lifted >= 190);
    const auto ball = regions.initial_region(ready, 0.05);
    int inside = 0;
    for (int k = 0; k < 50; ++k)
        if (const auto x = ball.sample(rng)) inside += ball.contains(*x) ? 1 : 0;
    CHECK(inside >= 45);
    CHECK_FALSE(lift(Eigen::Vector3d(5, 0, 0), ready, rng));
}

// ---------------------------------------------------------------------------------------------
// Bad input: one line, file and element and problem

namespace {
std::string load_error(const std::string& urdf, std::optional<std::string> srdf = std::nullopt,
                       std::string group = {}) {
    urdf_robot_options o;
    o.urdf = data_dir / urdf;
    if (srdf) o.srdf = data_dir / *srdf;
    o.group = std::move(group);
    return error_of([&] { (void)load_urdf_robot(o); });
}
bool has(const std::string& message, const std::string& part) {
    if (message.find(part) != std::string::npos) return true;
    MESSAGE(message);
    return false;
}
} // namespace

// One TEST_CASE per row of docs/errors.md, "URDF and SRDF files".

TEST_CASE("urdf error u1: URDF or SRDF file missing") {
    CHECK(has(load_error("nothing.urdf"),
              "pcaprm: i/o error: " + (data_dir / "nothing.urdf").string() +
                  ": URDF file missing or not a file"));
    CHECK(has(load_error("planar_arm.urdf", "nothing.srdf"),
              "nothing.srdf: SRDF file missing or not a file"));
}

TEST_CASE("urdf error u2: malformed XML, with tinyxml2's line") {
    CHECK(has(load_error("bad/malformed.urdf"),
              "malformed.urdf:3: malformed XML (XML_ERROR_MISMATCHED_ELEMENT)"));
    CHECK(has(load_error("planar_arm.urdf", "bad/malformed.srdf"),
              "malformed.srdf:4: malformed XML (XML_ERROR_MISMATCHED_ELEMENT)"));
    CHECK(has(load_error("meshes/wedge.obj"), "wedge.obj:1: malformed XML"));
}

TEST_CASE("urdf error u3: well-formed XML that urdfdom refuses, with urdfdom's reason in the "
          "message and nothing on stderr") {
    // stderr into a file while loading: urdfdom's console lines come through the loader only.
    const auto captured = std::filesystem::temp_directory_path() / "pcaprm_u3_stderr.txt";
    std::fflush(stderr);
    const int saved = ::dup(2);
    REQUIRE(saved >= 0);
    FILE* f = std::fopen(captured.c_str(), "w");
    REQUIRE(f);
    ::dup2(::fileno(f), 2);
    const auto e = load_error("bad/urdfdom_rejects.urdf");
    std::fflush(stderr);
    ::dup2(saved, 2);
    ::close(saved);
    std::fclose(f);
    CAPTURE(e);
    CHECK(has(e, "urdfdom_rejects.urdf: urdfdom cannot read the URDF: malformed XML or URDF "
                 "structure (urdfdom: "));
    CHECK(has(e, "1 2")); // urdfdom's reason names the bad vector
    CHECK(std::filesystem::file_size(captured) == 0);
    std::filesystem::remove(captured);
}

TEST_CASE("urdf error u4: unknown joint type; floating and planar refused by name") {
    CHECK(has(load_error("bad/unknown_joint_type.urdf"),
              "unknown_joint_type.urdf:5: <joint name=\"ball\">: unknown joint type 'spherical' "
              "(revolute, continuous, prismatic, fixed)"));
    CHECK(has(load_error("bad/floating_joint.urdf"),
              "floating_joint.urdf:5: <joint name=\"free\">: joint type 'floating' is not "
              "supported"));
    CHECK(has(load_error("bad/planar_joint.urdf"),
              "<joint name=\"slide2d\">: joint type 'planar' is not supported"));
}

TEST_CASE("urdf error u5: limits missing, incomplete or inverted") {
    CHECK(has(load_error("bad/no_limit.urdf"),
              "<joint name=\"j\">: a revolute joint needs <limit lower upper>"));
    CHECK(has(load_error("bad/no_effort.urdf"),
              "no_effort.urdf:6: <joint name=\"j\">: <limit> needs effort and velocity"));
    CHECK(has(load_error("bad/bad_limits.urdf"),
              "bad_limits.urdf:5: <joint name=\"j\">: <limit lower=\"1\" upper=\"-1\">: the limits "
              "must be finite numbers, lower <= upper"));
}

TEST_CASE("urdf error u6: mimic of an unknown joint; mimic cycle") {
    CHECK(has(load_error("bad/bad_mimic.urdf"),
              "<joint name=\"j\">: <mimic joint=\"nobody\">: unknown joint"));
    CHECK(has(load_error("bad/mimic_cycle.urdf"),
              "mimic_cycle.urdf:6: <joint name=\"j1\">: the <mimic> joints form a cycle"));
}

TEST_CASE("urdf error u7: two root links (a link without parent)") {
    CHECK(has(load_error("bad/two_roots.urdf"),
              "two_roots.urdf: 2 root links 'a', 'orphan' (links without a parent joint; a URDF "
              "has exactly one)"));
}

TEST_CASE("urdf error u8: a cycle of joints") {
    CHECK(has(load_error("bad/cycle.urdf"),
              "cycle.urdf: the links 'c', 'd' are on a cycle of joints (not reachable from the "
              "root link 'a')"));
}

TEST_CASE("urdf error u9: a link with two parents; a joint naming an unknown link") {
    CHECK(has(load_error("bad/two_parents.urdf"),
              "two_parents.urdf:11: <joint name=\"j2\">: link 'c' already has the parent joint "
              "'j1'"));
    CHECK(has(load_error("bad/unknown_link.urdf"),
              "unknown_link.urdf:4: <joint name=\"j\">: child link 'ghost' is not a <link> of the "
              "URDF"));
}

TEST_CASE("urdf error u10: an SRDF group naming an unknown joint, link, group; a bad chain") {
    CHECK(has(load_error("planar_arm.urdf", "bad/unknown_joint.srdf", "arm"),
              "unknown_joint.srdf:5: <group name=\"arm\">: unknown joint 'joint9'"));
    CHECK(has(load_error("planar_arm.urdf", "bad/unknown_link.srdf", "arm"),
              "unknown_link.srdf:4: <group name=\"arm\">: unknown link 'link7'"));
    CHECK(has(load_error("planar_arm.urdf", "bad/bad_chain.srdf", "arm"),
              "bad_chain.srdf:4: <group name=\"arm\">: <chain>: tip_link 'link1' is not below "
              "base_link 'link3'"));
    CHECK(has(load_error("planar_arm.urdf", "bad/group_cycle.srdf", "arm"),
              "<group name=\"arm\">: contains itself (through 'arm', 'arm2')"));
}

TEST_CASE("urdf error u11: the group option: not in the SRDF, no SRDF, with a joint list") {
    CHECK(has(load_error("planar_arm.urdf", "planar_arm.srdf", "legs"),
              "planar_arm.srdf: no <group name=\"legs\"> (groups: 'arm', 'shoulder', "
              "'elbow_wrist', 'nested')"));
    CHECK(has(load_error("planar_arm.urdf", std::nullopt, "arm"),
              "urdf_robot_options: group 'arm' needs an SRDF"));
    CHECK(has(error_of([] {
                  urdf_robot_options o;
                  o.srdf = data_dir / "planar_arm.srdf";
                  o.group = "arm";
                  o.joints = {"joint1"};
                  (void)planar(o);
              }),
              "urdf_robot_options: give a group or a joint list, not both"));
}

TEST_CASE("urdf error u12: disable_collisions and group_state names and values") {
    CHECK(has(load_error("planar_arm.urdf", "bad/bad_state.srdf", "arm"),
              "bad_state.srdf:8: <group_state name=\"wild\">: joint 'joint2' = 4 is outside its "
              "limits [-3.141592654, 3.141592654]"));
}

TEST_CASE("urdf u12, MoveIt's conventions: unknown links in disable_collisions skipped with one "
          "warning; a group_state value within joint_limit_tolerance clamped onto its limit") {
    urdf_robot_options o;
    o.urdf = data_dir / "planar_arm.urdf";
    o.srdf = data_dir / "bad" / "bad_disable.srdf";
    o.group = "arm";
    const auto one = load_urdf_robot(o);
    REQUIRE(one.warnings().size() == 1);
    CHECK(has(one.warnings()[0], "bad_disable.srdf:6: <disable_collisions>: skipped 1 entry "
                                 "naming links the URDF lacks: 'link9'"));
    o.srdf = data_dir / "near_limit.srdf";
    const auto near = load_urdf_robot(o);
    REQUIRE(near.warnings().size() == 2);
    CHECK(has(near.warnings()[1], "near_limit.srdf:10: <group_state name=\"near\">: joint "
                                  "'joint1' = 3.14165 is outside its limits [-3.141592654, "
                                  "3.141592654] by at most 0.0001: clamped onto 3.141592654"));
    CHECK(has(near.warnings()[0], "near_limit.srdf:14: <disable_collisions>: skipped 2 entries "
                                  "naming links the URDF lacks: 'gripper', 'camera'"));
    CHECK(near.named_state("near")[0] == near.upper()[0]);
    // The known entry still disables its pair: link1-link3 is not checked.
    for (const auto& p : near.self_collision_pairs())
        CHECK_FALSE((near.link_names()[p.a] == "link1" && near.link_names()[p.b] == "link3"));
    // 2.07e-4 rad beyond (more than joint_limit_tolerance, 1e-4): refused.
    CHECK(has(load_error("planar_arm.urdf", "bad/beyond_limit.srdf", "arm"),
              "beyond_limit.srdf:7: <group_state name=\"beyond\">: joint 'joint1' = 3.1418 is "
              "outside its limits [-3.141592654, 3.141592654]"));
}

TEST_CASE("urdf error u25: more than max_self_pairs self-collision pairs (a chain of 2,101 "
          "links, no SRDF)") {
    const auto file = std::filesystem::temp_directory_path() / "pcaprm_test_chain2101.urdf";
    {
        std::ofstream out(file);
        out << "<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n";
        for (int i = 0; i <= 2100; ++i)
            out << "<link name=\"l" << i
                << "\"><collision><geometry><sphere radius=\"0.01\"/></geometry></collision>"
                   "</link>\n";
        for (int i = 1; i <= 2100; ++i)
            out << "<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l" << i - 1
                << "\"/><child link=\"l" << i
                << "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" "
                   "upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
        out << "</robot>\n";
    }
    urdf_robot_options o;
    o.urdf = file;
    CHECK(has(error_of([&] { (void)load_urdf_robot(o); }),
              "pcaprm_test_chain2101.urdf: more than 2000000 self-collision pairs to check: give "
              "an SRDF that disables the pairs that cannot collide"));
    std::filesystem::remove(file);
}

TEST_CASE("self-collision notes name 8 pairs per reason and count the rest (30 links, one "
          "revolute joint, a fixed chain)") {
    urdf_robot_options o;
    o.urdf = data_dir / "fixed_chain.urdf";
    const auto r = load_urdf_robot(o);
    const std::string& n = r.self_collision_notes();
    MESSAGE(n);
    CHECK(r.self_collision_pairs().empty());
    CHECK(has(n, "skipped 406 rigidly connected (no active joint between them): l1-l2, l1-l3"));
    CHECK(has(n, " and 398 more"));
    CHECK(has(n, "no SRDF: skipped 29 adjacent (one active joint apart): l0-l1, l0-l2"));
    CHECK(has(n, " and 21 more"));
    CHECK(n.size() < 600);
}

namespace {
std::string planar_error(auto&& set) {
    urdf_robot_options o;
    o.urdf = data_dir / "planar_arm.urdf";
    set(o);
    return error_of([&] { (void)load_urdf_robot(o); });
}
} // namespace

TEST_CASE("urdf error u13: the joint list: unknown, fixed, mimic, twice; no movable joint") {
    CHECK(has(planar_error([](auto& o) {
                  o.joints = {"joint1", "joint9"};
              }),
              "planar_arm.urdf: joints: unknown joint 'joint9'"));
    CHECK(has(planar_error([](auto& o) { o.joints = {"tip_joint"}; }),
              "planar_arm.urdf: joints: joint 'tip_joint' is fixed"));
    CHECK(has(planar_error([](auto& o) {
                  o.joints = {"joint1", "joint1"};
              }),
              "planar_arm.urdf: joints: joint 'joint1' is listed twice"));
    urdf_robot_options m;
    m.urdf = data_dir / "mixed_joints.urdf";
    m.package_path = {data_dir / "pkgroot"};
    m.joints = {"follow"};
    CHECK(has(error_of([&] { (void)load_urdf_robot(m); }),
              "joints: joint 'follow' mimics 'spin' (plan that one)"));
    CHECK(has(error_of([] {
                  urdf_robot_options o;
                  o.group = "hand";
                  (void)panda(o);
              }),
              "panda.urdf: the planning group 'hand' has no movable joint"));
}

TEST_CASE("urdf error u14: an unknown tip link") {
    CHECK(has(planar_error([](auto& o) { o.tip = "hand"; }),
              "planar_arm.urdf: tip: unknown link 'hand'"));
}

TEST_CASE("urdf error u15: fixed values: unknown, fixed or planned joint, out of limits") {
    CHECK(has(planar_error([](auto& o) {
                  o.fixed = {{"joint7", 0.0}};
              }),
              "planar_arm.urdf: fixed: unknown joint 'joint7'"));
    CHECK(has(planar_error([](auto& o) {
                  o.fixed = {{"tip_joint", 0.0}};
              }),
              "fixed: joint 'tip_joint' is a fixed joint"));
    CHECK(has(planar_error([](auto& o) {
                  o.fixed = {{"joint2", 0.0}};
              }),
              "fixed: joint 'joint2' is in the planning group"));
    CHECK(has(planar_error([](auto& o) {
                  o.joints = {"joint1"};
                  o.fixed = {{"joint2", 4.0}};
              }),
              "planar_arm.urdf: fixed: joint 'joint2' = 4 is outside its limits [-3.141592654, "
              "3.141592654]"));
}

TEST_CASE("urdf error u16: a collision mesh not found: every path tried, in order") {
    const std::string missing = load_error("bad/missing_mesh.urdf");
    CHECK(has(missing, "pcaprm: i/o error: "));
    CHECK(has(missing, "missing_mesh.urdf:4: <link name=\"a\"> <collision>: mesh "
                       "'package://nowhere/meshes/gone.obj' not found; tried: "));
    CHECK(has(missing, (data_dir / "bad" / "meshes" / "gone.obj").string() + ", " +
                           (data_dir / "meshes" / "gone.obj").string() + ", " +
                           (data_dir / "bad" / "nowhere" / "meshes" / "gone.obj").string()));
}

TEST_CASE("urdf error u17: a malformed collision mesh") {
    CHECK(has(load_error("bad/bad_mesh.urdf"),
              "bad_mesh.urdf:4: <link name=\"a\"> <collision>: mesh 'broken.obj': "));
    CHECK(has(load_error("bad/bad_mesh.urdf"), "broken.obj:4: face index 9 out of range"));
}

TEST_CASE("urdf error u17a: a collision without geometry, an unknown one, an unreadable size") {
    CHECK(has(load_error("bad/no_geometry.urdf"),
              "no_geometry.urdf:4: <link name=\"a\"> <collision>: no <geometry> with a box, "
              "cylinder, sphere or mesh"));
    CHECK(has(load_error("bad/capsule.urdf"),
              "capsule.urdf:4: <link name=\"a\"> <collision>: unknown geometry <capsule> (box, "
              "cylinder, sphere, mesh)"));
    CHECK(has(load_error("bad/box_two_numbers.urdf"),
              "box_two_numbers.urdf:4: <link name=\"a\"> <collision>: <box> needs size = 3 "
              "numbers, got '0.1 0.2'"));
}

TEST_CASE("urdf error u18: a zero, negative or NaN mesh scale; a zero box side") {
    for (const char* f : {"bad/zero_scale.urdf", "bad/negative_scale.urdf", "bad/nan_scale.urdf"})
        CHECK(has(load_error(f), ":4: <link name=\"a\"> <collision> <mesh>: scale must be 1 or 3 "
                                 "finite numbers > 0, got '"));
    CHECK(has(load_error("bad/zero_scale.urdf"), "got '1 0 1'"));
    CHECK(has(load_error("bad/negative_scale.urdf"), "got '-1'"));
    CHECK(has(load_error("bad/nan_scale.urdf"), "got 'nan 1 1'"));
    CHECK(has(load_error("bad/zero_box.urdf"),
              "zero_box.urdf:3: <link name=\"a\"> <collision>: <box size> must be finite and > 0, "
              "got 0"));
}

TEST_CASE("urdf error u19: a configuration of the wrong dimension") {
    const auto arm = planar();
    urdf_robot::frames_type f;
    CHECK(has(error_of([&] { arm.link_frames(Eigen::Vector2d(0, 0), f); }),
              "pcaprm: dimension mismatch: robot 'planar_arm': configuration has dimension 2, "
              "expected 3"));
    CHECK(has(error_of([&] { (void)arm.tip_pose(Eigen::VectorXd::Zero(4)); }),
              "configuration has dimension 4, expected 3"));
}

TEST_CASE("urdf error u20: IK options out of range; a NaN target, a seed of the wrong size") {
    const auto arm = planar();
    std::mt19937_64 rng(1);
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    robots::ik_options bad;
    bad.max_iterations = 0;
    CHECK(has(error_of([&] { (void)robots::solve_tip(arm, zero, std::nullopt, zero, rng, bad); }),
              "ik_options::max_iterations must be in [1, 1000000], got 0"));
    bad = {};
    bad.position_tolerance = 0.0;
    CHECK(has(error_of([&] { (void)robots::solve_tip(arm, zero, std::nullopt, zero, rng, bad); }),
              "ik_options::position_tolerance must be > 0"));
    CHECK(has(error_of([&] {
                  (void)robots::solve_tip(arm, Eigen::Vector3d(NAN, 0, 0), std::nullopt, zero, rng);
              }),
              "pcaprm: not finite: IK target position contains NaN or Inf"));
    CHECK(has(error_of([&] {
                  (void)robots::solve_tip(arm, zero, std::nullopt, Eigen::Vector2d::Zero(), rng);
              }),
              "IK seed has dimension 2, expected 3"));
}

TEST_CASE("urdf error u21: an unknown named state") {
    urdf_robot_options o;
    o.srdf = data_dir / "planar_arm.srdf";
    o.group = "arm";
    const auto arm = planar(o);
    CHECK(has(error_of([&] { (void)arm.named_state("down"); }),
              "robot 'planar_arm': unknown named state 'down' (known: 'up')"));
}

TEST_CASE("urdf error u22: a target out of reach is no error: nullopt") {
    const auto p = panda();
    std::mt19937_64 rng(4);
    const Eigen::VectorXd ready = p.named_state("ready");
    CHECK_FALSE(robots::solve_tip(p, Eigen::Vector3d(5, 0, 0), std::nullopt, ready, rng));
    const robots::tip_position_lift lift{std::make_shared<const urdf_robot>(p)};
    CHECK_FALSE(lift(Eigen::Vector3d(5, 0, 0), ready, rng));
}

TEST_CASE("urdf error u23: a URDF, SRDF or mesh that is a FIFO, a device, a folder or too large") {
    namespace fs = std::filesystem;
    const auto dir =
        fs::temp_directory_path() / ("pcaprm_test_urdf_inputs_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const auto error_for = [](const fs::path& urdf, std::optional<fs::path> srdf = {}) {
        urdf_robot_options o;
        o.urdf = urdf;
        o.srdf = std::move(srdf);
        return error_of([&] { (void)load_urdf_robot(o); });
    };
    // Refused by name from stat(2), never opened: a FIFO without a writer would block for ever.
    const auto fifo = dir / "robot.urdf";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK(has(error_for(fifo), "pcaprm: i/o error: " + fifo.string() +
                                   ": not a regular file (a FIFO): refusing to read the URDF "
                                   "file"));
    CHECK(has(error_for(data_dir / "planar_arm.urdf", "/dev/zero"),
              "/dev/zero: not a regular file (a character device): refusing to read the SRDF "
              "file"));
    CHECK(has(error_for(dir), dir.string() + ": not a regular file (a directory): refusing to "
                                             "read the URDF file"));
    // Above 16 MB: refused before reading (a sparse file).
    const auto big = dir / "big.srdf";
    { std::ofstream(big).flush(); }
    fs::resize_file(big, (16u << 20) + 1);
    CHECK(has(error_for(data_dir / "planar_arm.urdf", big),
              big.string() + ": 16777217 bytes, above the 16777216 byte limit for SRDF files"));
    // A collision mesh that is a FIFO: named as such (it used to be "not found").
    fs::create_directories(dir / "meshes");
    REQUIRE(::mkfifo((dir / "meshes" / "wedge.obj").c_str(), 0600) == 0);
    std::ofstream(dir / "arm.urdf")
        << "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\"><collision><geometry>"
           "<mesh filename=\"meshes/wedge.obj\"/></geometry></collision></link>\n  <link "
           "name=\"b\"/>\n  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child "
           "link=\"b\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
           "</robot>\n";
    CHECK(has(error_for(dir / "arm.urdf"),
              "arm.urdf:3: <link name=\"a\"> <collision>: mesh 'meshes/wedge.obj': " +
                  (dir / "meshes" / "wedge.obj").string() +
                  ": not a regular file (a FIFO): refusing to read the mesh file"));
    fs::remove_all(dir);
}

TEST_CASE("urdf error u24: sizes, origins, scales and prismatic limits above 1e6 m") {
    const std::string bound = " is above 1e6 in absolute value (the bound of lengths [m] and "
                              "scales)";
    CHECK(has(load_error("bad/huge_box.urdf"),
              "huge_box.urdf:3: <link name=\"a\"> <collision>: <box size>: 1e+07" + bound));
    CHECK(has(load_error("bad/huge_origin.urdf"),
              "huge_origin.urdf:4: <link name=\"a\"> <collision>: <origin xyz>: 2e+06" + bound));
    CHECK(has(load_error("bad/huge_scale.urdf"),
              "huge_scale.urdf:4: <link name=\"a\"> <collision>: <mesh scale>: 1e+07" + bound));
    CHECK(has(load_error("bad/huge_joint_origin.urdf"),
              "huge_joint_origin.urdf:5: <joint name=\"j\">: the joint <origin xyz>: 1e+300" +
                  bound));
    CHECK(has(load_error("bad/huge_prismatic.urdf"),
              "huge_prismatic.urdf:5: <joint name=\"slide\">: <limit lower=\"0\" "
              "upper=\"5e6\">: 5e+06" +
                  bound));
}
