#pragma once
// The planner instances the apps layer's entry points use for the shipped robots, as X-macros:
// one `strategy_run` (apps/plan.hpp) per strategy in the V_S slot, checker and region family.
// Define PCAPRM_SEPARATE_COMPILATION in every translation unit of a program and
// apps/grasp.hpp and apps/robot_planning.hpp declare them `extern template`: those units then
// compile no planner, and one unit per instance set compiles it once for the program, e.g.
//
//   // grasp_pca.cpp, compiled with -DPCAPRM_SEPARATE_COMPILATION like the rest
//   #include <pcaprm/apps/grasp.hpp>
//   PCAPRM_GRASP_INSTANCES(template, pcaprm::apps::tx90_sah_checker)
//
// The project's own programs do this through the CMake option PCAPRM_SEPARATE_COMPILATION
// (ON by default; the library pcaprm_apps_compiled). Without the macro, everything stays
// header-only, as for any other type.
#include <random>

// The strategies of sampler_kind (PCAPRM_STRATEGIES, apps/plan.hpp) for one checker and region
// family. EXTERN: `extern template` (declarations) or `template` (definitions).
#define PCAPRM_APPS_STRATEGY_RUN(e, name, EXTERN, DIM, SPACE, CHECKER, REGIONS, METRIC, STOP)      \
    EXTERN struct ::pcaprm::apps::plan_detail::strategy_run<                                       \
        SPACE, CHECKER, REGIONS,                                                                   \
        ::pcaprm::apps::strategy_of<::pcaprm::apps::sampler_kind::e, DIM>::type, METRIC,           \
        std::mt19937_64, STOP>;
#define PCAPRM_APPS_STRATEGY_RUNS(EXTERN, DIM, SPACE, CHECKER, REGIONS, METRIC, STOP)              \
    PCAPRM_STRATEGIES(PCAPRM_APPS_STRATEGY_RUN, EXTERN, DIM, SPACE, CHECKER, REGIONS, METRIC, STOP)

// plan_grasp(checker, task, kind, rng, options, trace) with std::mt19937_64, for CHECKER.
#define PCAPRM_GRASP_INSTANCES(EXTERN, CHECKER)                                                    \
    PCAPRM_APPS_STRATEGY_RUNS(EXTERN, ::pcaprm::apps::dimension,                                   \
                              ::pcaprm::box_space<::pcaprm::apps::dimension>, CHECKER,             \
                              ::pcaprm::apps::grasp_regions, ::pcaprm::apps::tx90_sah_edge_metric, \
                              ::pcaprm::never_stop)

// plan_robot(checker, task, kind, rng, options, trace, stop) with std::mt19937_64, for CHECKER
// and STOP, both region spaces (joint and tip).
#define PCAPRM_ROBOT_INSTANCES(EXTERN, CHECKER, STOP)                                              \
    PCAPRM_APPS_STRATEGY_RUNS(EXTERN, ::Eigen::Dynamic, ::pcaprm::box_space<>, CHECKER,            \
                              ::pcaprm::ball_regions<::Eigen::VectorXd>, ::pcaprm::space_distance, \
                              STOP)                                                                \
    PCAPRM_APPS_STRATEGY_RUNS(EXTERN, ::Eigen::Dynamic, ::pcaprm::box_space<>, CHECKER,            \
                              ::pcaprm::robots::urdf_tip_regions, ::pcaprm::space_distance, STOP)

// The sets the project's programs use: the FCL checkers, plain and timed (the benchmarks).
#define PCAPRM_GRASP_PROGRAM_INSTANCES(EXTERN)                                                     \
    PCAPRM_GRASP_INSTANCES(EXTERN, ::pcaprm::apps::tx90_sah_checker)                               \
    PCAPRM_GRASP_INSTANCES(EXTERN, ::pcaprm::timed_checker<::pcaprm::apps::tx90_sah_checker>)
#define PCAPRM_ROBOT_PROGRAM_INSTANCES(EXTERN)                                                     \
    PCAPRM_ROBOT_INSTANCES(EXTERN, ::pcaprm::apps::robot_checker, ::pcaprm::never_stop)            \
    PCAPRM_ROBOT_INSTANCES(EXTERN, ::pcaprm::timed_checker<::pcaprm::apps::robot_checker>,         \
                           ::pcaprm::deadline_stop)
