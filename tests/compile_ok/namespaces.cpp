// No pcaprm namespace hides another (compiled with -fsyntax-only by CTest
// namespaces_hide_nothing): with every pcaprm namespace a user may open, OMPL's `ompl::` and
// pcaprm's own `detail::` still name what they name.
#include <pcaprm/apps/robot_planning.hpp>
#include <pcaprm/apps/settings.hpp>
#include <pcaprm/apps/view_file.hpp>
#include <pcaprm/ompl/pca_sampler.hpp>
#include <pcaprm/ompl/region_prm_planner.hpp>
#include <pcaprm/pcaprm.hpp>

using namespace pcaprm;
using namespace pcaprm::apps;
using namespace pcaprm::collision;
using namespace pcaprm::geometry;
using namespace pcaprm::io;
using namespace pcaprm::robots;
using namespace pcaprm::ompl_bridge;

[[maybe_unused]] static void use() {
    [[maybe_unused]] ompl::base::StateSpacePtr space;     // ::ompl, not a pcaprm namespace
    detail::require_positive(1.0, "x");                   // pcaprm::detail, not a nested one
    [[maybe_unused]] urdf::ModelInterfaceSharedPtr model; // urdfdom's ::urdf
}
