#pragma once
// Collision primitives of the TX90 arm + SAH hand, attached to the link frames of
// pcaprm::robots::tx90_sah (model.hpp), and the self-collision pairs. Data only, no FCL: the
// checker is made from them by collision::make_robot_checker (collision/robot_checker.hpp).
//
// Sizes: hand-arm-model.md sections 1-2 [approx], i.e. bounding boxes of the ROS-Industrial
// TX90 collision meshes (staubli_experimental) and of the Kautham SAH meshes (iocroblab/kautham,
// KauthamPublic 1b621d8a). Arm links are boxes around those extents, re-expressed in the
// modified-DH frames of TX90_RHand.dh (URDF zero pose = DH zero pose = arm straight up). Phalanges
// are capsules along the phalanx (Prox, Med: local +x; Dist: local +y, checked against the
// section-7 FK values).
//
// Conservative, but not blindly: the reference goals are low-clearance grasps (fingers a few mm
// around the T's stem), so two places are deliberately tighter than the mesh bounding boxes:
//  - the palm's front face (+x, the side the fingers close to) reaches x = 36.9 mm only below the
//    finger modules; above z = 110 mm it is at x = 20 mm (the finger base modules, 33 mm deep
//    around x = -4.3 mm). A full-height box would put the T's stem 1 mm inside the palm at the
//    t-object goal (stem surface at palm x = 35.9 mm, z = 132 mm), which the original (mesh-based)
//    planner accepted.
//  - phalanx capsules are thinner than the mesh bounding boxes (proximal 41 x 37 "with joint
//    housings", middle 28 x 31, distal 29 x 28): radii 14, 13, 13.5 mm. At the yellow-can goal the
//    ring finger's proximal and middle phalanx axes pass 15.4 and 14.2 mm from the can, at the
//    three-can t-object goal the index's proximal axis 17.1 mm from the back can: radii of half the
//    bounding boxes (17-18.5, 14-15.5) make those reference goals collide, which they do not with
//    the original meshes (the boxes include the joint housings). With these radii the goals keep
//    1.2-2 mm of clearance.
// Units: the tables are in millimetres (as the sources); the builders convert to metres.

#include "pcaprm/geometry/shapes.hpp"
#include "pcaprm/settings/enum_names.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace pcaprm::robots {

// Link indices of tx90_sah::link_frames.
namespace tx90_sah_links {
inline constexpr std::size_t shoulder = 0, upper_arm = 1, elbow = 2, forearm = 3, wrist = 4;
inline constexpr std::size_t palm = 5;   // flange frame = palm frame
inline constexpr std::size_t count = 23; // tx90_sah::link_count
inline constexpr std::size_t thumb_module = 6;
// Finger f in 0..3 (thumb, index, mid, ring), phalanx p in 0..3 (base, prox, med, dist).
[[nodiscard]] constexpr std::size_t finger_link(std::size_t f, std::size_t p) noexcept {
    return 7 + 4 * f + p;
}
} // namespace tx90_sah_links

namespace geometry_detail {

// The tables' shapes: boxes, capsules and a cylinder of the one vocabulary.
using kind = ::pcaprm::geometry::shape_kind;

// Box: `a` = centre, `b` = full sides, axis-aligned in the link frame.
// Capsule, cylinder: axis segment `a` -> `b`, radius `r`.
struct shape_mm {
    std::size_t link;
    kind k;
    std::array<double, 3> a;
    std::array<double, 3> b;
    double r;
    std::string_view name;
};

inline constexpr double prox_radius = 14.0;
inline constexpr double med_radius = 13.0;
inline constexpr double dist_radius = 13.5;
inline constexpr double dist_reach = 39.3; // fingertip past the Dist axis, along Dist +y
inline constexpr double prox_length = 67.8, med_length = 30.0;

using namespace tx90_sah_links;

// Arm, in the DH frames of TX90_RHand.dh (frame i = after joint i+1):
//  shoulder (frame 1: z = joint-1 axis, origin 478 above the base, x towards the a1 = 50 offset):
//    URDF link_1 x -125..172, y -125..160, z -230..120 (+5 mm).
//  upper arm (frame 2: x along the arm to the elbow at x = 425, z = joint-2 axis, origin at the
//    d2 = 50 lateral offset): URDF link_2 along the arm -121..518, fore-aft +-121, lateral 161..293
//    from joint 1's axis; lateral taken as z 111..293 (covers the mesh frame at 0 or 50 mm offset).
//  elbow (frame 3: forearm along -y, z = joint-3 axis): URDF link_3 +-100, lateral -99..110,
//    along the forearm -150..156.
//  forearm (frame 4: origin at the wrist centre, z along the forearm towards the wrist):
//    URDF link_4 157..484 from the elbow -> z -268..59; cross-section -91..71 x +-82 -> +-91.
//    The part past the wrist centre is the fork around joint 5 (axis = frame-4 y): a cylinder
//    r 59 about that axis, not a box, or the flange would touch it at a 30-degree wrist bend.
//  wrist (frame 5: origin at the wrist centre, tool axis along -y, z = joint-5 axis):
//    URDF link_5 +-39 x +-39, -60..89 along the tool axis.
//  flange disc (frame 6 = flange, z out of the flange): diameter 78, thickness 10.5.
// Hand, in the palm (= flange) frame and the SAH link frames:
//  palm: x -44.7..36.9, y -60..63.2, z -7..158.9, front stepped back to x 20 above z 110 (see top).
//  thumb module (rotates about palm z at (-3, 27.1, 0); carries Thumb-Base at (-6, 86.9, 97)):
//    a capsule r 18 from its axis up to just short of the thumb's base module.
//  finger base modules: 33 x 25 x 40 -> 40 along the finger (Base x) x 33 x 33.
inline constexpr std::array<shape_mm, 13> body_shapes{{
    {shoulder, kind::box, {23.5, 17.5, -55.0}, {307.0, 295.0, 360.0}, 0.0, "shoulder"},
    {upper_arm, kind::box, {198.5, 0.0, 202.0}, {639.0, 242.0, 182.0}, 0.0, "upper-arm"},
    {elbow, kind::box, {0.0, -3.0, 5.5}, {200.0, 306.0, 209.0}, 0.0, "elbow"},
    {forearm, kind::box, {0.0, 0.0, -134.0}, {182.0, 182.0, 268.0}, 0.0, "forearm"},
    {forearm, kind::cylinder, {0.0, -91.0, 0.0}, {0.0, 91.0, 0.0}, 59.0, "forearm-fork"},
    {wrist, kind::box, {0.0, -14.5, 0.0}, {78.0, 149.0, 78.0}, 0.0, "wrist"},
    {palm, kind::box, {0.0, 0.0, -5.25}, {78.0, 78.0, 10.5}, 0.0, "flange"},
    {palm, kind::box, {-3.9, 1.6, 51.5}, {81.6, 123.2, 117.0}, 0.0, "palm"},
    {palm, kind::box, {-12.35, 1.6, 134.45}, {64.7, 123.2, 48.9}, 0.0, "palm-top"},
    {thumb_module, kind::capsule, {-4.0, 20.0, 18.0}, {-6.0, 62.0, 70.0}, 18.0, "thumb-module"},
    {finger_link(0, 0), kind::box, {0.0, 0.0, 0.0}, {40.0, 33.0, 33.0}, 0.0, "thumb-base"},
    {finger_link(1, 0), kind::box, {0.0, 0.0, 0.0}, {40.0, 33.0, 33.0}, 0.0, "index-base"},
    {finger_link(2, 0), kind::box, {0.0, 0.0, 0.0}, {40.0, 33.0, 33.0}, 0.0, "mid-base"},
}};
inline constexpr shape_mm ring_base{finger_link(3, 0),  kind::box, {0.0, 0.0, 0.0},
                                    {40.0, 33.0, 33.0}, 0.0,       "ring-base"};

inline constexpr std::array<std::string_view, 4> finger_names{"thumb", "index", "mid", "ring"};
inline constexpr std::array<std::array<std::string_view, 3>, 4> phalanx_names{{
    {"thumb-prox", "thumb-med", "thumb-dist"},
    {"index-prox", "index-med", "index-dist"},
    {"mid-prox", "mid-med", "mid-dist"},
    {"ring-prox", "ring-med", "ring-dist"},
}};

// The three phalanges of finger f.
[[nodiscard]] constexpr std::array<shape_mm, 3> phalanges(std::size_t f) noexcept {
    return {{
        {finger_link(f, 1),
         kind::capsule,
         {0.0, 0.0, 0.0},
         {prox_length, 0.0, 0.0},
         prox_radius,
         phalanx_names[f][0]},
        {finger_link(f, 2),
         kind::capsule,
         {0.0, 0.0, 0.0},
         {med_length, 0.0, 0.0},
         med_radius,
         phalanx_names[f][1]},
        {finger_link(f, 3),
         kind::capsule,
         {0.0, 0.0, 0.0},
         {0.0, dist_reach - dist_radius, 0.0},
         dist_radius,
         phalanx_names[f][2]},
    }};
}

// The rotation taking +z to the direction of d (d != 0), by the arithmetic of Eigen's
// Quaternion::FromTwoVectors (the same bits) without its SVD branch, which costs every unit that
// includes this header seconds of compile time: d opposite to +z is a half turn about x.
[[nodiscard]] inline Eigen::Matrix3d z_to(const Eigen::Vector3d& d) {
    const Eigen::Vector3d v0 = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d v1 = d.normalized();
    const double c = v1.dot(v0);
    if (c < -1.0 + Eigen::NumTraits<double>::dummy_precision())
        return Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    const double s = std::sqrt((1.0 + c) * 2.0);
    Eigen::Quaterniond q;
    q.vec() = v0.cross(v1) * (1.0 / s);
    q.w() = s * 0.5;
    return q.toRotationMatrix();
}

[[nodiscard]] inline geometry::link_shape to_link_shape(const shape_mm& s) {
    constexpr double mm = 1e-3;
    const Eigen::Vector3d a(s.a[0] * mm, s.a[1] * mm, s.a[2] * mm);
    const Eigen::Vector3d b(s.b[0] * mm, s.b[1] * mm, s.b[2] * mm);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    if (s.k == kind::box) {
        pose.translation() = a;
        return {s.link, geometry::primitive::box(b, pose, s.name)};
    }
    const Eigen::Vector3d d = b - a;
    pose.translation() = 0.5 * (a + b);
    pose.linear() = z_to(d);
    if (s.k == kind::cylinder)
        return {s.link, geometry::primitive::cylinder(s.r * mm, d.norm(), pose, s.name)};
    return {s.link, geometry::primitive::capsule(s.r * mm, d.norm(), pose, s.name)};
}

// The TX90 base (URDF base_link x -118..162, y +-130, z 0..245), fixed in the world, so it is a
// scene obstacle of each task (the last one); the shoulder turning on it is excluded.
[[nodiscard]] inline geometry::primitive base_obstacle(const Eigen::Isometry3d& base) {
    constexpr double mm = 1e-3;
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translation() = Eigen::Vector3d(22.0, 0.0, 122.5) * mm;
    return geometry::primitive::box(Eigen::Vector3d(280.0, 260.0, 245.0) * mm, base * local,
                                    "tx90-base");
}

} // namespace geometry_detail

// All primitives of the robot, in link frames (metres).
[[nodiscard]] inline std::vector<geometry::link_shape> tx90_sah_shapes() {
    using namespace geometry_detail;
    std::vector<geometry::link_shape> out;
    for (const auto& s : body_shapes)
        out.push_back(to_link_shape(s));
    out.push_back(to_link_shape(ring_base));
    for (std::size_t f = 0; f < 4; ++f)
        for (const auto& s : phalanges(f))
            out.push_back(to_link_shape(s));
    return out;
}

// Which self-collision pairs to test.
//  full (default): all of the below.
//  arm_only: only hand vs arm (the hand folding onto the forearm, upper arm, shoulder).
//  none: robot vs scene only.
// Why the choice: with `full`, about half of the hand's control box [0, 1]^5 self-collides (mostly
// thumb vs index: the PMD mean posture itself puts the thumb tip ~5 mm into the index's proximal
// phalanx). The authors' planner checks self-collision on every check too: Kautham's
// Robot::collisionCheck calls autocollision() first, testing every link pair j >= i + 2 except
// the palm (robot.cpp, 2013), so finger-finger contacts count there as well: `full` is the
// faithful level. The reference queries are free under every level.
enum class self_collision { full, arm_only, none };
inline constexpr std::array<std::string_view, 3> self_collision_names{"full", "arm_only", "none"};
[[nodiscard]] constexpr std::span<const std::string_view> enum_names(self_collision) noexcept {
    return self_collision_names;
}

// Self-collision pairs: links that are not neighbours in the chain and can meet.
//  - hand vs arm: every hand link vs the upper arm, the elbow and the shoulder; fingers and thumb
//    module vs the forearm, fingers vs the wrist; palm vs the forearm (the wrist folding back);
//  - thumb phalanges vs the other fingers' phalanges;
//  - phalanges of different fingers (index-mid, mid-ring, index-ring);
//  - middle and distal phalanges of every finger (thumb too) vs the palm.
// Not paired: a link with its neighbours, base modules and proximal phalanges with the palm (they
// are mounted in it), the thumb module with the palm and the wrist (>= 11 mm apart by
// construction).
// The hand's own pairs (the part of `full` that arm_only leaves out): fingers vs fingers and
// middle / distal phalanges vs the palm. Independent of the arm's pose.
[[nodiscard]] inline std::vector<geometry::link_pair> tx90_sah_hand_self_pairs() {
    using namespace tx90_sah_links;
    std::vector<geometry::link_pair> out;
    // Fingers first: they are where self-collisions happen.
    for (std::size_t p = 1; p <= 3; ++p)
        for (std::size_t f = 1; f <= 3; ++f)
            for (std::size_t q = 1; q <= 3; ++q)
                out.push_back({finger_link(0, p), finger_link(f, q)});
    for (std::size_t f = 1; f <= 3; ++f)
        for (std::size_t g = f + 1; g <= 3; ++g)
            for (std::size_t p = 1; p <= 3; ++p)
                for (std::size_t q = 1; q <= 3; ++q)
                    out.push_back({finger_link(f, p), finger_link(g, q)});
    for (std::size_t f = 0; f <= 3; ++f)
        for (std::size_t p = 2; p <= 3; ++p)
            out.push_back({finger_link(f, p), palm});
    return out;
}

[[nodiscard]] inline std::vector<geometry::link_pair>
tx90_sah_self_pairs(self_collision level = self_collision::full) {
    using namespace tx90_sah_links;
    std::vector<geometry::link_pair> out;
    if (level == self_collision::none) return out;
    if (level == self_collision::full) out = tx90_sah_hand_self_pairs();
    for (std::size_t l = thumb_module; l < tx90_sah_links::count; ++l)
        for (std::size_t arm : {forearm, wrist, elbow, upper_arm, shoulder})
            if (l != thumb_module || arm != wrist) out.push_back({l, arm});
    for (std::size_t arm : {forearm, elbow, upper_arm, shoulder})
        out.push_back({palm, arm});
    return out;
}

} // namespace pcaprm::robots
