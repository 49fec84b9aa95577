#pragma once
// What the covering-sphere tests share (test_covering_spheres.cpp, test_sphere_batch.cpp): the
// shipped Panda and the mixed-joints test arm, and a cluttered random scene around a robot's base.
#include "pcaprm/geometry/shapes.hpp"
#include "pcaprm/urdf/urdf_robot.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <random>
#include <vector>

namespace pcaprm_test {

inline const std::filesystem::path source_root = PCAPRM_SOURCE_DIR;

inline pcaprm::robots::urdf_robot panda() {
    pcaprm::robots::urdf_robot_options o;
    o.urdf = source_root / "data" / "robots" / "panda" / "panda.urdf";
    o.srdf = source_root / "data" / "robots" / "panda" / "panda.srdf";
    o.group = "panda_arm";
    return pcaprm::robots::load_urdf_robot(o);
}

inline pcaprm::robots::urdf_robot mixed_arm() {
    pcaprm::robots::urdf_robot_options o;
    o.urdf = source_root / "tests" / "data" / "urdf" / "mixed_joints.urdf";
    o.package_path = {source_root / "tests" / "data" / "urdf" / "pkgroot"};
    return pcaprm::robots::load_urdf_robot(o);
}

// 12 boxes, cylinders, capsules and spheres (size 0.1 to 1 times `size`) in a shell 0.5 to 1.2
// times `reach` around the base, clear of the base itself.
inline std::vector<pcaprm::geometry::primitive> clutter(double reach, double size,
                                                        std::uint64_t seed) {
    using pcaprm::geometry::primitive;
    std::vector<primitive> scene;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), s(0.1 * size, size);
    for (int k = 0; k < 12; ++k) {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        const Eigen::Vector3d dir =
            Eigen::Vector3d(u(rng), u(rng), 0.3 + 0.7 * u(rng)).normalized();
        t.translation() = reach * (0.85 + 0.35 * u(rng)) * dir;
        t.linear() = Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized())
                         .toRotationMatrix();
        switch (k % 4) {
        case 0:
            scene.push_back(primitive::box(Eigen::Vector3d(s(rng), s(rng), s(rng)), t, "box"));
            break;
        case 1:
            scene.push_back(primitive::cylinder(0.5 * s(rng), s(rng), t, "cyl"));
            break;
        case 2:
            scene.push_back(primitive::capsule(0.3 * s(rng), s(rng), t, "cap"));
            break;
        default:
            scene.push_back(primitive::sphere(0.5 * s(rng), t.translation(), "ball"));
        }
    }
    return scene;
}

} // namespace pcaprm_test
