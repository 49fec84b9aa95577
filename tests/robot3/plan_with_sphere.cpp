// The one planning program with robot #3 added (docs/robots.md, "A third robot"): the shipped
// packages and one more entry, the sphere of tests/robot3/sphere_package.hpp.
#include <pcaprm/apps/packages.hpp>
#include <pcaprm/apps/program.hpp>

#include "sphere_package.hpp"

int main(int argc, char** argv) {
    return pcaprm::apps::plan_program<PCAPRM_ROBOT_PACKAGES, robot3::sphere_package>(
        argc, argv, {"pcaprm_plan with a third robot package (a sphere in a box)", ""});
}
