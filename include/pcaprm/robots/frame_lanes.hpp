#pragma once
// Link frames of several configurations at once: the batched forward kinematics of the lanes
// tier (collision/sphere_batch.hpp). A frame_lanes<K> holds one link's pose in K configurations
// ("lanes") as a structure of arrays, r[3 * row + col][lane] and t[row][lane], so that a loop over
// the lanes is one SIMD instruction per K (or K / width) values; the compiler vectorizes it.
//
// A robot may provide the batch itself (concept has_frame_lanes: urdf_robot does, in SIMD over
// the lanes); link_frames_lanes() below falls back on K calls of the scalar link_frames for any
// other link model (the TX90 + SAH), transposed into lanes. Both are the same FK as link_frames
// up to rounding (tests/test_sphere_batch.cpp: within 1e-12 m on every shipped robot).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace pcaprm::robots {

template <std::size_t K>
struct frame_lanes {
    static_assert(K >= 1, "frame_lanes: at least one lane");
    alignas(32) double r[9][K];
    alignas(32) double t[3][K];

    void set(std::size_t lane, const Eigen::Isometry3d& f) noexcept {
        for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b)
                r[3 * a + b][lane] = f.linear()(a, b);
            t[a][lane] = f.translation()(a);
        }
    }
    [[nodiscard]] Eigen::Isometry3d get(std::size_t lane) const noexcept {
        Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
        for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b)
                f.linear()(a, b) = r[3 * a + b][lane];
            f.translation()(a) = t[a][lane];
        }
        return f;
    }
    // This frame times a local transform given in lanes (rotation m, translation u):
    // out = this * (m, u). Used by the batched FK of a kinematic tree.
    void compose(const double (&m)[9][K], const double (&u)[3][K],
                 frame_lanes& out) const noexcept {
        for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b)
                for (std::size_t l = 0; l < K; ++l)
                    out.r[3 * a + b][l] = r[3 * a][l] * m[b][l] + r[3 * a + 1][l] * m[3 + b][l] +
                                          r[3 * a + 2][l] * m[6 + b][l];
            for (std::size_t l = 0; l < K; ++l)
                out.t[a][l] = r[3 * a][l] * u[0][l] + r[3 * a + 1][l] * u[1][l] +
                              r[3 * a + 2][l] * u[2][l] + t[a][l];
        }
    }
};

template <class M, std::size_t K>
concept has_frame_lanes = requires(const M& m, const typename M::configuration* const* qs,
                                   std::vector<frame_lanes<K>>& out) {
    m.template link_frames_lanes<K>(qs, out);
};

// out[i] = link i's frames in the K configurations *qs[0 .. K-1]: the robot's own batch when it
// has one, else K scalar link_frames calls (into `scratch`) transposed into lanes.
template <std::size_t K, class Model>
void link_frames_lanes(const Model& model, const typename Model::configuration* const* qs,
                       std::vector<frame_lanes<K>>& out, typename Model::frames_type& scratch) {
    if constexpr (has_frame_lanes<Model, K>) {
        model.template link_frames_lanes<K>(qs, out);
    } else {
        for (std::size_t l = 0; l < K; ++l) {
            model.link_frames(*qs[l], scratch);
            if (out.size() != static_cast<std::size_t>(scratch.size())) out.resize(scratch.size());
            for (std::size_t i = 0; i < out.size(); ++i)
                out[i].set(l, scratch[i]);
        }
    }
}

} // namespace pcaprm::robots
