#pragma once
// pcaprm's certified motion check (collision/certified_motion.hpp) as an OMPL 1.5
// ompl::base::MotionValidator: an OMPL planner plans with edges proved free as a whole instead of
// sampled at the space's resolution.
//
//   namespace ob = ompl::base;
//   auto si = ss.getSpaceInformation();
//   si->setMotionValidator(std::make_shared<pcaprm::ompl_bridge::certified_motion_validator<
//       pcaprm::robots::urdf_robot>>(si, pcaprm::collision::make_robot_checker(robot, scene)));
//
// checkMotion(s1, s2) is true only when the motion is certified free (s2 included; s1 is assumed
// valid, as OMPL assumes). With lastValid, a motion that is not certified reports the end of its
// certified part: [0, t] is proved free, lastValid.second = t and lastValid.first the state there.
// The validator owns its certifier (a copy of the checker): one per planner, as OMPL uses them.
// Header of the pcaprm::ompl component; needs FCL too (target pcaprm::fcl).
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cstddef>
#include <utility>

#include "../collision/certified_motion.hpp"
#include "pca_sampler.hpp"

namespace pcaprm::ompl_bridge {

template <class Model>
class certified_motion_validator : public certifying_motion_validator {
public:
    using configuration = typename Model::configuration;

    certified_motion_validator(const ompl::base::SpaceInformationPtr& si,
                               collision::fcl_checker<Model> checker,
                               collision::certifier_options o = {})
        : certifying_motion_validator(si), cert_(std::move(checker), o),
          dim_(si->getStateDimension()) {}

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override {
        const auto c = cert_.certify(config(s1), config(s2));
        count(c.certified());
        return c.certified();
    }

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& last_valid) const override {
        const auto c = cert_.certify(config(s1), config(s2));
        count(c.certified());
        if (!c.certified()) {
            last_valid.second = c.free_until;
            if (last_valid.first)
                si_->getStateSpace()->interpolate(s1, s2, c.free_until, last_valid.first);
        }
        return c.certified();
    }

    // The certifier (its counters: motions, queries, configurations).
    [[nodiscard]] const collision::motion_certifier<Model>& certifier() const noexcept {
        return cert_;
    }

private:
    [[nodiscard]] configuration config(const ompl::base::State* s) const {
        configuration q = to_eigen(s, dim_);
        return q;
    }
    void count(bool ok) const {
        if (ok)
            ++valid_;
        else
            ++invalid_;
    }

    mutable collision::motion_certifier<Model> cert_;
    std::size_t dim_;
};

} // namespace pcaprm::ompl_bridge
