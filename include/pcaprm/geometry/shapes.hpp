#pragma once
// Collision shapes as data, with no collision library: the primitives a robot attaches to its
// links and a scene places in the world, the link pairs to test for self-collision. The FCL
// checker (fcl_checker.hpp) turns them into FCL geometry; robots (robots/), scene files (apps/)
// and the viewer file use them without FCL.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "../error.hpp"
#include "../settings/enum_names.hpp"
#include "triangle_mesh.hpp"

namespace pcaprm::geometry {

// ---------------------------------------------------------------------------------------------
// Shapes

// The one shape vocabulary: robot bodies, obstacles (tasks::obstacle_kind is this enum) and the
// TX90 + SAH's tables alike.
enum class shape_kind : std::uint8_t { box, capsule, cylinder, sphere, mesh };
inline constexpr std::array<std::string_view, 5> shape_kind_names{"box", "capsule", "cylinder",
                                                                  "sphere", "mesh"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(shape_kind) noexcept {
    return shape_kind_names;
}

// A primitive with a pose: link-local for robot shapes, world for obstacles.
// Box: size = full side lengths. Capsule, cylinder: size = (radius, length, -), axis along local z,
// centred at the origin; a capsule's length excludes its caps. Sphere: size = (radius, -, -).
struct primitive {
    shape_kind kind = shape_kind::sphere;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    std::string name; // owned: a robot read from a file names its shapes
    // Mesh: the triangles (an OBBRSS BVH in FCL); size = the local bounds' sides, offset = their
    // centre in the shape's frame.
    std::shared_ptr<const triangle_mesh> mesh{};
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();

    [[nodiscard]] static primitive box(const Eigen::Vector3d& sides, const Eigen::Isometry3d& pose,
                                       std::string_view name = {}) {
        return {shape_kind::box, sides, pose, std::string(name)};
    }
    [[nodiscard]] static primitive capsule(double radius, double length,
                                           const Eigen::Isometry3d& pose,
                                           std::string_view name = {}) {
        return {shape_kind::capsule, Eigen::Vector3d(radius, length, 0.0), pose, std::string(name)};
    }
    [[nodiscard]] static primitive cylinder(double radius, double length,
                                            const Eigen::Isometry3d& pose,
                                            std::string_view name = {}) {
        return {shape_kind::cylinder, Eigen::Vector3d(radius, length, 0.0), pose,
                std::string(name)};
    }
    [[nodiscard]] static primitive sphere(double radius, const Eigen::Vector3d& centre,
                                          std::string_view name = {}) {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.translation() = centre;
        return {shape_kind::sphere, Eigen::Vector3d(radius, 0.0, 0.0), t, std::string(name)};
    }
    [[nodiscard]] static primitive triangles(std::shared_ptr<const triangle_mesh> m,
                                             const Eigen::Isometry3d& pose,
                                             std::string_view name = {}) {
        if (!m || m->triangles.empty())
            throw error(errc::invalid_parameter,
                        "collision shape '" + std::string(name) + "' has no triangles");
        const Eigen::Vector3d lo = m->lower(), hi = m->upper();
        primitive p{shape_kind::mesh, hi - lo, pose, std::string(name)};
        p.offset = 0.5 * (lo + hi);
        p.mesh = std::move(m);
        return p;
    }
};

struct link_shape {
    std::size_t link = 0;
    primitive shape;
};

struct link_pair {
    std::size_t a = 0, b = 0;
};

// A (link, obstacle index) pair not to test, e.g. a shoulder turning on a base that is modelled
// as a scene obstacle.
struct obstacle_exclusion {
    std::size_t link = 0;
    std::size_t obstacle = 0;
};

[[nodiscard]] constexpr const char* to_string(shape_kind k) noexcept {
    return name_of(k).data();
}

} // namespace pcaprm::geometry
