#pragma once
// The FCL checker of any robot (robots/robot.hpp) in a scene: the robot's collision bodies on its
// links, the scene's primitives then the robot's fixed bodies as obstacles (each fixed body not
// tested against its excluded links), and the self-collision pairs given (by default the robot's
// own).
#include <utility>
#include <vector>

#include "../geometry/shapes.hpp"
#include "../robots/robot.hpp"
#include "fcl_checker.hpp"

namespace pcaprm::collision {

// `allowed`: (link, scene primitive index) pairs not tested either (a scene's allowed
// collisions).
template <robots::robot R>
[[nodiscard]] fcl_checker<R>
make_robot_checker(const R& r, std::vector<geometry::primitive> scene,
                   const std::vector<geometry::link_pair>& self_pairs,
                   std::vector<geometry::obstacle_exclusion> allowed = {}) {
    std::vector<geometry::obstacle_exclusion> ex = std::move(allowed);
    for (auto& f : r.fixed_bodies()) {
        for (const std::size_t link : f.excluded_links)
            ex.push_back({link, scene.size()});
        scene.push_back(std::move(f.shape));
    }
    return fcl_checker<R>(r, r.collision_bodies(), scene, self_pairs, ex);
}

template <robots::robot R>
[[nodiscard]] fcl_checker<R> make_robot_checker(const R& r,
                                                std::vector<geometry::primitive> scene) {
    return make_robot_checker(r, std::move(scene), r.self_collision_pairs());
}

// The scene as the checker sees it: its primitives, then the robot's fixed bodies.
template <robots::robot R>
[[nodiscard]] std::vector<geometry::primitive>
checked_scene(const R& r, std::vector<geometry::primitive> scene) {
    for (auto& f : r.fixed_bodies())
        scene.push_back(std::move(f.shape));
    return scene;
}

} // namespace pcaprm::collision
