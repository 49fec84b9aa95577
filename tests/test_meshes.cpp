// Triangle-mesh obstacles (geometry/triangle_mesh.hpp, the FCL checker's BVH models): OBJ and
// STL read as written, errors that name the file and line, and a mesh box that collides exactly
// where the primitive box does.
#include <doctest/doctest.h>

#include "pcaprm/apps/task_files.hpp"
#include "pcaprm/apps/tx90_sah_checker.hpp"
#include "pcaprm/geometry/triangle_mesh.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <sys/stat.h>

using namespace pcaprm;

namespace {
// A w x d x h box centred at the origin: 8 vertices, 6 quads.
std::string box_obj(double w, double d, double h) {
    std::ostringstream s;
    s.precision(17);
    s << "# a box\no box\n";
    for (int i = 0; i < 8; ++i)
        s << "v " << ((i & 1) ? 0.5 : -0.5) * w << ' ' << ((i & 2) ? 0.5 : -0.5) * d << ' '
          << ((i & 4) ? 0.5 : -0.5) * h << "\n";
    s << "vn 0 0 1\n"
         "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2/1/1 4/1/1 8/1/1 6/1/1\n";
    return s.str();
}

std::string binary_stl(const std::vector<std::array<float, 9>>& tris) {
    std::string b(80, ' ');
    const auto n = static_cast<std::uint32_t>(tris.size());
    b.append(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : tris) {
        const float normal[3] = {0, 0, 0};
        b.append(reinterpret_cast<const char*>(normal), 12);
        b.append(reinterpret_cast<const char*>(t.data()), 36);
        b.append(2, '\0');
    }
    return b;
}

std::string error_of(auto&& f) {
    try {
        f();
    } catch (const pcaprm::error& e) {
        return e.what();
    }
    return "no error";
}
} // namespace

TEST_CASE("read_obj: vertices, polygons fanned into triangles, v/vt/vn and negative indices") {
    std::istringstream in(box_obj(0.2, 0.04, 0.04));
    const auto m = geometry::read_obj(in, "box.obj");
    CHECK(m.vertices.size() == 8);
    CHECK(m.triangles.size() == 12);
    CHECK(m.lower().isApprox(Eigen::Vector3d(-0.1, -0.02, -0.02)));
    CHECK(m.upper().isApprox(Eigen::Vector3d(0.1, 0.02, 0.02)));
    std::istringstream neg("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
    const auto t = geometry::read_obj(neg, "neg.obj");
    REQUIRE(t.triangles.size() == 1);
    CHECK(t.triangles[0] == std::array<std::uint32_t, 3>{0, 1, 2});
}

TEST_CASE("read_obj / read_stl errors name the file and the line") {
    const auto obj = [](const char* text) {
        return error_of([&] {
            std::istringstream in(text);
            (void)geometry::read_obj(in, "m.obj");
        });
    };
    CHECK(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n") ==
          "pcaprm: invalid parameter: m.obj:4: face index 9 out of range (3 vertices)");
    CHECK(obj("v 0 0 0\nv 1 0 0\nf 1 2\n") ==
          "pcaprm: invalid parameter: m.obj:3: a face needs 3 or more vertices, got 2");
    CHECK(obj("v 0 0\n") == "pcaprm: invalid parameter: m.obj:1: a vertex needs 3 numbers");
    CHECK(obj("v 0 0 0\nf 1 x 1\n") == "pcaprm: invalid parameter: m.obj:2: bad face index 'x'");
    CHECK(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\n") == "pcaprm: invalid parameter: m.obj: no triangles");
    CHECK(obj("v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n") ==
          "pcaprm: invalid parameter: m.obj: every triangle has zero area");
    CHECK(error_of([] {
              (void)geometry::read_stl("hello", "m.stl");
          }).find("m.stl: not an STL file") != std::string::npos);
    CHECK(error_of([] {
              (void)geometry::read_stl("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                       "vertex 1 0 0\nendloop\n",
                                       "m.stl");
          }) == "pcaprm: invalid parameter: m.stl:6: a facet needs 3 vertices, got 2");
    CHECK(error_of([] {
              (void)geometry::load_mesh("shape.ply");
          }).find("unknown mesh format '.ply' (.obj or .stl)") != std::string::npos);
    CHECK(error_of([] {
              (void)geometry::load_mesh("/no/such/mesh.obj");
          }).find("/no/such/mesh.obj: mesh file missing") != std::string::npos);
}

TEST_CASE("read_stl: binary and ASCII give the same triangles; load_mesh scales") {
    const std::vector<std::array<float, 9>> tris{{0, 0, 0, 1, 0, 0, 0, 1, 0},
                                                 {0, 0, 0, 0, 1, 0, 0, 0, 1}};
    const auto bin = geometry::read_stl(binary_stl(tris), "b.stl");
    const auto ascii = geometry::read_stl("solid t\n facet normal 0 0 1\n  outer loop\n"
                                          "   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
                                          "  endloop\n endfacet\n facet normal 1 0 0\n"
                                          "  outer loop\n   vertex 0 0 0\n   vertex 0 1 0\n"
                                          "   vertex 0 0 1\n  endloop\n endfacet\nendsolid t\n",
                                          "a.stl");
    REQUIRE(bin.triangles.size() == 2);
    REQUIRE(ascii.triangles.size() == 2);
    for (std::size_t i = 0; i < bin.vertices.size(); ++i)
        CHECK(bin.vertices[i] == ascii.vertices[i]);
    const auto dir = std::filesystem::temp_directory_path() / "pcaprm_test_meshes";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "t.STL", std::ios::binary) << binary_stl(tris);
    const auto scaled = geometry::load_mesh(dir / "t.STL", Eigen::Vector3d(2, 3, 4));
    CHECK(scaled.upper() == Eigen::Vector3d(2, 3, 4));
    CHECK(scaled.scale == Eigen::Vector3d(2, 3, 4));
}

TEST_CASE("a mesh box collides exactly where the primitive box does (t-object, near the goal)") {
    auto t = apps::load_task("t-object");
    auto bar = std::find_if(t.obstacles.begin(), t.obstacles.end(),
                            [](const auto& o) { return o.name == "t-bar"; });
    REQUIRE(bar != t.obstacles.end());
    auto meshed = t;
    auto& o = meshed.obstacles[static_cast<std::size_t>(bar - t.obstacles.begin())];
    std::istringstream in(box_obj(o.dims.x(), o.dims.y(), o.dims.z()));
    o.kind = tasks::obstacle_kind::mesh;
    o.mesh = std::make_shared<const geometry::triangle_mesh>(geometry::read_obj(in, "bar.obj"));
    auto boxes = apps::make_tx90_sah_checker(t);
    auto mesh = apps::make_tx90_sah_checker(meshed);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n01;
    int collisions = 0, disagreements = 0;
    for (int k = 0; k < 3000; ++k) {
        // Around the goal, where the fingers wrap the T's stem under the bar.
        robots::tx90_sah::configuration c = t.goal;
        for (Eigen::Index i = 0; i < c.size(); ++i)
            c(i) = std::clamp(c(i) + 0.03 * n01(rng), 0.0, 1.0);
        const bool a = boxes.is_valid(c), b = mesh.is_valid(c);
        collisions += !a;
        disagreements += a != b;
    }
    MESSAGE("t-bar as 12 triangles: " << collisions << " of 3000 near-goal configurations collide");
    CHECK(collisions > 300); // the test reaches contacts
    CHECK(disagreements == 0);
    // The named obstacle in a contact report.
    CHECK(mesh.is_valid(t.goal));
}

// Issue 19, items 2 and 4: a mesh file is a regular file of at most 256 MB; its vertices, scaled,
// are within 1e6 m; the FCL checker refuses a shape beyond the same bound (docs/errors.md).
TEST_CASE("mesh files: vertices above 1e6 m after scaling are refused with the line") {
    const auto obj = [](const char* text, const Eigen::Vector3d& scale) {
        return error_of([&] {
            std::istringstream in(text);
            (void)geometry::read_obj(in, "m.obj", scale);
        });
    };
    const std::string bound = " is above 1e6 in absolute value (the bound of lengths [m] and "
                              "scales)";
    CHECK(obj("v 0 0 0\nv 2e6 0 0\nv 0 1 0\nf 1 2 3\n", Eigen::Vector3d::Ones()) ==
          "pcaprm: invalid parameter: m.obj:2: a vertex coordinate: 2e+06" + bound);
    CHECK(obj("v 0 0 0\nv 1 0 0\nv 0 1e300 0\nf 1 2 3\n", Eigen::Vector3d::Ones()) ==
          "pcaprm: invalid parameter: m.obj:3: a vertex coordinate: 1e+300" + bound);
    CHECK(obj("v 0 0 0\nv 1 0 0\nv 0 2000 0\nf 1 2 3\n", Eigen::Vector3d(1, 1000, 1)) ==
          "pcaprm: invalid parameter: m.obj:3: a vertex coordinate (2000 times the scale 1000): "
          "2e+06" +
              bound);
    CHECK(obj("v 0 0 0\nv 1 0 0\nv 0 1e6 0\nf 1 2 3\n", Eigen::Vector3d::Ones()) == "no error");
    // Binary STL: named by facet (floats up to 3.4e38 fit).
    const std::vector<std::array<float, 9>> tris{{0, 0, 0, 1, 0, 0, 0, 1, 0},
                                                 {0, 0, 0, 0, 1, 0, 0, 0, 3e7f}};
    CHECK(error_of([&] { (void)geometry::read_stl(binary_stl(tris), "b.stl"); }) ==
          "pcaprm: invalid parameter: b.stl: facet 2: a vertex coordinate: 3e+07" + bound);
    // load_mesh scales while reading, so the message has the line.
    const auto dir = std::filesystem::temp_directory_path() / "pcaprm_test_mesh_bounds";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "far.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    CHECK(error_of([&] {
              (void)geometry::load_mesh(dir / "far.obj", Eigen::Vector3d(1, 2e6, 1));
          }).ends_with("far.obj:3: a vertex coordinate (1 times the scale 2e+06): 2e+06" + bound));
    std::filesystem::remove_all(dir);
}

TEST_CASE("mesh files: a FIFO or a device is refused by name, unopened") {
    const auto dir = std::filesystem::temp_directory_path() / "pcaprm_test_mesh_fifo";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const auto fifo = dir / "bowl.stl";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK(error_of([&] { (void)geometry::load_mesh(fifo); }) ==
          "pcaprm: i/o error: " + fifo.string() +
              ": not a regular file (a FIFO): refusing to read the mesh file");
    std::filesystem::create_symlink("/dev/zero", dir / "zero.obj");
    CHECK(error_of([&] { (void)geometry::load_mesh(dir / "zero.obj"); })
              .ends_with("zero.obj: not a regular file (a character device): refusing to read "
                         "the mesh file"));
    { std::ofstream(dir / "big.stl").flush(); } // sparse: no disk, refused before reading
    std::filesystem::resize_file(dir / "big.stl", io::mesh_input.max_bytes + 1);
    CHECK(error_of([&] { (void)geometry::load_mesh(dir / "big.stl"); })
              .ends_with("big.stl: 268435457 bytes, above the 268435456 byte limit for mesh "
                         "files"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("the FCL checker refuses a shape beyond the geometry bound (the readers' rule)") {
    auto t = apps::load_task("t-object");
    // A box of 1e300 around the robot: the bounding-capsule filter's squares overflowed to NaN
    // and the box was never tested (a path was "verified" through it).
    tasks::obstacle huge = t.obstacles.front();
    huge.name = "huge-block";
    huge.kind = tasks::obstacle_kind::box;
    huge.mesh.reset();
    huge.dims = Eigen::Vector3d::Constant(1e300);
    huge.centre = t.base.position;
    t.obstacles.push_back(huge);
    CHECK(error_of([&] { (void)apps::make_tx90_sah_checker(t); }) ==
          "pcaprm: out of bounds: collision shape 'huge-block' has a size or position above 1e6 m");
    // 1e5 m, within the bound: seen, the start collides with it.
    t.obstacles.back().dims = Eigen::Vector3d::Constant(1e5);
    auto checker = apps::make_tx90_sah_checker(t);
    CHECK_FALSE(checker.is_valid(t.init));
    CHECK(checker.closest(t.init).other_shape == "huge-block");
    t.obstacles.back().dims = Eigen::Vector3d::Constant(0.1);
    t.obstacles.back().centre = Eigen::Vector3d(2e6, 0, 0);
    CHECK(error_of([&] {
              (void)apps::make_tx90_sah_checker(t);
          }).find("'huge-block' has a size or position above 1e6 m") != std::string::npos);
    // A mesh: its vertices are bounded, as the readers bound them (its size may be 2e6).
    auto wide = std::make_shared<geometry::triangle_mesh>();
    wide->vertices = {{-1e6, 0, -50}, {1e6, 0, -50}, {0, 1e6, -50}};
    wide->triangles = {{0, 1, 2}};
    t.obstacles.back().kind = tasks::obstacle_kind::mesh;
    t.obstacles.back().centre = Eigen::Vector3d::Zero();
    t.obstacles.back().mesh = wide;
    CHECK(error_of([&] { (void)apps::make_tx90_sah_checker(t); }) == "no error");
    wide->vertices[2].y() = 1.5e6;
    CHECK(error_of([&] {
              (void)apps::make_tx90_sah_checker(t);
          }).find("'huge-block' has a size or position above 1e6 m") != std::string::npos);
}
