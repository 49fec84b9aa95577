#pragma once
// The robot packages the programs know, in the order a scene file is offered to them
// (apps/package.hpp): the first whose reads(scene) is true plans it. A third robot is one more
// package here (docs/robots.md, "A third robot").
#include "pcaprm/apps/package.hpp"
#include "pcaprm/apps/packages/tx90_sah/package.hpp"
#include "pcaprm/apps/packages/urdf/package.hpp"

// The list, as a macro of type names (the programs' template arguments).
#define PCAPRM_ROBOT_PACKAGES ::pcaprm::apps::urdf_package, ::pcaprm::apps::tx90_sah_package

namespace pcaprm::apps {
static_assert(robot_package<tx90_sah_package>);
static_assert(robot_package<urdf_package>);
} // namespace pcaprm::apps
