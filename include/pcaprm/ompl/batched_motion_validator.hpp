#pragma once
// pcaprm's batched check (collision::fcl_checker::all_valid: covering spheres of
// batch_lanes configurations at once, exact tests only where they touch) as an OMPL 1.5
// ompl::base::MotionValidator: the states OMPL's DiscreteMotionValidator checks, checked the same
// way as pcaprm's own motions.
//
//   namespace ob = ompl::base;
//   auto si = ss.getSpaceInformation();
//   si->setMotionValidator(std::make_shared<pcaprm::ompl_bridge::batched_motion_validator<
//       pcaprm::collision::fcl_checker<pcaprm::robots::urdf_robot>>>(si, checker));
//
// The states are those of ompl::base::DiscreteMotionValidator: s2 and the interior points j / nd,
// nd = validSegmentCount(s1, s2) (s1 is assumed valid, as OMPL assumes), so its verdicts are
// OMPL's with the same checker. checkMotion(s1, s2) checks s2 first, then the interior in
// bisection order (VAMP's order: the whole edge first), batch_lanes at a time, and stops after
// the first batch with a collision. With lastValid, states are taken in order from s1 (lastValid
// is the last valid one before the first invalid, at j / nd, as OMPL reports it). The validator
// owns its checker (a copy): one per planner, as OMPL uses them. Header of the pcaprm::ompl
// component.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "../validity/motion_validator.hpp"
#include "pca_sampler.hpp"

namespace pcaprm::ompl_bridge {

template <class Checker, class Configuration = Eigen::VectorXd>
requires batch_checking<Checker, Configuration>
class batched_motion_validator : public ompl::base::MotionValidator {
public:
    static constexpr std::size_t lanes = Checker::batch_lanes;
    using configuration = Configuration;

    batched_motion_validator(const ompl::base::SpaceInformationPtr& si, Checker checker)
        : ompl::base::MotionValidator(si), checker_(std::move(checker)),
          dim_(si->getStateDimension()) {}

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override {
        const configuration a = to_eigen(s1, dim_), b = to_eigen(s2, dim_);
        const std::uint64_t nd = si_->getStateSpace()->validSegmentCount(s1, s2);
        const double inv = 1.0 / static_cast<double>(nd);
        std::size_t m = 0;
        lanes_[m++] = b;
        bool ok = for_each_bisection_index(nd, [&](std::uint64_t j) {
            lanes_[m++] = a + (static_cast<double>(j) * inv) * (b - a);
            return m < lanes || flush(m);
        });
        if (ok && m > 0) ok = flush(m);
        count(ok);
        return ok;
    }

    bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                     std::pair<ompl::base::State*, double>& last_valid) const override {
        const configuration a = to_eigen(s1, dim_), b = to_eigen(s2, dim_);
        const std::uint64_t nd = si_->getStateSpace()->validSegmentCount(s1, s2);
        const double inv = 1.0 / static_cast<double>(nd);
        // States j = 1 .. nd in order; the first batch with an invalid one says which.
        for (std::uint64_t j0 = 1; j0 <= nd; j0 += lanes) {
            const std::size_t m =
                static_cast<std::size_t>(std::min<std::uint64_t>(lanes, nd - j0 + 1));
            std::array<const configuration*, lanes> qs{};
            for (std::size_t l = 0; l < m; ++l) {
                lanes_[l] = a + (static_cast<double>(j0 + l) * inv) * (b - a);
                qs[l] = &lanes_[l];
            }
            checks_ += m;
            const unsigned free = checker_.valid_lanes(qs.data(), m);
            for (std::size_t l = 0; l < m; ++l) {
                if (free >> l & 1u) continue;
                const double t = static_cast<double>(j0 + l - 1) * inv;
                last_valid.second = t;
                if (last_valid.first)
                    si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
                count(false);
                return false;
            }
        }
        count(true);
        return true;
    }

    [[nodiscard]] const Checker& checker() const noexcept { return checker_; }
    // Configurations checked by this validator.
    [[nodiscard]] std::size_t checks() const noexcept { return checks_; }

private:
    [[nodiscard]] bool flush(std::size_t& m) const {
        std::array<const configuration*, lanes> qs{};
        for (std::size_t l = 0; l < m; ++l)
            qs[l] = &lanes_[l];
        checks_ += m;
        const bool ok = checker_.all_valid(qs.data(), m);
        m = 0;
        return ok;
    }
    void count(bool ok) const {
        if (ok)
            ++valid_;
        else
            ++invalid_;
    }

    mutable Checker checker_;
    std::size_t dim_;
    mutable std::array<configuration, lanes> lanes_;
    mutable std::size_t checks_ = 0;
};

} // namespace pcaprm::ompl_bridge
