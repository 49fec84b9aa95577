#pragma once
// pcaprm: adaptive PCA-based sampling and the region-based PRM of Rosell, Suarez, Perez,
// Hernandez, "Path Planning for Grasping Operations Using an Adaptive PCA-based Sampling Method",
// Autonomous Robots 2013. The core needs Eigen, Boost.Graph and nanoflann; the FCL checker and
// the TX90 + SAH flagship live in pcaprm/collision and pcaprm/robots.
#include "error.hpp"
#include "random.hpp"
// concepts and spaces
#include "space/box_space.hpp"
#include "space/configuration_space.hpp"
// regions
#include "region/box_region.hpp"
#include "region/pca_box.hpp"
#include "region/projected_ball.hpp"
#include "region/region.hpp"
// PCA
#include "pca/incremental_covariance.hpp"
#include "pca/principal_components.hpp"
#include "pca/principal_subspace.hpp"
// validity
#include "validity/motion_validator.hpp"
#include "validity/state_validity_checker.hpp"
// samplers
#include "sampling/adaptive_pca_sampler.hpp"
#include "sampling/bridge_sampler.hpp"
#include "sampling/gaussian_sampler.hpp"
#include "sampling/sampler.hpp"
#include "sampling/uniform_sampler.hpp"
// neighbours and roadmap
#include "neighbors/brute_force_index.hpp"
#include "neighbors/nanoflann_index.hpp"
#include "neighbors/neighbor_index.hpp"
#include "roadmap/roadmap.hpp"
// planners
#include "planner/goal_sampling.hpp"
#include "planner/parameters.hpp"
#include "planner/region_family.hpp"
#include "planner/region_prm.hpp"
#include "planner/strategy_combinators.hpp"
#include "planner/result.hpp"
