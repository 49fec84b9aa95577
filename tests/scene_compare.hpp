#pragma once
// One comparison of two scenes' obstacles for the scene-file tests (test_scene_file's TX90 tasks,
// test_robot_scene's URDF scenes): the same obstacles in order, bit for bit, so that FCL sees the
// same scene (a rotation read back is the one read first: a unit axis is kept as written).
#include <doctest/doctest.h>

#include <cstddef>
#include <vector>

#include <pcaprm/tasks/task.hpp>

namespace pcaprm::test {

inline void check_same_obstacles(const std::vector<tasks::obstacle>& a,
                                 const std::vector<tasks::obstacle>& b) {
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto &x = a[i], &y = b[i];
        CAPTURE(x.name);
        CHECK(x.name == y.name);
        CHECK(x.kind == y.kind);
        CHECK(x.dims == y.dims);
        CHECK(x.centre == y.centre);
        CHECK(x.axis == y.axis);
        CHECK(x.angle == y.angle);
        CHECK(x.pose().matrix() == y.pose().matrix());
    }
}

} // namespace pcaprm::test
