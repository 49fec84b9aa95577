// Fuzz target: the analytic narrow phase (include/pcaprm/geometry/narrow_phase.hpp) against FCL
// 0.7 on one pair of placed primitives (box, capsule, cylinder, sphere), kinds, sizes, rotations
// and positions from the bytes: the long version of test_narrow_phase's pair test (issue 18).
//
// Invariants: intersect() never crashes, also on NaN, Inf, zero and huge values (those are only
// run); on bounded values it is symmetric when both orders decide; on shapes the FCL checker
// accepts (finite sizes in [1e-3, 10] m, positions within 10 m, unit quaternions) a verdict that
// differs from fcl::collide's (libccd's GJK) is a pair within 1e-6 m of touching, by FCL's other
// solver (GST_INDEP: the penetration depth or the distance). Undecided is allowed (the checker asks
// FCL).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <memory>

#include <pcaprm/geometry/narrow_phase.hpp>

#include "fuzz_input.hpp"

namespace {

using pcaprm::geometry::shape_kind;
namespace narrow = pcaprm::geometry::narrow;

struct shape {
    shape_kind kind = shape_kind::sphere;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
};

// One shape; `wild`: values from the whole generator (NaN, Inf, any magnitude), else bounded.
shape read_shape(fuzz::input& in, bool wild) {
    shape s;
    constexpr shape_kind kinds[] = {shape_kind::box, shape_kind::capsule, shape_kind::cylinder,
                                    shape_kind::sphere};
    s.kind = kinds[in.byte() % 4];
    const auto length = [&] { return wild ? in.number(1e-3, 10.0) : in.real(1e-3, 10.0); };
    s.size = Eigen::Vector3d(length(), length(), s.kind == shape_kind::box ? length() : 0.0);
    Eigen::Quaterniond q(in.real(-1, 1), in.real(-1, 1), in.real(-1, 1), in.real(-1, 1));
    if (q.norm() < 1e-3) q = Eigen::Quaterniond::Identity();
    s.tf.linear() = q.normalized().matrix();
    const auto position = [&] { return wild ? in.number(-10.0, 10.0) : in.real(-10.0, 10.0); };
    s.tf.translation() = Eigen::Vector3d(position(), position(), position());
    return s;
}

std::shared_ptr<fcl::CollisionGeometryd> geometry(const shape& s) {
    switch (s.kind) {
    case shape_kind::box:
        return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case shape_kind::capsule:
        return std::make_shared<fcl::Capsuled>(s.size.x(), s.size.y());
    case shape_kind::cylinder:
        return std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
    default:
        return std::make_shared<fcl::Sphered>(s.size.x());
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run(data, size, [](fuzz::input& in) {
        const bool wild = in.chance(32);
        const shape a = read_shape(in, wild), b = read_shape(in, wild);
        // Near contact is where the verdicts can differ: often move b next to a.
        shape bb = b;
        if (in.flag()) bb.tf.translation() = a.tf.translation() + 0.1 * (b.tf.translation());
        const narrow::solid sa{a.kind, a.size, a.tf}, sb{bb.kind, bb.size, bb.tf};
        const auto v = narrow::intersect(sa, sb), w = narrow::intersect(sb, sa);
        fuzz::note("kinds ", static_cast<int>(a.kind), " ", static_cast<int>(bb.kind), " sizes ",
                   a.size.transpose(), " / ", bb.size.transpose(), " at ",
                   a.tf.translation().transpose(), " / ", bb.tf.translation().transpose(),
                   " verdicts ", static_cast<int>(v), " ", static_cast<int>(w));
        // Wild values (NaN, Inf, sizes the checker refuses) are only run. Otherwise two decided
        // verdicts agree (a GJK from the other side may stay undecided).
        if (wild) return;
        FUZZ_CHECK(v == w || v == narrow::verdict::undecided || w == narrow::verdict::undecided,
                   "narrow_phase_symmetric");
        if (v == narrow::verdict::undecided) return;
        const auto ga = geometry(a), gb = geometry(bb);
        fcl::CollisionRequestd req;
        fcl::CollisionResultd res;
        const bool want = fcl::collide(ga.get(), a.tf, gb.get(), bb.tf, req, res) > 0;
        if (want == (v == narrow::verdict::touching)) return;
        // The referee: FCL's own GJK / EPA.
        fcl::CollisionRequestd r2(1, true);
        r2.gjk_solver_type = fcl::GST_INDEP;
        fcl::CollisionResultd res2;
        double gap = 0.0;
        if (fcl::collide(ga.get(), a.tf, gb.get(), bb.tf, r2, res2) > 0) {
            gap = res2.numContacts() > 0 ? res2.getContact(0).penetration_depth : 0.0;
        } else {
            fcl::DistanceRequestd dreq;
            dreq.gjk_solver_type = fcl::GST_INDEP;
            fcl::DistanceResultd dres;
            gap = std::abs(fcl::distance(ga.get(), a.tf, gb.get(), bb.tf, dreq, dres));
        }
        FUZZ_CHECK_MSG(gap <= 1e-6, "narrow_phase_agrees_with_fcl",
                       "ours " << (v == narrow::verdict::touching ? "touching" : "apart")
                               << ", FCL " << (want ? "touching" : "apart") << ", gap " << gap);
    });
}
