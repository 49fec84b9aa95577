#pragma once
// The robot protocol: what a robot provides to the application layer (docs/robots.md).
//
//   link_model<R>   kinematics for a collision checker: R::configuration, a link count (constexpr
//                   R::link_count or r.link_count()), R::frames_type (indexable, Isometry3d) and
//                   r.link_frames(c, frames) filling the world pose of every link;
//   robot<R>        + the configuration's names and bounds, the collision bodies on the links,
//                   the self-collision pairs to check, bodies fixed in the world (a base that is
//                   not a link) with the links that touch them by design, and pos(c), the
//                   position of the robot's tip that the region family projects on.
//
// Two robots implement it: robots/tx90_sah/ (constexpr, the paper's 11 controls in [0, 1]) and
// robots::urdf_robot (pcaprm/urdf/, read from URDF + SRDF files, joint values in rad or m). A
// robot is plain data plus const member functions: copy it for each thread.
//
// No collision library here: the bodies are geometry/shapes.hpp data.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <concepts>
#include <cstddef>
#include <string>
#include <vector>

#include "../geometry/shapes.hpp"

namespace pcaprm::robots {

// ---------------------------------------------------------------------------------------------
// Kinematics: what a collision checker needs (collision::fcl_checker requires link_model).
// In named pieces so that a failed requirement names itself.

template <class M>
concept has_configuration_type = requires {
    typename M::configuration;
};

// A fixed link count (M::link_count, e.g. a constexpr robot) or one known at run time
// (m.link_count(), e.g. a robot read from a URDF file, whose frames_type is then resizable).
template <class M>
concept has_static_link_count = requires {
    { M::link_count } -> std::convertible_to<std::size_t>;
};

template <class M>
concept has_link_count = has_static_link_count<M> || requires(const M& m) {
    { m.link_count() } -> std::convertible_to<std::size_t>;
};

template <has_link_count M>
[[nodiscard]] std::size_t link_count_of(const M& m) noexcept {
    if constexpr (has_static_link_count<M>)
        return static_cast<std::size_t>(M::link_count);
    else
        return static_cast<std::size_t>(m.link_count());
}

template <class M>
concept has_frames_type = requires {
    typename M::frames_type;
};

// frames_type[i] is the world transform of link i.
template <class M>
concept frames_are_isometries = has_frames_type<M> &&
    requires(const typename M::frames_type& f, std::size_t i) {
    { f[i] } -> std::convertible_to<const Eigen::Isometry3d&>;
};

template <class M>
concept has_link_frames = has_configuration_type<M> && has_frames_type<M> &&
    requires(const M& m, const typename M::configuration& c, typename M::frames_type& out) {
    m.link_frames(c, out);
};

template <class M>
concept link_model = has_configuration_type<M> && has_link_count<M> && frames_are_isometries<M> &&
    has_link_frames<M> && std::copy_constructible<M>;

// A body fixed in the world that belongs to the robot (e.g. an arm's base that is not one of its
// links), with the links not to test against it (they touch it by design).
struct fixed_body {
    geometry::primitive shape; // world pose
    std::vector<std::size_t> excluded_links;
};

template <class R>
concept has_configuration_bounds = has_configuration_type<R> && requires(const R& r) {
    { r.dof() } -> std::convertible_to<std::size_t>;
    { r.lower() } -> std::convertible_to<typename R::configuration>;
    { r.upper() } -> std::convertible_to<typename R::configuration>;
    { r.coordinate_names() } -> std::convertible_to<std::vector<std::string>>;
};

template <class R>
concept has_collision_bodies = requires(const R& r) {
    { r.collision_bodies() } -> std::convertible_to<std::vector<geometry::link_shape>>;
    { r.self_collision_pairs() } -> std::convertible_to<std::vector<geometry::link_pair>>;
    { r.fixed_bodies() } -> std::convertible_to<std::vector<fixed_body>>;
};

// pos(c) of the paper: the point the regions I_S, R_S, M_S are balls of.
template <class R>
concept has_tip_position = has_configuration_type<R> &&
    requires(const R& r, const typename R::configuration& c) {
    { r.tip_position(c) } -> std::convertible_to<Eigen::Vector3d>;
};

template <class R>
concept robot =
    link_model<R> && has_configuration_bounds<R> && has_collision_bodies<R> && has_tip_position<R>;

} // namespace pcaprm::robots
