# Benchmarks are built by CI so they keep compiling; they are run by hand (docs/benchmarks.md).
# bench_micro and bench_certify are not in `all` unless -DPCAPRM_EXTRAS=ON (`cmake --build build
# --target bench_micro` builds one): .ci/extras builds them after the README's test command, with
# bench_micro's smoke CTest (they cost about two minutes of CPU the README's command does not need).
if(PCAPRM_EXTRAS)
  set(_extra "")
else()
  set(_extra EXCLUDE_FROM_ALL)
endif()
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
  add_executable(bench_certify ${_extra} certify.cpp)
  target_link_libraries(bench_certify PRIVATE pcaprm::apps pcaprm_warnings)
endif()

if(benchmark_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/micro.cpp)
  if(TARGET pcaprm::urdf) # + the Panda's whole-robot check (its own TU: compiles in parallel)
    add_executable(bench_micro ${_extra} micro.cpp micro_panda.cpp)
    target_link_libraries(bench_micro PRIVATE pcaprm::pcaprm pcaprm::urdf nlohmann_json::nlohmann_json
                          benchmark::benchmark pcaprm_warnings)
  else()
    add_executable(bench_micro ${_extra} micro.cpp)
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
  # Narrowness sweeps on the synthetic oblique slot (docs/narrowness.md; ~31 s of CPU to compile).
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/narrowness.cpp)
    add_executable(bench_narrowness narrowness.cpp)
    target_include_directories(bench_narrowness SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(bench_narrowness PRIVATE pcaprm::pcaprm CLI11::CLI11
                          nlohmann_json::nlohmann_json ${_pcaprm_ompl_library} Threads::Threads
                          pcaprm_warnings)
  endif()
else()
  message(STATUS "pcaprm benchmarks: OMPL not found, bench_ompl_peer and bench_mbm skipped")
endif()

# The narrowness sweep: the shards' merge equal to one run (pcaprm's planners are deterministic
# given the seed), the statistics made from it, and bad arguments refused by name
# (docs/errors.md n1-n4).
if(PCAPRM_BUILD_TESTS AND TARGET bench_narrowness)
  set(_n ${CMAKE_BINARY_DIR}/narrowness)
  file(MAKE_DIRECTORY ${_n})
  # The sample budget binds long before the time budget: the records do not depend on time.
  set(_nargs --dims 2,6 --widths 0.03 --narrow all --runs 2 --time 120 --max-samples 20000 --planners pca,gaussian,growth-region --quiet)
  string(REPLACE ";" " " _nargs_text "${_nargs}")
  add_test(NAME bench_narrowness_shards_merge_to_one_run
           COMMAND sh -c "rm -f ${_n}/*.json && $0 $1 --json ${_n}/one.json --threads 2 && $0 $1 --shard 0/2 --json ${_n}/s0.json && $0 $1 --shard 1/2 --json ${_n}/s1.json && $0 --merge ${_n}/s0.json ${_n}/s1.json --json ${_n}/merged.json && python3 ${PROJECT_SOURCE_DIR}/benchmarks/compare_records.py ${_n}/one.json ${_n}/merged.json && python3 ${PROJECT_SOURCE_DIR}/benchmarks/narrowness_stats.py ${_n}/one.json"
                   $<TARGET_FILE:bench_narrowness> "${_nargs_text}")
  set_tests_properties(bench_narrowness_shards_merge_to_one_run PROPERTIES
    PASS_REGULAR_EXPRESSION "runs, [0-9]+ fields compared \\(times aside\\): the same.*every solved path verified: True.*\\| 6 \\| 5 \\| 0.03 \\| pca \\| [0-2]/2 \\|")
  # Where PCA pays (docs/narrowness.md): in an 8-D corridor of width 0.03 (narrow in 7
  # directions), 20 fixed seeds, 20,000 samples: PCA solved 18/20 and the Gaussian baseline 7/20
  # when measured; the test asserts at least 15 against at most 10.
  add_test(NAME bench_narrowness_pca_pays_in_a_corridor
           COMMAND bench_narrowness --dims 8 --widths 0.03 --narrow all --runs 20 --time 120
                   --max-samples 20000 --planners pca,gaussian --quiet)
  set_tests_properties(bench_narrowness_pca_pays_in_a_corridor PROPERTIES
    PASS_REGULAR_EXPRESSION "slot-d8-w0.03-m7 +(1[5-9]|20)/20 +([0-9]|10)/20")
  foreach(case
      "dims_one|--dims 1|--dims: 1 is outside 2 .. 64"
      "width_zero|--widths 0|--widths: 0.000000 is outside \\(0, 0.2\\]"
      "narrow_too_many|--dims 4 --narrow 4|--narrow: 4 directions in dimension 4 \\(at most d - 1\\)"
      "unknown_planner|--planners rrt|--planners: unknown planner 'rrt' \\(pca, ")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 args)
    list(GET parts 2 regex)
    separate_arguments(args)
    add_test(NAME bench_narrowness_bad_${name}
             COMMAND sh -c "\"$0\" \"$@\" 2>&1; echo \"exit=$?\"" $<TARGET_FILE:bench_narrowness> ${args})
    set_tests_properties(bench_narrowness_bad_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}[^\n]*\n(.*\n)?exit=2\n")
  endforeach()
endif()

# Smoke runs in CTest (a few seconds): the benchmarks keep compiling *and* running.
if(PCAPRM_BUILD_TESTS AND TARGET bench_table1)
  add_test(NAME bench_table1_smoke
           COMMAND bench_table1 --runs 2 --tasks t-object --samplers pca --max-samples 2000
                   --profiles strict,kautham-2013 --quiet)
  set_tests_properties(bench_table1_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "t-object, profile strict.*t-object, profile kautham-2013")
endif()
if(PCAPRM_BUILD_TESTS AND PCAPRM_EXTRAS AND TARGET bench_micro)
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
