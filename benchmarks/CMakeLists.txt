# Benchmarks are built by CI so they keep compiling; they are run by hand (docs/benchmarks.md).
#   bench_table1  Table 1 of the paper (tasks x samplers, R runs)          CLI11, nlohmann_json
#   bench_fig6    Fig. 6: success over the k_MS x k_VS grid                 CLI11, nlohmann_json
#   bench_micro   Google Benchmark micro-benchmarks                         benchmark
#   bench_ompl_peer  OMPL planners on the same tasks (only if OMPL is found)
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

if(benchmark_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/micro.cpp)
  add_executable(bench_micro micro.cpp)
  target_link_libraries(bench_micro PRIVATE pcaprm::pcaprm benchmark::benchmark pcaprm_warnings)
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
else()
  message(STATUS "pcaprm benchmarks: OMPL not found, bench_ompl_peer skipped")
endif()
