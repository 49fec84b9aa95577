// Fuzz target: the mesh readers (include/pcaprm/geometry/triangle_mesh.hpp): read_obj and
// read_stl (binary and ASCII) on any bytes. The first byte picks the reader, the rest is the file.
//
// Invariants: a bad file is a pcaprm::error and nothing else (no other exception, no crash, no
// sanitizer report); a mesh read has at least one triangle, every index names a vertex, every
// vertex is finite and within the geometry bound, no triangle has zero area; and the mesh written
// as OBJ (17 significant digits) reads back as the same vertices and triangles, bit for bit.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>

#include <pcaprm/geometry/triangle_mesh.hpp>

#include "fuzz_input.hpp"

namespace {

namespace geometry = pcaprm::geometry;

std::string obj_text(const geometry::triangle_mesh& m) {
    std::string out;
    char line[128];
    for (const auto& v : m.vertices) {
        std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
        out += line;
    }
    for (const auto& t : m.triangles) {
        std::snprintf(line, sizeof line, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
        out += line;
    }
    return out;
}

void check(const geometry::triangle_mesh& m) {
    FUZZ_CHECK(!m.triangles.empty(), "mesh_has_triangles");
    for (const auto& v : m.vertices) {
        FUZZ_CHECK(v.allFinite(), "vertex_finite");
        for (int a = 0; a < 3; ++a)
            FUZZ_CHECK(geometry::within_geometry_bounds(v(a)), "vertex_within_bounds");
    }
    for (const auto& t : m.triangles) {
        for (const auto k : t)
            FUZZ_CHECK(k < m.vertices.size(), "index_in_range");
        const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
        FUZZ_CHECK((b - a).cross(c - a).squaredNorm() > 0.0, "no_zero_area_triangle");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run(data, size, [&](fuzz::input& in) {
        const unsigned kind = in.byte() % 2;
        const std::string bytes(reinterpret_cast<const char*>(data) + (size > 0 ? 1 : 0),
                                size > 0 ? size - 1 : 0);
        fuzz::note(kind == 0 ? "obj" : "stl", ", ", bytes.size(), " bytes");
        geometry::triangle_mesh m;
        const auto e = fuzz::catch_error([&] {
            if (kind == 0) {
                std::istringstream s(bytes);
                m = geometry::read_obj(s, "fuzz.obj");
            } else {
                m = geometry::read_stl(bytes, "fuzz.stl");
            }
        });
        if (e) {
            fuzz::note("refused: ", e->what);
            FUZZ_CHECK(e->what.find("fuzz.") != std::string::npos, "error_names_the_file");
            return;
        }
        check(m);
        std::istringstream again(obj_text(m));
        const auto back = geometry::read_obj(again, "written.obj");
        FUZZ_CHECK(back.vertices == m.vertices, "obj_round_trip_vertices");
        FUZZ_CHECK(back.triangles == m.triangles, "obj_round_trip_triangles");
    });
}
