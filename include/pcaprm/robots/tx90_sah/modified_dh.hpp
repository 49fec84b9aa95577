#pragma once
// Craig's modified Denavit-Hartenberg link transform, shared by the TX90 and the SAH chains:
// RotX(alpha) * TransX(a) * RotZ(theta) * TransZ(d).
//
// dh_link holds a row's constants with cos(alpha) and sin(alpha) computed once (alpha is fixed
// per row), so the forward kinematics costs one sincos per joint instead of two; its transform()
// does the arithmetic of modified_dh() on the same values, so it gives the same bits.
#include <cmath>

#include <Eigen/Geometry>

namespace pcaprm::robots {

namespace dh_detail {
[[nodiscard]] inline Eigen::Isometry3d dh_transform(double ca, double sa, double a, double ct,
                                                    double st, double d) noexcept {
    Eigen::Isometry3d t;
    Eigen::Matrix4d& m = t.matrix();
    m << ct, -st, 0.0, a,               //
        st * ca, ct * ca, -sa, -sa * d, //
        st * sa, ct * sa, ca, ca * d,   //
        0.0, 0.0, 0.0, 1.0;
    return t;
}
} // namespace dh_detail

[[nodiscard]] inline Eigen::Isometry3d modified_dh(double alpha, double a, double theta,
                                                   double d) noexcept {
    return dh_detail::dh_transform(std::cos(alpha), std::sin(alpha), a, std::cos(theta),
                                   std::sin(theta), d);
}

// One row with its fixed twist's cosine and sine.
struct dh_link {
    double ca = 1.0, sa = 0.0, a = 0.0, d = 0.0;

    dh_link() = default;
    dh_link(double alpha, double a_, double d_) noexcept
        : ca(std::cos(alpha)), sa(std::sin(alpha)), a(a_), d(d_) {}

    // modified_dh(alpha, a, theta, d), bit for bit.
    [[nodiscard]] Eigen::Isometry3d transform(double theta) const noexcept {
        return dh_detail::dh_transform(ca, sa, a, std::cos(theta), std::sin(theta), d);
    }
};

} // namespace pcaprm::robots
