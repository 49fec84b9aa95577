#pragma once
// The adaptive PCA sampler (Algorithm 1) inside OMPL 1.5 (CMake component pcaprm::ompl, namespace
// pcaprm::ompl_bridge).
//
//   namespace ob = ompl::base;
//   pcaprm::ompl_bridge::pca_sampler_options opt;
//   opt.goal = goal_vector;                          // S starts as free samples near the goal
//   si->setValidStateSamplerAllocator(pcaprm::ompl_bridge::pca_valid_state_sampler_allocator(opt));
//   ompl::geometric::PRM prm(si);                    // any planner that uses valid samplers
//
// pca_valid_state_sampler (an ob::ValidStateSampler) draws from V_S with probability
// vs_probability and uniformly otherwise; every valid sample within join_radius of the goal
// joins S, so V_S adapts as the planner samples. pca_state_sampler (an ob::StateSampler) gives
// unchecked draws from a V_S you feed yourself, for planners that want targets (RRT-style).
// OMPL's interfaces are virtual; the PCA code underneath is pcaprm's, templated and inlined.
// Only real-vector state spaces (ob::RealVectorStateSpace) are supported.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/ValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "../error.hpp"
#include "../random.hpp"
#include "../sampling/adaptive_pca_sampler.hpp"
#include "../space/box_space.hpp"

namespace pcaprm::ompl_bridge {

namespace ob = ::ompl::base;

// --- conversions ----------------------------------------------------------------------------
[[nodiscard]] inline std::size_t real_vector_dimension(const ob::StateSpace& space) {
    if (dynamic_cast<const ob::RealVectorStateSpace*>(&space) == nullptr)
        throw error(errc::invalid_parameter,
                    "pcaprm::ompl_bridge needs an ompl::base::RealVectorStateSpace, got '" +
                        space.getName() + "'");
    return space.getDimension();
}
[[nodiscard]] inline Eigen::VectorXd to_eigen(const ob::State* s, std::size_t dim) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return Eigen::Map<const Eigen::VectorXd>(v, static_cast<Eigen::Index>(dim));
}
// A fixed-size configuration (Dim values) from a real-vector state.
template <int Dim>
[[nodiscard]] Eigen::Matrix<double, Dim, 1> to_vector(const ob::State* s) {
    static_assert(Dim > 0, "to_vector<Dim> needs a fixed dimension; to_eigen(s, dim) otherwise");
    return Eigen::Map<const Eigen::Matrix<double, Dim, 1>>(
        s->as<ob::RealVectorStateSpace::StateType>()->values);
}
template <class Derived>
void to_state(const Eigen::MatrixBase<Derived>& q, ob::State* s) {
    double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    Eigen::Map<Eigen::VectorXd>(v, q.size()) = q;
}
// pcaprm's box space with OMPL's bounds (Dim: the space's dimension, or Eigen::Dynamic).
template <int Dim = Eigen::Dynamic>
[[nodiscard]] box_space<Dim> make_box_space(const ob::RealVectorBounds& b) {
    const auto n = static_cast<Eigen::Index>(b.low.size());
    if (Dim != Eigen::Dynamic && n != Dim)
        throw error(errc::dimension_mismatch, "OMPL bounds have dimension " + std::to_string(n) +
                                                  ", expected " + std::to_string(Dim));
    using vector = Eigen::Matrix<double, Dim, 1>;
    return box_space<Dim>(vector(Eigen::Map<const Eigen::VectorXd>(b.low.data(), n)),
                          vector(Eigen::Map<const Eigen::VectorXd>(b.high.data(), n)));
}

// The box space of a real-vector state space (refuses any other kind, by name).
template <int Dim = Eigen::Dynamic>
[[nodiscard]] box_space<Dim> box_space_of(const ob::StateSpace& space) {
    (void)real_vector_dimension(space);
    return make_box_space<Dim>(space.as<ob::RealVectorStateSpace>()->getBounds());
}

// A pcaprm validity checker over SpaceInformation::isValid, for configurations of any size (one
// scratch state, not shared across threads).
// The base of MotionValidators whose checkMotion is a proof (certified_motion_validator.hpp):
// what RegionPRM's motion_check=certified asks the SpaceInformation's validator to be.
class certifying_motion_validator : public ob::MotionValidator {
public:
    using ob::MotionValidator::MotionValidator;
};

class space_information_checker {
public:
    explicit space_information_checker(const ob::SpaceInformation* si)
        : si_(si), scratch_(si->allocState(), [si](ob::State* s) { si->freeState(s); }),
          scratch2_(si->allocState(), [si](ob::State* s) { si->freeState(s); }) {}
    template <class Derived>
    [[nodiscard]] bool is_valid(const Eigen::MatrixBase<Derived>& q) const {
        to_state(q, scratch_.get());
        return si_->isValid(scratch_.get());
    }
    // The SpaceInformation's checkMotion: a proof only when its validator is a
    // certifying_motion_validator (certifies() says; RegionPRM checks it before a query).
    template <class Derived>
    [[nodiscard]] bool motion_certified(const Eigen::MatrixBase<Derived>& a,
                                        const Eigen::MatrixBase<Derived>& b) const {
        to_state(a, scratch_.get());
        to_state(b, scratch2_.get());
        return si_->checkMotion(scratch_.get(), scratch2_.get());
    }
    [[nodiscard]] bool certifies() const {
        return dynamic_cast<const certifying_motion_validator*>(si_->getMotionValidator().get()) !=
               nullptr;
    }

private:
    const ob::SpaceInformation* si_;
    std::shared_ptr<ob::State> scratch_, scratch2_;
};

// A std::uniform_random_bit_generator seeded from OMPL's RNG, so ompl::RNG::setSeed makes our
// draws reproducible too.
[[nodiscard]] inline std::mt19937_64 engine_from_ompl() {
    ::ompl::RNG rng; // its local seed derives from OMPL's global seed
    return std::mt19937_64(rng.getLocalSeed());
}

// --- the valid state sampler ------------------------------------------------------------------
struct pca_sampler_options {
    Eigen::VectorXd goal;         // required: S is seeded with free samples near it
    double seed_radius = 0.05;    // the initial S: free draws in this ball around the goal
    std::size_t seed_samples = 0; // how many (0: 2 d)
    std::size_t seed_attempts = 100'000;
    double join_radius = 0.15;   // a valid sample this close to the goal joins S (R_S)
    double vs_probability = 0.5; // share of draws from V_S; the others are uniform
    // +-5 sigma by default here: OMPL's PRM connects a sample only to its neighbours, so V_S must
    // reach further than in the region PRM (measured on the 6-D slot: +-3 sigma did not help
    // OMPL's PRM, +-5 sigma did; docs/benchmarks.md).
    pca_box_options box{5.0, 1e-3};
    std::size_t window = 0; // forgetting S (0: the paper's)
};

class pca_valid_state_sampler : public ob::ValidStateSampler {
public:
    pca_valid_state_sampler(const ob::SpaceInformation* si, pca_sampler_options opt)
        : ob::ValidStateSampler(si), dim_(real_vector_dimension(*si->getStateSpace())),
          space_(box_space_of(*si->getStateSpace())), checker_(si), opt_(std::move(opt)),
          vs_(dim_, opt_.box, 0, opt_.window), engine_(engine_from_ompl()),
          uniform_(si->allocStateSampler()) {
        name_ = "pcaprm_pca";
        detail::require_dimension(opt_.goal, static_cast<long>(dim_), "pca_sampler_options goal");
        space_.validate(opt_.goal, "pca_sampler_options goal");
        detail::require_positive(opt_.seed_radius, "pca_sampler_options seed_radius");
        detail::require_positive(opt_.join_radius, "pca_sampler_options join_radius");
        if (!(opt_.vs_probability >= 0.0 && opt_.vs_probability <= 1.0))
            throw error(errc::invalid_parameter, "pca_sampler_options vs_probability in [0, 1]");
        seed_set();
    }

    bool sample(ob::State* state) override {
        for (unsigned i = 0; i < attempts_; ++i) {
            std::optional<Eigen::VectorXd> q;
            if (uniform01(engine_) < opt_.vs_probability) {
                q = vs_.sample(space_, checker_, engine_);
            } else {
                uniform_->sampleUniform(state);
                if (si_->isValid(state)) q = to_eigen(state, dim_);
            }
            if (!q) continue;
            if ((*q - opt_.goal).norm() <= opt_.join_radius) vs_.add(*q);
            to_state(*q, state);
            return true;
        }
        return false;
    }

    bool sampleNear(ob::State* state, const ob::State* near, double distance) override {
        for (unsigned i = 0; i < attempts_; ++i) {
            uniform_->sampleUniformNear(state, near, distance);
            if (si_->isValid(state)) return true;
        }
        return false;
    }

    // V_S and S, for inspection.
    [[nodiscard]] adaptive_pca_sampler<>& pca() noexcept { return vs_; }

private:
    void seed_set() {
        const std::size_t want = opt_.seed_samples > 0 ? opt_.seed_samples : 2 * dim_;
        vs_.add(opt_.goal);
        Eigen::VectorXd x(static_cast<Eigen::Index>(dim_));
        for (std::size_t a = 0; a < opt_.seed_attempts && vs_.set_size() < want; ++a) {
            fill_uniform_in_unit_ball(x, engine_);
            const Eigen::VectorXd q = opt_.goal + opt_.seed_radius * x;
            if (in_bounds(space_, q) && checker_.is_valid(q)) vs_.add(q);
        }
        if (!vs_.ready())
            throw error(errc::too_few_samples,
                        "pca_valid_state_sampler: " + std::to_string(vs_.set_size()) +
                            " free samples within seed_radius " + std::to_string(opt_.seed_radius) +
                            " of the goal after " + std::to_string(opt_.seed_attempts) +
                            " attempts; PCA needs " + std::to_string(dim_) +
                            " (a larger seed_radius?)");
    }

    std::size_t dim_;
    box_space<> space_;
    space_information_checker checker_;
    pca_sampler_options opt_;
    adaptive_pca_sampler<> vs_;
    std::mt19937_64 engine_;
    ob::StateSamplerPtr uniform_;
};

[[nodiscard]] inline ob::ValidStateSamplerAllocator
pca_valid_state_sampler_allocator(pca_sampler_options opt) {
    return [opt](const ob::SpaceInformation* si) -> ob::ValidStateSamplerPtr {
        return std::make_shared<pca_valid_state_sampler>(si, opt);
    };
}

// --- the (unchecked) state sampler -------------------------------------------------------------
// Draws from a V_S you own and feed (shared_ptr), with probability vs_probability; uniform
// otherwise (and before V_S is ready). Near / Gaussian draws are OMPL's.
class pca_state_sampler : public ob::StateSampler {
public:
    pca_state_sampler(const ob::StateSpace* space, std::shared_ptr<adaptive_pca_sampler<>> vs,
                      double vs_probability = 0.5)
        : ob::StateSampler(space), space_(box_space_of(*space)), vs_(std::move(vs)),
          p_(vs_probability), engine_(engine_from_ompl()),
          uniform_(space->allocDefaultStateSampler()) {
        if (!vs_) throw error(errc::invalid_parameter, "pca_state_sampler needs a PCA sampler");
        if (!(p_ >= 0.0 && p_ <= 1.0))
            throw error(errc::invalid_parameter, "pca_state_sampler vs_probability in [0, 1]");
    }
    void sampleUniform(ob::State* state) override {
        if (vs_->ready() && uniform01(engine_) < p_)
            if (const auto q = vs_->draw(space_, engine_)) return to_state(*q, state);
        uniform_->sampleUniform(state);
    }
    void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
        uniform_->sampleUniformNear(state, near, distance);
    }
    void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
        uniform_->sampleGaussian(state, mean, stdDev);
    }

private:
    box_space<> space_;
    std::shared_ptr<adaptive_pca_sampler<>> vs_;
    double p_;
    std::mt19937_64 engine_;
    ob::StateSamplerPtr uniform_;
};

[[nodiscard]] inline ob::StateSamplerAllocator
pca_state_sampler_allocator(std::shared_ptr<adaptive_pca_sampler<>> vs,
                            double vs_probability = 0.5) {
    return [vs, vs_probability](const ob::StateSpace* space) -> ob::StateSamplerPtr {
        return std::make_shared<pca_state_sampler>(space, vs, vs_probability);
    };
}

} // namespace pcaprm::ompl_bridge
