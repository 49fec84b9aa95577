// Covering spheres (geometry/covering_spheres.hpp): every shipped body lies in the union of each
// level's spheres (mesh vertices, points on every triangle's edges and faces; random points of
// each primitive's solid), the fine spheres under the coarse sphere that holds a point hold it
// too; the fit's tightness is reported; the sphere tier gives the exact checker's verdicts; bad
// input is refused by name.
#include <doctest/doctest.h>

#include "pcaprm/collision/robot_checker.hpp"
#include "pcaprm/error.hpp"
#include "pcaprm/geometry/covering_spheres.hpp"
#include "pcaprm/robots/tx90_sah/model.hpp"
#include "pcaprm/urdf/urdf_robot.hpp"

#include "cluttered_scenes.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace pcaprm;
using geometry::primitive;
using geometry::shape_kind;
using geometry::sphere;
using geometry::sphere_cover;

namespace {

const std::filesystem::path source_root = PCAPRM_SOURCE_DIR;

[[nodiscard]] bool inside(const sphere& s, const Eigen::Vector3d& p) {
    return (p - s.centre).norm() <= s.radius;
}

// The property the sphere tier needs of a point p of the shape: a path from the root to a leaf
// of spheres that all hold it (the tier descends every touching sphere, so it reaches that leaf).
[[nodiscard]] bool covered(const sphere_cover& c, const Eigen::Vector3d& p, std::uint32_t n = 0) {
    if (!inside(c.nodes[n].s, p)) return false;
    const std::uint32_t k = c.nodes[n].child;
    return k == 0 || covered(c, p, k) || covered(c, p, k + 1);
}

// Points of the shape (shape frame): a mesh's vertices and points on every triangle's edges and
// face; a primitive's solid by rejection in its bounding box, and its box corners / axis ends.
std::vector<Eigen::Vector3d> points_of(const primitive& p, std::mt19937_64& rng) {
    std::vector<Eigen::Vector3d> out;
    const double r = p.size.x(), h = 0.5 * p.size.y();
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto solid = [&](const Eigen::Vector3d& half, auto&& in) {
        for (int n = 0; n < 3000;) {
            const Eigen::Vector3d q(u(rng) * half.x(), u(rng) * half.y(), u(rng) * half.z());
            if (in(q)) {
                out.push_back(q);
                ++n;
            }
        }
    };
    switch (p.kind) {
    case shape_kind::mesh: {
        const auto& m = *p.mesh;
        out = m.vertices;
        for (const auto& t : m.triangles) {
            const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
            constexpr int n = 6;
            for (int i = 0; i <= n; ++i)
                for (int j = 0; i + j <= n; ++j) {
                    const double x = double(i) / n, y = double(j) / n;
                    out.push_back(a + x * (b - a) + y * (c - a));
                }
        }
        break;
    }
    case shape_kind::box: {
        const Eigen::Vector3d half = 0.5 * p.size;
        for (int k = 0; k < 8; ++k)
            out.push_back(
                half.cwiseProduct(Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1)));
        solid(half, [](const Eigen::Vector3d&) { return true; });
        break;
    }
    case shape_kind::capsule:
        out.push_back(Eigen::Vector3d(0, 0, h + r));
        out.push_back(Eigen::Vector3d(r, 0, h));
        solid(Eigen::Vector3d(r, r, h + r), [&](const Eigen::Vector3d& q) {
            const double z = std::clamp(q.z(), -h, h);
            return (q - Eigen::Vector3d(0, 0, z)).norm() <= r;
        });
        break;
    case shape_kind::cylinder:
        out.push_back(Eigen::Vector3d(r, 0, h));
        out.push_back(Eigen::Vector3d(0, -r, -h));
        solid(Eigen::Vector3d(r, r, h),
              [&](const Eigen::Vector3d& q) { return std::hypot(q.x(), q.y()) <= r; });
        break;
    case shape_kind::sphere:
        out.push_back(Eigen::Vector3d(r, 0, 0));
        solid(Eigen::Vector3d::Constant(r),
              [&](const Eigen::Vector3d& q) { return q.norm() <= r; });
        break;
    }
    return out;
}

struct body_report {
    std::size_t bodies = 0, points = 0, outside = 0;
    double worst_overreach = 0.0; // leaves beyond the body's box / its bound's radius
};

void check_bodies(const std::string& robot, const std::vector<geometry::link_shape>& bodies,
                  body_report& rep) {
    std::mt19937_64 rng(5);
    for (const auto& ls : bodies) {
        const auto c = geometry::cover(ls.shape);
        CHECK(!c.nodes.empty());
        CHECK(c.leaves().size() <= (ls.shape.kind == shape_kind::mesh
                                        ? geometry::cover_options{}.leaves
                                        : geometry::cover_options{}.primitive_leaves));
        for (const auto& nd : c.nodes) // children come after their parent, in range
            CHECK((nd.child == 0 || nd.child + 1 < c.nodes.size()));
        std::size_t outside = 0;
        const auto pts = points_of(ls.shape, rng);
        for (const auto& q : pts)
            outside += covered(c, q) ? 0 : 1;
        CHECK_MESSAGE(outside == 0, robot << " body '" << ls.shape.name << "' ("
                                          << std::string(geometry::to_string(ls.shape.kind))
                                          << "): " << outside << " of " << pts.size()
                                          << " points outside its spheres");
        const auto fit = geometry::fit_of(ls.shape, c);
        MESSAGE(robot << " " << ls.shape.name << " ("
                      << std::string(geometry::to_string(ls.shape.kind)) << "): " << fit.leaves
                      << " leaves, depth " << fit.depth << ", leaf volume / shape "
                      << fit.leaf_volume / fit.shape_volume << ", overreach "
                      << fit.overreach * 1000 << " mm");
        rep.worst_overreach = std::max(rep.worst_overreach, fit.overreach / c.bound().radius);
        rep.bodies += 1;
        rep.points += pts.size();
        rep.outside += outside;
    }
}

using pcaprm_test::panda;

} // namespace

TEST_CASE("covering spheres contain every shipped body, level by level (TX90 + SAH, Panda, "
          "planar arm)") {
    body_report tx90, pd, planar;
    check_bodies("tx90_sah", robots::tx90_sah::collision_bodies(), tx90);
    check_bodies("panda", panda().collision_bodies(), pd);
    robots::urdf_robot_options o;
    o.urdf = source_root / "tests" / "data" / "urdf" / "planar_arm.urdf";
    check_bodies("planar", robots::load_urdf_robot(o).collision_bodies(), planar);
    CHECK(tx90.bodies >= 20);
    CHECK(pd.bodies >= 10);
    CHECK(planar.bodies >= 2);
    CHECK(tx90.outside + pd.outside + planar.outside == 0);
    // Tight: no leaf leaves a Panda body's box by more than 0.3 of its bound's radius (the bound
    // itself leaves it by up to the radius; measured 0.23, link5's 42 mm).
    CHECK(pd.worst_overreach < 0.3);
    MESSAGE("points tested: " << tx90.points + pd.points + planar.points
                              << "; worst overreach / bound radius: tx90 " << tx90.worst_overreach
                              << ", panda " << pd.worst_overreach);
}

TEST_CASE("covering spheres: degenerate meshes and extreme sizes stay covered; bad input refused") {
    std::mt19937_64 rng(9);
    // A mesh whose triangles all collapse on one point, and a needle.
    auto point = std::make_shared<geometry::triangle_mesh>();
    point->vertices = {Eigen::Vector3d(0.3, -0.2, 0.1)};
    point->triangles = {{0, 0, 0}};
    const auto pc =
        geometry::cover(primitive::triangles(point, Eigen::Isometry3d::Identity(), "pt"));
    CHECK(covered(pc, point->vertices[0]));
    for (const double scale : {1e-9, 1.0, 1e6}) {
        auto needle = std::make_shared<geometry::triangle_mesh>();
        needle->vertices = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(scale, 0, 0),
                            Eigen::Vector3d(scale, 1e-3 * scale, 0), Eigen::Vector3d(0, 0, scale)};
        needle->triangles = {{0, 1, 2}, {0, 2, 3}, {1, 3, 2}};
        const auto p = primitive::triangles(needle, Eigen::Isometry3d::Identity(), "needle");
        const auto c = geometry::cover(p);
        for (const auto& q : points_of(p, rng))
            CHECK_MESSAGE(covered(c, q), "scale " << scale);
        const auto b = primitive::box(Eigen::Vector3d(scale, 2 * scale, 0.5 * scale),
                                      Eigen::Isometry3d::Identity(), "b");
        const auto cb = geometry::cover(b);
        for (const auto& q : points_of(b, rng))
            CHECK_MESSAGE(covered(cb, q), "box scale " << scale);
    }
    const auto nan = primitive::box(Eigen::Vector3d(1, NAN, 1), Eigen::Isometry3d::Identity(), "n");
    CHECK_THROWS_WITH_AS((void)geometry::cover(nan), doctest::Contains("'n' has a NaN or Inf size"),
                         error);
    geometry::cover_options zero;
    zero.leaves = 0;
    CHECK_THROWS_WITH_AS(
        (void)geometry::cover(primitive::sphere(1.0, Eigen::Vector3d::Zero(), "s"), zero),
        doctest::Contains("leaves must be >= 1"), error);
    geometry::cover_options no_primitive_leaves;
    no_primitive_leaves.primitive_leaves = 0;
    CHECK_THROWS_WITH_AS((void)geometry::cover(primitive::box(Eigen::Vector3d::Ones(),
                                                              Eigen::Isometry3d::Identity(), "b"),
                                               no_primitive_leaves),
                         doctest::Contains("'b': covering sphere leaves must be >= 1"), error);
    geometry::cover_options nan_margin;
    nan_margin.margin = NAN;
    CHECK_THROWS_WITH_AS(
        (void)geometry::cover(primitive::sphere(1.0, Eigen::Vector3d::Zero(), "s"), nan_margin),
        doctest::Contains("margin must be >= 0"), error);
}

namespace {

// The sphere tier against the checker without it, on n random configurations of `robot` in a
// cluttered random scene of boxes, cylinders, capsules and spheres around it (`reach` metres).
template <class Robot>
void differential(const Robot& robot, double reach, double size, int n, const char* name) {
    const std::vector<primitive> scene = pcaprm_test::clutter(reach, size, 21);
    std::mt19937_64 rng(21);
    auto with = collision::make_robot_checker(robot, scene);
    auto without = collision::make_robot_checker(robot, scene);
    without.set_sphere_tier(false);
    int disagree = 0, colliding = 0;
    for (int k = 0; k < n; ++k) {
        Eigen::VectorXd q(robot.dimension());
        for (Eigen::Index j = 0; j < q.size(); ++j)
            q[j] = std::uniform_real_distribution<double>(robot.lower()[j], robot.upper()[j])(rng);
        const bool a = with.is_valid(q), b = without.is_valid(q);
        disagree += a != b;
        colliding += !b;
    }
    // NaN in a configuration: not free, with or without the tier (errors.md s5).
    Eigen::VectorXd bad = Eigen::VectorXd::Zero(robot.dimension());
    bad[0] = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(with.is_valid(bad));
    CHECK_FALSE(without.is_valid(bad));
    MESSAGE(std::string(name) << ": colliding " << colliding << " of " << n
                              << "; sphere tier: " << with.sphere_tests() << " pair tests, "
                              << with.sphere_apart() << " proved apart; FCL calls "
                              << with.fcl_calls() << " vs " << without.fcl_calls());
    CHECK(disagree == 0);
    CHECK(colliding > n / 100); // cluttered enough to test both verdicts
    CHECK(colliding < n * 19 / 20);
    CHECK(with.sphere_apart() > with.sphere_tests() / 4); // the tier does decide pairs
    CHECK(with.fcl_calls() < without.fcl_calls());
}

} // namespace

TEST_CASE("the sphere tier gives the exact checker's verdicts (random configurations, cluttered "
          "scenes: the Panda and the mixed-joints arm's meshes)") {
    differential(panda(), 0.8, 0.3, 4000, "panda");
    differential(pcaprm_test::mixed_arm(), 0.9, 0.3, 4000, "mixed_joints");
}
