#pragma once
// Triangle meshes for obstacles (a scene file's "shape": "mesh"): the vertices and triangles the
// FCL checker turns into a BVH model, read from Wavefront OBJ (v and f lines; polygons are
// fanned into triangles) or STL (ASCII or binary). No FCL here: tasks/ and the viewer use it too.
//
// Every error names the file and, for text formats, the line:
//   pcaprm: invalid parameter: bowl.obj:12: face index 40 out of range (8 vertices)
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "../error.hpp"
#include "../io/input_file.hpp"
#include "bounds.hpp"

namespace pcaprm::geometry {

struct triangle_mesh {
    std::vector<Eigen::Vector3d> vertices; // in the shape's frame, scale applied [m]
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::string file;                                // as the scene names it
    Eigen::Vector3d scale = Eigen::Vector3d::Ones(); // applied to the file's coordinates

    // Local axis-aligned bounds (the checker's conservative filters use them).
    [[nodiscard]] Eigen::Vector3d lower() const {
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY);
        for (const auto& v : vertices)
            lo = lo.cwiseMin(v);
        return lo;
    }
    [[nodiscard]] Eigen::Vector3d upper() const {
        Eigen::Vector3d hi = Eigen::Vector3d::Constant(-INFINITY);
        for (const auto& v : vertices)
            hi = hi.cwiseMax(v);
        return hi;
    }
};

// Far above any obstacle a grasp scene needs; a guard against reading a wrong file for minutes.
// A mesh file is at most io::mesh_input.max_bytes (256 MB), checked before reading.
inline constexpr std::size_t max_mesh_triangles = 5'000'000;
inline constexpr std::size_t max_mesh_vertices = 3 * max_mesh_triangles;

namespace mesh_detail {

[[noreturn]] inline void fail(const std::string& where, const std::string& what) {
    throw error(errc::invalid_parameter, where + ": " + what);
}

// A vertex of the file times the scale, within the geometry bound (geometry/bounds.hpp).
[[nodiscard]] inline Eigen::Vector3d
scaled_vertex(const Eigen::Vector3d& v, const Eigen::Vector3d& scale, const std::string& where) {
    if (!v.allFinite()) fail(where, "a vertex is not finite");
    const Eigen::Vector3d p = v.cwiseProduct(scale);
    for (int a = 0; a < 3; ++a)
        if (!within_geometry_bounds(p(a))) {
            std::ostringstream s;
            s << "a vertex coordinate";
            if (scale != Eigen::Vector3d::Ones())
                s << " (" << v(a) << " times the scale " << scale(a) << ")";
            fail(where, s.str() + ": " + geometry_bound_problem(p(a)));
        }
    return p;
}

inline void check_mesh(triangle_mesh& m, const std::string& name) {
    if (m.triangles.empty()) fail(name, "no triangles");
    for (const auto& v : m.vertices)
        if (!v.allFinite()) fail(name, "a vertex is not finite");
    // Zero-area triangles add nothing to a BVH and trouble some narrow phases: drop them.
    std::erase_if(m.triangles, [&](const auto& t) {
        const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
        return !((b - a).cross(c - a).squaredNorm() > 0.0);
    });
    if (m.triangles.empty()) fail(name, "every triangle has zero area");
}

// An OBJ index (1-based, or negative: relative to the end) as a 0-based vertex index.
[[nodiscard]] inline std::uint32_t obj_index(const std::string& token, std::size_t count,
                                             const std::string& where) {
    const std::string number = token.substr(0, token.find('/')); // v/vt/vn: the vertex part
    long long i = 0;
    std::size_t used = 0;
    try {
        i = std::stoll(number, &used);
    } catch (const std::exception&) {
        fail(where, "bad face index '" + token + "'");
    }
    if (used != number.size()) fail(where, "bad face index '" + token + "'");
    const long long n = static_cast<long long>(count);
    const long long k = i > 0 ? i - 1 : n + i;
    if (i == 0 || k < 0 || k >= n)
        fail(where, "face index " + std::to_string(i) + " out of range (" + std::to_string(count) +
                        " vertices)");
    return static_cast<std::uint32_t>(k);
}

} // namespace mesh_detail

// Wavefront OBJ: "v x y z [w]" and "f a b c ..." lines; everything else (vt, vn, g, o, usemtl,
// s, comments) is ignored. `name` is used in messages. Vertices are multiplied by `scale` and
// must then be within the geometry bound (1e6 m).
[[nodiscard]] inline triangle_mesh
read_obj(std::istream& in, const std::string& name,
         const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
    using mesh_detail::fail;
    triangle_mesh m;
    m.scale = scale;
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        const std::string where = name + ":" + std::to_string(number);
        std::istringstream s(line);
        std::string tag;
        if (!(s >> tag) || tag[0] == '#') continue;
        if (tag == "v") {
            Eigen::Vector3d v;
            if (!(s >> v.x() >> v.y() >> v.z())) fail(where, "a vertex needs 3 numbers");
            if (m.vertices.size() == max_mesh_vertices)
                fail(where, "more than " + std::to_string(max_mesh_vertices) + " vertices");
            m.vertices.push_back(mesh_detail::scaled_vertex(v, scale, where));
        } else if (tag == "f") {
            std::vector<std::uint32_t> face;
            for (std::string token; s >> token;)
                face.push_back(mesh_detail::obj_index(token, m.vertices.size(), where));
            if (face.size() < 3)
                fail(where, "a face needs 3 or more vertices, got " + std::to_string(face.size()));
            for (std::size_t k = 1; k + 1 < face.size(); ++k)
                m.triangles.push_back({face[0], face[k], face[k + 1]});
            if (m.triangles.size() > max_mesh_triangles)
                fail(where, "more than " + std::to_string(max_mesh_triangles) + " triangles");
        }
    }
    if (in.bad()) fail(name, "cannot read the file");
    mesh_detail::check_mesh(m, name);
    return m;
}

// STL, binary or ASCII (told apart by the binary header's triangle count matching the size).
// Vertices are multiplied by `scale` and must then be within the geometry bound (1e6 m).
[[nodiscard]] inline triangle_mesh
read_stl(const std::string& bytes, const std::string& name,
         const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
    using mesh_detail::fail;
    triangle_mesh m;
    m.scale = scale;
    const auto add = [&](const std::array<Eigen::Vector3d, 3>& corner, const std::string& where) {
        for (const auto& p : corner)
            m.vertices.push_back(mesh_detail::scaled_vertex(p, scale, where));
        const auto k = static_cast<std::uint32_t>(m.vertices.size());
        m.triangles.push_back({k - 3, k - 2, k - 1});
    };
    if (bytes.size() >= 84) {
        std::uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, 4); // little-endian, as x86 and arm64 are
        if (bytes.size() == 84 + 50 * static_cast<std::uint64_t>(count)) {
            if (count > max_mesh_triangles)
                fail(name, "more than " + std::to_string(max_mesh_triangles) + " triangles");
            m.vertices.reserve(3 * std::size_t{count});
            m.triangles.reserve(count);
            for (std::uint32_t t = 0; t < count; ++t) {
                std::array<Eigen::Vector3d, 3> corner;
                for (int c = 0; c < 3; ++c)
                    for (int a = 0; a < 3; ++a) {
                        float x = 0.0f;
                        std::memcpy(
                            &x, bytes.data() + 84 + 50 * std::size_t{t} + 12 * (c + 1) + 4 * a, 4);
                        corner[static_cast<std::size_t>(c)](a) = x;
                    }
                add(corner, name + ": facet " + std::to_string(t + 1));
            }
            mesh_detail::check_mesh(m, name);
            return m;
        }
    }
    if (bytes.rfind("solid", 0) != 0)
        fail(name, "not an STL file (neither binary with a matching triangle count nor ASCII "
                   "starting with 'solid')");
    std::istringstream in(bytes);
    std::string line;
    std::array<Eigen::Vector3d, 3> corner;
    std::size_t have = 0;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        std::istringstream s(line);
        std::string tag;
        if (!(s >> tag)) continue;
        const std::string where = name + ":" + std::to_string(number);
        if (tag == "vertex") {
            if (have == 3) fail(where, "a facet with more than 3 vertices");
            Eigen::Vector3d v;
            if (!(s >> v.x() >> v.y() >> v.z())) fail(where, "a vertex needs 3 numbers");
            corner[have++] = v;
        } else if (tag == "endloop") {
            if (have != 3) fail(where, "a facet needs 3 vertices, got " + std::to_string(have));
            add(corner, where);
            have = 0;
            if (m.triangles.size() > max_mesh_triangles)
                fail(where, "more than " + std::to_string(max_mesh_triangles) + " triangles");
        }
    }
    mesh_detail::check_mesh(m, name);
    return m;
}

// Reads an .obj or .stl file (by its extension, any case) and scales it. The file must be a
// regular file of at most io::mesh_input.max_bytes (256 MB): a FIFO, a device or a directory is
// refused by name, unopened (io/input_file.hpp).
[[nodiscard]] inline triangle_mesh
load_mesh(const std::filesystem::path& path,
          const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) {
    std::string ext = path.extension().string();
    for (char& c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".obj" && ext != ".stl")
        mesh_detail::fail(path.string(), "unknown mesh format '" + ext + "' (.obj or .stl)");
    std::string bytes = io::read_input_file(path, io::mesh_input);
    if (ext == ".stl") return read_stl(bytes, path.string(), scale);
    std::istringstream in(std::move(bytes)); // C++20: the stream takes the string, no copy
    return read_obj(in, path.string(), scale);
}

} // namespace pcaprm::geometry
