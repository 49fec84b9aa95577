// Downstream use of the ompl component: pcaprm's PCA valid-state sampler inside OMPL.
#include <pcaprm/ompl/pca_sampler.hpp>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>

int main() {
    namespace ob = ompl::base;
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State* s) {
        return s->as<ob::RealVectorStateSpace::StateType>()->values[0] < 0.5;
    });
    si->setup();
    pcaprm::ompl_bridge::pca_sampler_options opt;
    opt.goal = Eigen::Vector2d(0.25, 0.5);
    auto sampler = pcaprm::ompl_bridge::pca_valid_state_sampler_allocator(opt)(si.get());
    ob::State* s = si->allocState();
    int valid = 0;
    for (int i = 0; i < 50; ++i)
        valid += sampler->sample(s) && si->isValid(s) ? 1 : 0;
    si->freeState(s);
    return valid == 50 ? 0 : 1;
}
