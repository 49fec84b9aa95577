// Certified motions on URDF robots (collision/certified_motion.hpp): a thin plate between two
// samples that the sampled re-check misses and the certified check finds; displacement bounds
// against finite differences of FK (revolute, continuous, prismatic and mimic joints; the Panda's
// meshes); random Panda edges against 1e-5 rad sampling; the bad inputs of docs/errors.md.
#include <doctest/doctest.h>

#include "pcaprm/collision/certified_motion.hpp"
#include "pcaprm/collision/robot_checker.hpp"
#include "pcaprm/error.hpp"
#include "pcaprm/planner/path_tools.hpp"
#include "pcaprm/space/box_space.hpp"
#include "pcaprm/urdf/urdf_robot.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

using namespace pcaprm;
using robots::urdf_robot;
using robots::urdf_robot_options;

namespace {

const std::filesystem::path source_root = PCAPRM_SOURCE_DIR;

// A one-joint arm: a 0.5 mm sphere 2 m from a vertical axis (the "fingertip"), nothing else.
urdf_robot sweeping_arm() {
    const auto dir =
        std::filesystem::temp_directory_path() / ("pcaprm_certified_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto file = dir / "sweep.urdf";
    std::ofstream(file) << R"(<?xml version="1.0"?>
<robot name="sweep">
  <link name="base"/>
  <link name="arm">
    <collision><origin xyz="2 0 0"/><geometry><sphere radius="0.0005"/></geometry></collision>
  </link>
  <joint name="turn" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
)";
    urdf_robot_options o;
    o.urdf = file;
    auto r = robots::load_urdf_robot(o);
    std::filesystem::remove_all(dir);
    return r;
}

Eigen::VectorXd random_in(const urdf_robot& r, std::mt19937_64& rng) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(r.dimension()));
    for (Eigen::Index k = 0; k < q.size(); ++k)
        q[k] = std::uniform_real_distribution<double>(r.lower()[k], r.upper()[k])(rng);
    return q;
}

// Every mesh vertex, box corner, sphere pole (link frame) of a body.
std::vector<Eigen::Vector3d> body_points(const geometry::primitive& p) {
    std::vector<Eigen::Vector3d> out;
    const auto& s = p.size;
    switch (p.kind) {
    case geometry::shape_kind::mesh:
        for (const auto& v : p.mesh->vertices)
            out.push_back(p.pose * v);
        break;
    case geometry::shape_kind::box:
        for (int k = 0; k < 8; ++k)
            out.push_back(p.pose * Eigen::Vector3d((k & 1 ? 0.5 : -0.5) * s.x(),
                                                   (k & 2 ? 0.5 : -0.5) * s.y(),
                                                   (k & 4 ? 0.5 : -0.5) * s.z()));
        break;
    default:
        for (int k = 0; k < 3; ++k)
            for (int e = -1; e <= 1; e += 2) {
                Eigen::Vector3d v = Eigen::Vector3d::Zero();
                v(k) = e * s.x();
                out.push_back(p.pose * v);
            }
        if (p.kind != geometry::shape_kind::sphere) {
            out.push_back(p.pose * Eigen::Vector3d(0, 0, 0.5 * s.y()));
            out.push_back(p.pose * Eigen::Vector3d(0, 0, -0.5 * s.y()));
        }
    }
    return out;
}

// The largest ratio of the measured motion of any body point to its bound over random motions.
double worst_ratio(const urdf_robot& r, int motions, std::uint64_t seed) {
    const auto& bodies = r.collision_bodies();
    const robots::displacement_bound bound(r.kinematic_tree(), r.dof(), bodies);
    std::vector<std::vector<Eigen::Vector3d>> pts;
    for (const auto& b : bodies)
        pts.push_back(body_points(b.shape));
    std::mt19937_64 rng(seed);
    double worst = 0.0;
    urdf_robot::frames_type f0, ft;
    for (int it = 0; it < motions; ++it) {
        const Eigen::VectorXd a = random_in(r, rng);
        Eigen::VectorXd b = random_in(r, rng);
        if (it % 2) b = a + 0.05 * (b - a); // short motions too
        r.link_frames(a, f0);
        std::vector<double> moved(bodies.size(), 0.0);
        for (int k = 1; k <= 48; ++k) {
            r.link_frames(a + (k / 48.0) * (b - a), ft);
            for (std::size_t s = 0; s < bodies.size(); ++s)
                for (const auto& p : pts[s])
                    moved[s] = std::max(moved[s],
                                        (ft[bodies[s].link] * p - f0[bodies[s].link] * p).norm());
        }
        for (std::size_t s = 0; s < bodies.size(); ++s) {
            const double m = robots::displacement_bound::bound(bound.row(s), b - a);
            CHECK(moved[s] <= m);
            if (m > 0.0) worst = std::max(worst, moved[s] / m);
        }
        // Pairs of bodies (every two in a row): their relative motion.
        for (std::size_t s = 0; s + 1 < bodies.size(); s += 2) {
            const std::size_t t = s + 1;
            const double m = robots::displacement_bound::bound(bound.pair_row(s, t), b - a);
            double rel = 0.0;
            for (int k = 1; k <= 48; ++k) {
                r.link_frames(a + (k / 48.0) * (b - a), ft);
                for (std::size_t i = 0; i < pts[s].size(); i += 1 + pts[s].size() / 40)
                    for (std::size_t j = 0; j < pts[t].size(); j += 1 + pts[t].size() / 40) {
                        const auto& p = pts[s][i];
                        const auto& q = pts[t][j];
                        const Eigen::Vector3d d0 = f0[bodies[s].link] * p - f0[bodies[t].link] * q;
                        const Eigen::Vector3d d1 = ft[bodies[s].link] * p - ft[bodies[t].link] * q;
                        // What the certified check relies on: the distance of any two points
                        // changes by at most the pair's bound (the ancestors' rotation turns the
                        // vector between them, but does not change its length).
                        rel = std::max(rel, std::abs(d1.norm() - d0.norm()));
                    }
            }
            CHECK(rel <= m + 1e-12); // bodies on one link: 0, to the FK's rounding
        }
    }
    return worst;
}

} // namespace

TEST_CASE("certified: a 0.3 mm plate between two 0.001 rad samples: sampled misses it, "
          "certified finds it") {
    const auto arm = sweeping_arm();
    // The fingertip moves 2 mm per 0.001 rad; the plate stands across its path between the
    // samples at 0.010 and 0.011 rad, 0.3 mm thick, radial.
    const double angle = 0.0105;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.translation() = pose.linear() * Eigen::Vector3d(2.0, 0.0, 0.0);
    const auto plate = geometry::primitive::box({0.004, 0.0003, 0.004}, pose, "plate");
    const auto space = box_space<>(arm.lower(), arm.upper());
    const std::vector<Eigen::VectorXd> path{Eigen::VectorXd::Constant(1, 0.0),
                                            Eigen::VectorXd::Constant(1, 0.02)};
    auto checker = collision::make_robot_checker(arm, {plate});
    const auto sampled = verify_path(space, checker, path, 0.001);
    CHECK(sampled.valid); // today's re-check: "free"
    collision::motion_certifier cert(collision::make_robot_checker(arm, {plate}));
    const auto c = cert.certify(path[0], path[1]);
    CHECK(c.status == collision::motion_status::collision);
    CHECK(c.body == "arm");
    CHECK(c.other == "plate");
    CHECK(std::abs(c.t * 0.02 - angle) < 0.0005); // where the plate stands
    CHECK(c.free_until <= c.t);
    CHECK(!checker.is_valid(path[0] + c.t * (path[1] - path[0])));
    // The path as a whole, and through check_path.
    const auto v = collision::check_path(space, collision::make_robot_checker(arm, {plate}), path,
                                         path_check::certified, 0.001);
    CHECK(!v.valid);
    CHECK(!v.certified);
    CHECK(v.detail.find("collision in segment 0") == 0);
    CHECK(v.detail.find("arm with plate") != std::string::npos);
    // Moved 3 mm above the fingertip's path, the plate is missed by both, and certified.
    pose.translation().z() += 0.003;
    const auto above = geometry::primitive::box({0.004, 0.0003, 0.004}, pose, "plate");
    collision::motion_certifier clear(collision::make_robot_checker(arm, {above}));
    CHECK(clear.certify(path[0], path[1]).certified());
}

TEST_CASE("certified: URDF displacement bounds hold (planar arm, mixed joints, Panda)") {
    const auto data = source_root / "tests" / "data" / "urdf";
    urdf_robot_options planar;
    planar.urdf = data / "planar_arm.urdf";
    const double w1 = worst_ratio(robots::load_urdf_robot(planar), 300, 1);
    urdf_robot_options mixed; // continuous, prismatic and a mimic joint
    mixed.urdf = data / "mixed_joints.urdf";
    mixed.package_path = {data / "pkgroot"};
    const double w2 = worst_ratio(robots::load_urdf_robot(mixed), 300, 2);
    urdf_robot_options panda;
    panda.urdf = source_root / "data" / "robots" / "panda" / "panda.urdf";
    panda.srdf = source_root / "data" / "robots" / "panda" / "panda.srdf";
    panda.group = "panda_arm";
    const double w3 = worst_ratio(robots::load_urdf_robot(panda), 60, 3);
    MESSAGE("largest motion / bound: planar " << w1 << ", mixed " << w2 << ", panda " << w3);
    CHECK(w1 <= 1.0);
    CHECK(w2 <= 1.0);
    CHECK(w3 <= 1.0);
}

TEST_CASE("certified: random Panda edges among boxes: certified edges are free at 1e-5 rad") {
    urdf_robot_options o;
    o.urdf = source_root / "data" / "robots" / "panda" / "panda.urdf";
    o.srdf = source_root / "data" / "robots" / "panda" / "panda.srdf";
    o.group = "panda_arm";
    const auto panda = robots::load_urdf_robot(o);
    // A shelf-like scene in front of the arm: a table top, a back wall and a shelf board.
    std::vector<geometry::primitive> scene;
    const auto at = [](double x, double y, double z) {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translation() << x, y, z;
        return t;
    };
    scene.push_back(geometry::primitive::box({0.8, 1.2, 0.04}, at(0.6, 0.0, 0.1), "table"));
    scene.push_back(geometry::primitive::box({0.04, 1.2, 0.9}, at(0.95, 0.0, 0.55), "wall"));
    scene.push_back(geometry::primitive::box({0.5, 1.2, 0.02}, at(0.7, 0.0, 0.3), "board"));
    scene.push_back(geometry::primitive::cylinder(0.03, 0.2, at(0.45, 0.1, 0.45), "can"));
    scene.push_back(geometry::primitive::sphere(0.05, {0.3, -0.2, 0.55}, "ball"));
    auto checker = collision::make_robot_checker(panda, scene);
    collision::motion_certifier cert(collision::make_robot_checker(panda, scene));
    const auto space = box_space<>(panda.lower(), panda.upper());
    std::mt19937_64 rng(9);
    std::normal_distribution<double> n01;
    std::size_t edges = 0, certified = 0, collided = 0, dense_colliding = 0, rejected = 0;
    const Eigen::VectorXd ready = panda.named_state("ready");
    for (int it = 0; it < 20000 && edges < 160; ++it) {
        Eigen::VectorXd a =
            panda.clamp(ready + 0.5 * Eigen::VectorXd::NullaryExpr(7, [&] { return n01(rng); }));
        if (!checker.is_valid(a)) {
            ++rejected;
            continue;
        }
        const double len = it % 2 ? 0.01 : 0.04; // about 0.03 and 0.1 rad
        Eigen::VectorXd b =
            panda.clamp(a + len * Eigen::VectorXd::NullaryExpr(7, [&] { return n01(rng); }));
        ++edges; // b may collide: the check finds it there or before
        const auto c = cert.certify(a, b);
        const bool dense = verify_path(space, checker, std::vector{a, b}, 1e-5).valid;
        dense_colliding += !dense;
        if (c.certified()) {
            ++certified;
            CHECK(dense);
        }
        if (c.status == collision::motion_status::collision) {
            ++collided;
            CHECK(!checker.is_valid(a + c.t * (b - a)));
        }
        if (!dense) CHECK(!c.certified());
    }
    MESSAGE(rejected << " colliding starts drawn; " << edges << " edges: " << certified
                     << " certified, " << collided << " collision, dense sampling finds "
                     << dense_colliding << " colliding");
    CHECK(edges == 160);
    CHECK(certified >= 80);
    CHECK(dense_colliding >= 5);
    CHECK(collided == dense_colliding); // every colliding edge found, none invented
}

TEST_CASE("certified errors: NaN motions, bad options, robots without a bound, undecided") {
    const auto arm = sweeping_arm();
    collision::motion_certifier cert(collision::make_robot_checker(arm, {}));
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
    // c1: a NaN or infinite coordinate: undecided with the reason, never certified.
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        const auto c = cert.certify(zero, Eigen::VectorXd::Constant(1, bad));
        CHECK(c.status == collision::motion_status::undecided);
        CHECK(c.reason == "a coordinate of the motion is NaN or infinite");
    }
    // c2: a minimum step that is zero, negative or not finite; no query budget; a bad margin.
    for (const double step : {0.0, -1e-6, std::numeric_limits<double>::quiet_NaN()}) {
        collision::certifier_options o;
        o.min_step = step;
        CHECK_THROWS_WITH_AS(
            (void)collision::motion_certifier(collision::make_robot_checker(arm, {}), o),
            "pcaprm: invalid parameter: certified motion: min_step must be a "
            "finite number > 0",
            error);
    }
    collision::certifier_options no_budget;
    no_budget.max_queries = 0;
    CHECK_THROWS_AS(
        (void)collision::motion_certifier(collision::make_robot_checker(arm, {}), no_budget),
        error);
    // c3: a grazing contact (the fingertip touches a box face along the motion, 1e-9 m away):
    // undecided below min_step, with the pair, not certified and not a collision.
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() << 0.0, 0.0, 0.0005 + 0.05 + 1e-9; // the sphere's top at z = 0.0005
    const auto lid = geometry::primitive::box({6.0, 6.0, 0.1}, pose, "lid");
    collision::certifier_options coarse;
    coarse.min_step = 1e-4;
    collision::motion_certifier graze(collision::make_robot_checker(arm, {lid}), coarse);
    const auto g = graze.certify(zero, Eigen::VectorXd::Constant(1, 0.5));
    CHECK(g.status == collision::motion_status::undecided);
    CHECK(g.other == "lid");
    CHECK(g.reason == "a pair is not proved free on an interval shorter than min_step");
    // c5: the query budget spent: undecided, named.
    collision::certifier_options tiny;
    tiny.max_queries = 3;
    tiny.min_step = 1e-9;
    collision::motion_certifier poor(collision::make_robot_checker(arm, {lid}), tiny);
    const auto pq = poor.certify(zero, Eigen::VectorXd::Constant(1, 0.5));
    CHECK(pq.status == collision::motion_status::undecided);
    CHECK(pq.reason == "the clearance query budget (max_queries) is spent");
}
