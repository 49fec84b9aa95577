#pragma once
// Craig's modified Denavit-Hartenberg link transform, shared by the TX90 and the SAH chains:
// RotX(alpha) * TransX(a) * RotZ(theta) * TransZ(d).
#include <cmath>

#include <Eigen/Geometry>

namespace pcaprm::robots {

[[nodiscard]] inline Eigen::Isometry3d modified_dh(double alpha, double a, double theta,
                                                   double d) noexcept {
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    const double ct = std::cos(theta), st = std::sin(theta);
    Eigen::Isometry3d t;
    Eigen::Matrix4d& m = t.matrix();
    m << ct, -st, 0.0, a,               //
        st * ca, ct * ca, -sa, -sa * d, //
        st * sa, ct * sa, ca, ca * d,   //
        0.0, 0.0, 0.0, 1.0;
    return t;
}

} // namespace pcaprm::robots
