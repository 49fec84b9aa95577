// Certified motions (collision/certified_motion.hpp) on the TX90 + SAH: clearance lower bounds
// never above FCL's distance, displacement bounds never below the motion of any point (finite
// differences of FK), and certified edges that dense sampling cannot fault.
#include <doctest/doctest.h>

#include "pcaprm/apps/task_files.hpp"
#include "pcaprm/apps/tx90_sah_checker.hpp"
#include "pcaprm/collision/certified_motion.hpp"
#include "pcaprm/geometry/clearance.hpp"
#include "pcaprm/planner/path_tools.hpp"
#include "pcaprm/space/box_space.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace pcaprm;
using robots::tx90_sah;
using config = tx90_sah::configuration;

namespace {

// Points on the surface of a shape (link frame): box corners and face centres, a capsule's or
// cylinder's end caps and rims, a sphere's poles, every mesh vertex.
std::vector<Eigen::Vector3d> surface_points(const geometry::primitive& p) {
    using geometry::shape_kind;
    std::vector<Eigen::Vector3d> out;
    const auto& s = p.size;
    switch (p.kind) {
    case shape_kind::box:
        for (int k = 0; k < 27; ++k)
            out.push_back(p.pose * Eigen::Vector3d((k % 3 - 1) * 0.5 * s.x(),
                                                   ((k / 3) % 3 - 1) * 0.5 * s.y(),
                                                   (k / 9 - 1) * 0.5 * s.z()));
        break;
    case shape_kind::capsule:
    case shape_kind::cylinder:
        for (int e = -1; e <= 1; e += 2)
            for (int k = 0; k < 8; ++k) {
                const double a = k * std::numbers::pi / 4;
                out.push_back(p.pose * Eigen::Vector3d(s.x() * std::cos(a), s.x() * std::sin(a),
                                                       e * 0.5 * s.y()));
            }
        if (p.kind == shape_kind::capsule)
            for (int e = -1; e <= 1; e += 2)
                out.push_back(p.pose * Eigen::Vector3d(0, 0, e * (0.5 * s.y() + s.x())));
        break;
    case shape_kind::sphere:
        for (int k = 0; k < 3; ++k)
            for (int e = -1; e <= 1; e += 2) {
                Eigen::Vector3d v = Eigen::Vector3d::Zero();
                v(k) = e * s.x();
                out.push_back(p.pose * v);
            }
        break;
    case shape_kind::mesh:
        for (const auto& v : p.mesh->vertices)
            out.push_back(p.pose * v);
        break;
    }
    return out;
}

config random_config(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    config q;
    for (auto& x : q)
        x = u(rng);
    return q;
}

} // namespace

TEST_CASE("certified: clearance lower bounds never exceed FCL's distance; close when apart") {
    // Random placed pairs of every primitive kind; FCL's distance as the reference.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0), sz(0.02, 0.4);
    const geometry::shape_kind kinds[] = {geometry::shape_kind::box, geometry::shape_kind::capsule,
                                          geometry::shape_kind::cylinder,
                                          geometry::shape_kind::sphere};
    int apart = 0, tight = 0;
    double worst_excess = -1.0;
    for (int it = 0; it < 4000; ++it) {
        geometry::primitive a, b;
        for (auto* p : {&a, &b}) {
            p->kind = kinds[rng() % 4];
            p->size = Eigen::Vector3d(sz(rng), sz(rng), sz(rng));
            p->pose = Eigen::Isometry3d::Identity();
            p->pose.linear() =
                Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
            p->pose.translation() = 0.6 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        }
        // The FCL checker's distance on a one-obstacle scene, from a robot that does not move.
        const auto ga = collision::fcl_detail::make_geometry(a);
        const auto gb = collision::fcl_detail::make_geometry(b);
        fcl::DistanceRequestd req;
        fcl::DistanceResultd res;
        const double d = fcl::distance(ga.get(), a.pose, gb.get(), b.pose, req, res);
        geometry::narrow::convex ca{a.kind, &a.size, &a.pose, nullptr, 0};
        geometry::narrow::convex cb{b.kind, &b.size, &b.pose, nullptr, 0};
        const auto lb = geometry::narrow::clearance_lower_bound(ca, cb);
        if (d <= 0.0) {
            CHECK(lb.lower <= 1e-6);
            continue;
        }
        ++apart;
        // FCL's GJK is itself within ~1e-6 m of the distance.
        worst_excess = std::max(worst_excess, lb.lower - d);
        CHECK(lb.lower <= d + 2e-6);
        if (lb.lower >= d - 1e-4) ++tight;
    }
    MESSAGE("apart pairs " << apart << ", bound within 0.1 mm of FCL's distance: " << tight
                           << ", worst bound - distance " << worst_excess);
    CHECK(apart > 1000);
    CHECK(tight >= apart * 95 / 100);
}

TEST_CASE("certified: TX90 + SAH displacement bounds hold against finite differences of FK") {
    const auto model = tx90_sah::placed_at(0.3, -0.2);
    const auto shapes = tx90_sah::collision_bodies();
    const robots::displacement_bound bound(model.kinematic_tree(), tx90_sah::dof(), shapes);
    std::vector<std::vector<Eigen::Vector3d>> pts;
    for (const auto& s : shapes)
        pts.push_back(surface_points(s.shape));
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n01;
    double worst = 0.0, mean_ratio = 0.0;
    int count = 0;
    tx90_sah::frames_type f0, ft;
    for (int it = 0; it < 400; ++it) {
        const config a = random_config(rng);
        config b = a;
        const double len = it % 2 ? 0.02 : 0.3; // short and long motions
        for (auto& x : b)
            x += len * n01(rng) / std::sqrt(11.0);
        b = b.cwiseMax(0.0).cwiseMin(1.0);
        model.link_frames(a, f0);
        std::vector<double> moved(shapes.size(), 0.0);
        for (int k = 1; k <= 64; ++k) {
            model.link_frames(a + (k / 64.0) * (b - a), ft);
            for (std::size_t s = 0; s < shapes.size(); ++s)
                for (const auto& p : pts[s])
                    moved[s] = std::max(moved[s],
                                        (ft[shapes[s].link] * p - f0[shapes[s].link] * p).norm());
        }
        for (std::size_t s = 0; s < shapes.size(); ++s) {
            const double m = robots::displacement_bound::bound(bound.row(s), b - a);
            CHECK(moved[s] <= m);
            if (m > 0) {
                worst = std::max(worst, moved[s] / m);
                mean_ratio += moved[s] / m;
                ++count;
            }
        }
    }
    MESSAGE("largest displacement / bound " << worst << ", mean " << mean_ratio / count);
    CHECK(worst <= 1.0);
}

TEST_CASE("certified: the shipped tasks' random edges: certified edges are free at 1e-5") {
    // Short edges from random free configurations near each task's goal (where clearance is
    // low): every certified edge is sampled at 1e-5 controls and must be free; every edge that
    // sampling finds colliding must not be certified.
    const auto space = box_space<tx90_sah::dimension>::unit_cube();
    std::size_t certified = 0, colliding = 0, undecided = 0, edges = 0;
    for (const char* name : {"t-object", "yellow-can"}) {
        const auto task = apps::load_task(name);
        auto checker = apps::make_tx90_sah_checker(task);
        collision::motion_certifier cert(apps::make_tx90_sah_checker(task));
        std::mt19937_64 rng(3);
        std::normal_distribution<double> n01;
        int here = 0;
        for (int it = 0; it < 20000 && here < 150; ++it) {
            config a = task.goal, b;
            const double spread = it % 2 ? 0.004 : 0.015;
            for (auto& x : a)
                x += spread * n01(rng);
            a = a.cwiseMax(0.0).cwiseMin(1.0);
            if (!checker.is_valid(a)) continue;
            b = a;
            const double step = it % 4 < 2 ? 0.003 : 0.012;
            for (auto& x : b)
                x += step * n01(rng);
            b = b.cwiseMax(0.0).cwiseMin(1.0);
            if (!checker.is_valid(b)) continue;
            ++edges;
            ++here;
            const auto c = cert.certify(a, b);
            const bool dense_free = verify_path(space, checker, std::vector{a, b}, 1e-5).valid;
            if (c.certified()) {
                ++certified;
                CHECK(dense_free);
            } else if (c.status == collision::motion_status::collision) {
                ++colliding;
                CHECK(!checker.is_valid(a + c.t * (b - a)));
            } else {
                ++undecided;
            }
            if (!dense_free) CHECK(!c.certified());
        }
    }
    MESSAGE(edges << " edges: " << certified << " certified, " << colliding << " collision, "
                  << undecided << " undecided");
    CHECK(edges >= 100);
    CHECK(certified >= edges / 4);
    CHECK(colliding >= 1);
}

namespace {
// A robot with no kinematic tree: one link turning about z with a sphere on it.
struct turning_sphere {
    using configuration = Eigen::Matrix<double, 1, 1>;
    static constexpr std::size_t link_count = 1;
    using frames_type = std::array<Eigen::Isometry3d, 1>;
    void link_frames(const configuration& q, frames_type& out) const noexcept {
        out[0] = Eigen::Isometry3d(Eigen::AngleAxisd(q(0), Eigen::Vector3d::UnitZ()));
    }
};
} // namespace

TEST_CASE("certified error c4: a robot with no displacement bound is sampled, and says so") {
    static_assert(!robots::has_kinematic_tree<turning_sphere>);
    static_assert(
        !motion_certifying<collision::fcl_checker<turning_sphere>, turning_sphere::configuration>);
    static_assert(motion_certifying<apps::tx90_sah_checker, config>);
    const std::vector<geometry::link_shape> body{
        {0, geometry::primitive::sphere(0.1, Eigen::Vector3d(1, 0, 0), "ball")}};
    collision::fcl_checker<turning_sphere> checker(turning_sphere{}, body, {}, {});
    const box_space<1> space(Eigen::Matrix<double, 1, 1>(-1.0), Eigen::Matrix<double, 1, 1>(1.0));
    const std::vector<turning_sphere::configuration> path{turning_sphere::configuration(0.0),
                                                          turning_sphere::configuration(0.5)};
    const auto v = collision::check_path(space, checker, path, path_check::certified, 0.01);
    CHECK(v.valid);      // free at the samples
    CHECK(!v.certified); // but not a proof
    CHECK(v.detail == "not certified: the robot gives no displacement bound (sampled instead)");
}
