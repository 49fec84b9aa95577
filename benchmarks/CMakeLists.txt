# Benchmarks are built by CI so they keep compiling; they are run by hand (docs/benchmarks.md).
#   bench_table1  Table 1 of the paper (tasks x samplers, R runs)          CLI11, nlohmann_json
#   bench_fig6    Fig. 6: success over the k_MS x k_VS grid                 CLI11, nlohmann_json
#   bench_micro   Google Benchmark micro-benchmarks                         benchmark
#   bench_ompl_peer  OMPL planners on the same tasks (only if OMPL is found)
#   bench_mbm     MotionBenchMaker problems, pcaprm and OMPL (OMPL + pcaprm::apps)
#   bench_certify the certified re-check of paths against the sampled one (pcaprm::apps)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(benchmark QUIET)
find_package(ompl QUIET)

if(NOT PCAPRM_WITH_FCL)
  message(STATUS "pcaprm benchmarks: need PCAPRM_WITH_FCL (the TX90+SAH tasks); skipped")
  return()
endif()

foreach(name table1 fig6)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
    add_executable(bench_${name} ${name}.cpp)
    target_link_libraries(bench_${name} PRIVATE pcaprm::pcaprm CLI11::CLI11
                          nlohmann_json::nlohmann_json Threads::Threads pcaprm_warnings)
  endif()
endforeach()

# The certified re-check against the sampled one (TX90 + SAH tasks and URDF scene files).
if(TARGET pcaprm::apps)
  add_executable(bench_certify certify.cpp)
  target_link_libraries(bench_certify PRIVATE pcaprm::apps pcaprm_warnings)
endif()

if(benchmark_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/micro.cpp)
  if(TARGET pcaprm::urdf) # + the Panda's whole-robot check (its own TU: compiles in parallel)
    add_executable(bench_micro micro.cpp micro_panda.cpp)
    target_link_libraries(bench_micro PRIVATE pcaprm::pcaprm pcaprm::urdf nlohmann_json::nlohmann_json
                          benchmark::benchmark pcaprm_warnings)
  else()
    add_executable(bench_micro micro.cpp)
    target_link_libraries(bench_micro PRIVATE pcaprm::pcaprm benchmark::benchmark pcaprm_warnings)
  endif()
else()
  message(STATUS "pcaprm benchmarks: Google Benchmark not found, bench_micro skipped")
endif()

if(ompl_FOUND OR OMPL_FOUND)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ompl_peer.cpp)
    # Debian's omplConfig.cmake appends the Boost .so dev links and ode to OMPL_LIBRARIES
    # whether or not they are installed; libompl itself carries its runtime dependencies.
    list(GET OMPL_LIBRARIES 0 _pcaprm_ompl_library)
    add_executable(bench_ompl_peer ompl_peer.cpp)
    target_include_directories(bench_ompl_peer SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(bench_ompl_peer PRIVATE pcaprm::pcaprm CLI11::CLI11
                          nlohmann_json::nlohmann_json ${_pcaprm_ompl_library} pcaprm_warnings)
  endif()
  if(TARGET pcaprm::apps AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mbm.cpp)
    add_executable(bench_mbm mbm.cpp)
    target_include_directories(bench_mbm SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(bench_mbm PRIVATE pcaprm::apps ${_pcaprm_ompl_library} Threads::Threads
                          pcaprm_warnings)
    # The shipped subset by default; the converter for VAMP's archive and MotionBenchMaker folders.
    target_compile_definitions(bench_mbm PRIVATE
      PCAPRM_MBM_DEFAULT_PROBLEMS="${PROJECT_SOURCE_DIR}/data/mbm/panda"
      PCAPRM_MBM_CONVERTER="${PROJECT_SOURCE_DIR}/data/tools/mbm_to_scene.py")
  endif()
else()
  message(STATUS "pcaprm benchmarks: OMPL not found, bench_ompl_peer and bench_mbm skipped")
endif()

# Smoke runs in CTest (a few seconds): the benchmarks keep compiling *and* running.
if(PCAPRM_BUILD_TESTS AND TARGET bench_table1 AND TARGET bench_micro)
  add_test(NAME bench_table1_smoke
           COMMAND bench_table1 --runs 2 --tasks t-object --samplers pca --max-samples 2000
                   --profiles strict,kautham-2013 --quiet)
  set_tests_properties(bench_table1_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "t-object, profile strict.*t-object, profile kautham-2013")
  add_test(NAME bench_micro_smoke COMMAND bench_micro --benchmark_filter=Tx90Fk --benchmark_min_time=0.01)
  set_tests_properties(bench_micro_smoke PROPERTIES PASS_REGULAR_EXPRESSION "BM_Tx90Fk")
endif()

# The demo's JSON line names the profile and the strict re-check's verdict in every profile.
if(PCAPRM_BUILD_TESTS AND TARGET tx90_sah_grasp)
  add_test(NAME demo_strict_verified COMMAND tx90_sah_grasp --task t-object --seed 1)
  set_tests_properties(demo_strict_verified PROPERTIES
    PASS_REGULAR_EXPRESSION "\"profile\":\"strict\".*\"solved\":true.*\"verified\":true")
  # Seed 1 of kautham-2013 on t-object: solved through an edge that the strict re-check rejects.
  add_test(NAME demo_kautham_solved_not_verified
           COMMAND tx90_sah_grasp --task t-object --profile kautham-2013 --seed 1)
  set_tests_properties(demo_kautham_solved_not_verified PROPERTIES
    PASS_REGULAR_EXPRESSION "\"profile\":\"kautham-2013\".*\"solved\":true.*\"verified\":false")
  add_test(NAME demo_bad_setting COMMAND tx90_sah_grasp --set colour=red)
  set_tests_properties(demo_bad_setting PROPERTIES PASS_REGULAR_EXPRESSION "unknown setting 'colour'")
endif()
