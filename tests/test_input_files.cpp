// Input files (include/pcaprm/io/input_file.hpp; docs/errors.md, "Input files"): a regular file
// of bounded size, anything else refused by name without being opened; and the geometry rule
// shared by the readers (include/pcaprm/geometry/bounds.hpp). Runs as root in CI.
#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <pcaprm/geometry/bounds.hpp>
#include <pcaprm/io/input_file.hpp>

namespace fs = std::filesystem;
using pcaprm::io::input_kind;
using pcaprm::io::read_input_file;

namespace {
struct scratch {
    fs::path dir;
    explicit scratch(const char* name)
        : dir(fs::temp_directory_path() /
              (std::string("pcaprm_in_") + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const pcaprm::error& e) {
        return e.what();
    }
    return "";
}
constexpr input_kind small{"test file", 100};
} // namespace

TEST_CASE("input file: a regular file is read whole, through a symbolic link too") {
    scratch s("regular");
    const std::string text = std::string("{\"a\": 1}\n") + std::string(1, '\0') + "tail";
    std::ofstream(s.dir / "x.json", std::ios::binary) << text;
    CHECK(read_input_file(s.dir / "x.json", pcaprm::io::scene_input) == text);
    fs::create_symlink(s.dir / "x.json", s.dir / "link.json");
    CHECK(read_input_file(s.dir / "link.json", pcaprm::io::scene_input) == text);
    std::ofstream(s.dir / "empty.json");
    CHECK(read_input_file(s.dir / "empty.json", small).empty());
}

TEST_CASE("input file: a FIFO is refused by name without being opened (it would block)") {
    scratch s("fifo");
    const auto fifo = s.dir / "scene.json";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    // No writer ever comes: opening it for reading would block this test for ever.
    CHECK(error_of([&] { (void)read_input_file(fifo, pcaprm::io::scene_input); }) ==
          "pcaprm: i/o error: " + fifo.string() +
              ": not a regular file (a FIFO): refusing to read the scene file");
    CHECK(fs::is_fifo(fifo));
}

TEST_CASE("input file: a device or a directory is refused by name") {
    CHECK(error_of([] { (void)read_input_file("/dev/zero", pcaprm::io::mesh_input); }) ==
          "pcaprm: i/o error: /dev/zero: not a regular file (a character device): refusing to "
          "read the mesh file");
    scratch s("dir");
    CHECK(error_of([&] { (void)read_input_file(s.dir, pcaprm::io::urdf_input); }) ==
          "pcaprm: i/o error: " + s.dir.string() +
              ": not a regular file (a directory): refusing to read the URDF file");
    fs::create_symlink("/dev/null", s.dir / "null.srdf");
    CHECK(error_of([&] { (void)read_input_file(s.dir / "null.srdf", pcaprm::io::srdf_input); })
              .ends_with("null.srdf: not a regular file (a character device): refusing to read "
                         "the SRDF file"));
}

TEST_CASE("input file: the size limit is checked before reading; a missing file is named") {
    scratch s("size");
    const auto f = s.dir / "big.json";
    std::ofstream(f) << std::string(101, 'x');
    CHECK(error_of([&] { (void)read_input_file(f, small); }) ==
          "pcaprm: i/o error: " + f.string() +
              ": 101 bytes, above the 100 byte limit for test "
              "files");
    std::ofstream(f) << std::string(100, 'x');
    CHECK(read_input_file(f, small).size() == 100);
    // The real limits, on sparse files (no disk, no memory: refused before any read).
    const auto check_limit = [&](const input_kind& kind, const char* name) {
        const auto big = s.dir / name;
        { std::ofstream(big).flush(); }
        fs::resize_file(big, kind.max_bytes + 1);
        CHECK(error_of([&] { (void)read_input_file(big, kind); }) ==
              "pcaprm: i/o error: " + big.string() + ": " + std::to_string(kind.max_bytes + 1) +
                  " bytes, above the " + std::to_string(kind.max_bytes) + " byte limit for " +
                  kind.what + "s");
    };
    CHECK(pcaprm::io::scene_input.max_bytes == 64u << 20);
    CHECK(pcaprm::io::mesh_input.max_bytes == 256u << 20);
    CHECK(pcaprm::io::urdf_input.max_bytes == 16u << 20);
    check_limit(pcaprm::io::scene_input, "big.json");
    check_limit(pcaprm::io::mesh_input, "big.stl");
    check_limit(pcaprm::io::urdf_input, "big.urdf");
    check_limit(pcaprm::io::srdf_input, "big.srdf");
    CHECK(error_of([&] { (void)read_input_file(s.dir / "none.json", small); }) ==
          "pcaprm: i/o error: " + (s.dir / "none.json").string() +
              ": test file missing or not a file");
    fs::create_symlink(s.dir / "gone.json", s.dir / "dangling.json");
    CHECK(error_of([&] {
              (void)read_input_file(s.dir / "dangling.json", small);
          }).ends_with("dangling.json: test file missing or not a file"));
}

TEST_CASE("geometry bounds: 1e6 is the bound; directions are normalised without overflow") {
    using namespace pcaprm::geometry;
    CHECK(max_geometry_value == 1e6);
    CHECK(within_geometry_bounds(1e6));
    CHECK(within_geometry_bounds(-1e6));
    CHECK_FALSE(within_geometry_bounds(1.0000001e6));
    CHECK_FALSE(within_geometry_bounds(-1e300));
    CHECK_FALSE(within_geometry_bounds(NAN));
    CHECK_FALSE(within_geometry_bounds(Eigen::Vector3d(0, 2e6, 0)));
    CHECK(within_geometry_bounds(Eigen::Vector3d(0, -1e6, 5)));
    // A quaternion scaled by 1e200 is the same rotation (its plain norm overflows to inf, and
    // q / inf is the zero quaternion: "no rotation"); so is one scaled by 1e-200 (underflow).
    const Eigen::Vector4d q(0.1, -0.2, 0.3, 0.9);
    REQUIRE(std::isinf((1e200 * q).norm()));
    for (const double k : {1.0, 1e200, 1e-200, 1e308}) {
        CAPTURE(k);
        const auto u = normalized_direction<4>(Eigen::Vector4d(k * q));
        REQUIRE(u);
        CHECK((*u - q.normalized()).norm() < 1e-15);
    }
    // An ordinary vector: exactly Eigen's normalized() (the same bits as before).
    CHECK(*normalized_direction<4>(q) == q.normalized());
    CHECK_FALSE(normalized_direction<3>(Eigen::Vector3d::Zero()));
    CHECK_FALSE(normalized_direction<3>(Eigen::Vector3d(1, INFINITY, 0)));
    CHECK_FALSE(normalized_direction<3>(Eigen::Vector3d(1, NAN, 0)));
}
