#pragma once
// The physical bounds of geometry, one rule for every reader and the FCL checker
// (docs/errors.md, "Geometry numbers"):
//
//  * every length (a size, radius, height, position, mesh vertex, joint origin) and every scale
//    factor is at most max_geometry_value = 1e6 in absolute value (1e6 m = 1,000 km: far beyond
//    any workcell, far below where the checker's squares (1e12) and FCL's tolerances lose
//    meaning; 1e300 overflowed the bounding-capsule filter to NaN, so a box of size 1e300 around
//    the robot was never tested and a path was "verified" through it);
//  * a rotation given as a quaternion or an axis is normalised without overflow (divided by its
//    largest component first when its squared norm would overflow or underflow), so
//    1e200 * (x, y, z, w) is the rotation (x, y, z, w), not inf and then "no rotation"; only the
//    zero vector is refused.
//
// No collision library here: the scene files, the mesh and URDF readers and fcl_checker.hpp
// include it.
#include <Eigen/Core>

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

namespace pcaprm::geometry {

// Largest absolute value of a length [m] or a scale factor.
inline constexpr double max_geometry_value = 1e6;

// Finite and at most max_geometry_value in absolute value.
[[nodiscard]] inline bool within_geometry_bounds(double x) noexcept {
    return std::isfinite(x) && std::abs(x) <= max_geometry_value;
}

template <class Derived>
[[nodiscard]] bool within_geometry_bounds(const Eigen::MatrixBase<Derived>& v) noexcept {
    for (Eigen::Index i = 0; i < v.size(); ++i)
        if (!within_geometry_bounds(v(i))) return false;
    return true;
}

// "is above the 1e6 bound of a length or scale" wording, shared by the readers' messages:
//   "2e+07 is above 1e6 in absolute value (lengths in m and scales: docs/errors.md)".
[[nodiscard]] inline std::string geometry_bound_problem(double x) {
    std::ostringstream s;
    s << x << " is above 1e6 in absolute value (the bound of lengths [m] and scales)";
    return s.str();
}

// The unit vector of v; nullopt for a zero or non-finite vector. When the squared norm would
// overflow or lose precision to underflow, v is first divided by its largest absolute
// component (then the norm is in [1, 2]); otherwise v / |v| exactly as Eigen's normalized() (the
// same bits as before for every ordinary file).
template <int N>
[[nodiscard]] std::optional<Eigen::Matrix<double, N, 1>>
normalized_direction(const Eigen::Matrix<double, N, 1>& v) {
    if (!v.allFinite()) return std::nullopt;
    const double squared = v.squaredNorm();
    if (std::isfinite(squared) && squared > 1e-280) return v / std::sqrt(squared);
    const double m = v.cwiseAbs().maxCoeff();
    if (!(m > 0.0)) return std::nullopt;
    const Eigen::Matrix<double, N, 1> u = v / m;
    return u / u.norm();
}

} // namespace pcaprm::geometry
