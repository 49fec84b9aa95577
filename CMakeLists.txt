cmake_minimum_required(VERSION 3.20)
project(pcaprm VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Adaptive PCA-based sampling and region-based PRM (header-only, C++20)")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PCAPRM_IS_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(PCAPRM_IS_TOP_LEVEL ON)
endif()

option(PCAPRM_WITH_FCL "Provide the FCL collision checker and the TX90+SAH flagship (pcaprm::fcl)" ON)
option(PCAPRM_BUILD_TESTS "Build the doctest suites" ${PCAPRM_IS_TOP_LEVEL})
option(PCAPRM_BUILD_EXAMPLES "Build the examples" ${PCAPRM_IS_TOP_LEVEL})
option(PCAPRM_BUILD_BENCHMARKS "Build the benchmarks" ${PCAPRM_IS_TOP_LEVEL})
option(PCAPRM_EXTRAS "Also build what the README's test command leaves out: the third robot package's program (tests/robot3) and bench_micro, bench_certify (.ci/extras)" OFF)
option(PCAPRM_SANITIZE "Build tests and examples with ASan + UBSan" OFF)
option(PCAPRM_FUZZ "Build only the libFuzzer targets of tests/fuzz (needs clang)" OFF)

if(PCAPRM_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# --- dependencies (Debian 12 packages) ---------------------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)            # Boost.Graph and disjoint_sets are header-only here
find_package(nanoflann REQUIRED)         # Debian 1.4.3+ds ships a config that says 1.4.2
if(PCAPRM_WITH_FCL)
  find_package(fcl 0.7 REQUIRED)
endif()

# --- header-only targets -------------------------------------------------------------------------
add_library(pcaprm_core INTERFACE)
add_library(pcaprm::core ALIAS pcaprm_core)
set_target_properties(pcaprm_core PROPERTIES EXPORT_NAME core)
target_compile_features(pcaprm_core INTERFACE cxx_std_20)
target_include_directories(pcaprm_core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pcaprm_core INTERFACE Eigen3::Eigen Boost::headers nanoflann::nanoflann)

# pcaprm::core needs Eigen, Boost and nanoflann only. pcaprm::fcl (the FCL checker, the TX90+SAH
# flagship and its application headers) is a package component of its own, exported separately,
# so find_package(pcaprm) never looks for FCL: find_package(pcaprm COMPONENTS fcl) does.
# pcaprm::pcaprm is everything that was built (core + fcl).
add_library(pcaprm_all INTERFACE)
add_library(pcaprm::pcaprm ALIAS pcaprm_all)
set_target_properties(pcaprm_all PROPERTIES EXPORT_NAME pcaprm)
target_link_libraries(pcaprm_all INTERFACE pcaprm_core)
if(PCAPRM_WITH_FCL)
  add_library(pcaprm_fcl INTERFACE)
  add_library(pcaprm::fcl ALIAS pcaprm_fcl)
  set_target_properties(pcaprm_fcl PROPERTIES EXPORT_NAME fcl)
  target_link_libraries(pcaprm_fcl INTERFACE pcaprm_core fcl)
  # Where apps::load_task finds the shipped tasks (data/tasks/*.json): the source tree's data/ in
  # a build tree or add_subdirectory, <prefix>/share/pcaprm when installed. $PCAPRM_DATA_DIR
  # overrides it at run time.
  target_compile_definitions(pcaprm_fcl INTERFACE
    "$<BUILD_INTERFACE:PCAPRM_DATA_DIR=\"${PROJECT_SOURCE_DIR}/data\">"
    "$<INSTALL_INTERFACE:PCAPRM_DATA_DIR=\"$<INSTALL_PREFIX>/${CMAKE_INSTALL_DATADIR}/pcaprm\">")
  target_link_libraries(pcaprm_all INTERFACE pcaprm_fcl)
  set(_pcaprm_fcl_targets pcaprm_fcl pcaprm_all)
  set(_pcaprm_targets pcaprm_core)
else()
  set(_pcaprm_targets pcaprm_core pcaprm_all)
endif()

# Robots from URDF + SRDF files (include/pcaprm/urdf: robots::urdf_robot, its IK and regions):
# urdfdom reads the kinematics, tinyxml2 the XML. No FCL: the checker is pcaprm::fcl's. Exported
# in its own set; find_package(pcaprm COMPONENTS urdf) looks for urdfdom and tinyxml2.
option(PCAPRM_WITH_URDF "Provide robots from URDF + SRDF files (pcaprm::urdf: urdfdom, tinyxml2)" ON)
if(PCAPRM_WITH_URDF)
  find_package(urdfdom REQUIRED)   # Debian: liburdfdom-dev
  find_package(tinyxml2 REQUIRED)  # Debian: libtinyxml2-dev
  add_library(pcaprm_urdf INTERFACE)
  add_library(pcaprm::urdf ALIAS pcaprm_urdf)
  set_target_properties(pcaprm_urdf PROPERTIES EXPORT_NAME urdf)
  target_link_libraries(pcaprm_urdf INTERFACE pcaprm_core urdfdom::urdfdom_model tinyxml2::tinyxml2)
endif()

# The application layer (include/pcaprm/apps: scene and view files, planning a scene's robot, the
# programs' CLI pieces): FCL, the URDF robots, nlohmann-json and CLI11. Exported in its own set;
# find_package(pcaprm COMPONENTS apps) looks for all of them.
option(PCAPRM_WITH_APPS "Provide the application layer (pcaprm::apps: needs FCL, urdf, nlohmann-json, CLI11)" ON)
if(PCAPRM_WITH_APPS AND PCAPRM_WITH_FCL AND PCAPRM_WITH_URDF)
  find_package(nlohmann_json 3 REQUIRED) # Debian: nlohmann-json3-dev
  find_package(CLI11 REQUIRED)           # Debian: libcli11-dev
  add_library(pcaprm_apps INTERFACE)
  add_library(pcaprm::apps ALIAS pcaprm_apps)
  set_target_properties(pcaprm_apps PROPERTIES EXPORT_NAME apps)
  target_link_libraries(pcaprm_apps INTERFACE pcaprm_fcl pcaprm_urdf nlohmann_json::nlohmann_json
                                              CLI11::CLI11)
endif()

# OMPL adapters (include/pcaprm/ompl): built and tested when OMPL 1.5 is found. Not part of the
# exported targets: find_package(pcaprm COMPONENTS ompl) creates pcaprm::ompl (see the config).
option(PCAPRM_WITH_OMPL "Provide pcaprm::ompl if OMPL is found" ON)
if(PCAPRM_WITH_OMPL)
  find_package(ompl QUIET)
  if(ompl_FOUND OR OMPL_FOUND)
    # Debian's omplConfig.cmake appends Boost .so dev links and ode to OMPL_LIBRARIES whether or
    # not they are installed; libompl itself carries its runtime dependencies.
    list(GET OMPL_LIBRARIES 0 _pcaprm_ompl_library)
    add_library(pcaprm_ompl INTERFACE)
    add_library(pcaprm::ompl ALIAS pcaprm_ompl)
    target_include_directories(pcaprm_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(pcaprm_ompl INTERFACE pcaprm_core ${_pcaprm_ompl_library})
  endif()
endif()

# Warnings for everything this project builds itself (not imposed on users).
add_library(pcaprm_warnings INTERFACE)
target_compile_options(pcaprm_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(PCAPRM_SANITIZE)
  # GCC 12 reports -Wmaybe-uninitialized false positives in std::optional / Eigen storage once the
  # sanitizers instrument the code; the Release build stays clean with the warning on.
  target_compile_options(pcaprm_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(pcaprm_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
  target_link_options(pcaprm_warnings INTERFACE -fsanitize=address,undefined)
endif()

# --- install + package ---------------------------------------------------------------------------
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pcaprm PATTERN tools EXCLUDE)
install(TARGETS ${_pcaprm_targets} EXPORT pcaprmTargets)
install(EXPORT pcaprmTargets NAMESPACE pcaprm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcaprm)
if(PCAPRM_WITH_FCL)
  install(TARGETS ${_pcaprm_fcl_targets} EXPORT pcaprmFclTargets)
  install(EXPORT pcaprmFclTargets NAMESPACE pcaprm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcaprm)
endif()
if(PCAPRM_WITH_URDF)
  install(TARGETS pcaprm_urdf EXPORT pcaprmUrdfTargets)
  install(EXPORT pcaprmUrdfTargets NAMESPACE pcaprm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcaprm)
endif()
set(PCAPRM_WITH_FCL_VALUE ${PCAPRM_WITH_FCL})
set(PCAPRM_WITH_URDF_VALUE ${PCAPRM_WITH_URDF})
if(TARGET pcaprm_apps)
  install(TARGETS pcaprm_apps EXPORT pcaprmAppsTargets)
  install(EXPORT pcaprmAppsTargets NAMESPACE pcaprm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcaprm)
  set(PCAPRM_WITH_APPS_VALUE ON)
else()
  set(PCAPRM_WITH_APPS_VALUE OFF)
endif()
configure_package_config_file(cmake/pcaprmConfig.cmake.in
  ${PROJECT_BINARY_DIR}/pcaprmConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcaprm)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pcaprmConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/pcaprmConfig.cmake ${PROJECT_BINARY_DIR}/pcaprmConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pcaprm)

# --- project's own programs ----------------------------------------------------------------------
if(PCAPRM_FUZZ) # the fuzz targets and nothing else (no tests, examples, benchmarks)
  add_subdirectory(tests/fuzz)
  return()
endif()
# The apps layer compiled once for the project's own programs instead of in every program that
# uses it (docs/benchmarks.md, "Build cost"): the planner instances (apps/impl/instances.hpp),
# one unit per region family (both checkers), and the out-of-line functions (apps/impl/*.ipp),
# linked by the programs through pcaprm_apps_compiled, which defines PCAPRM_SEPARATE_COMPILATION
# for them. Users get the same by the same macro (apps/impl/config.hpp).
option(PCAPRM_SEPARATE_COMPILATION "Compile the apps layer once for the project's programs"
       ${PCAPRM_IS_TOP_LEVEL})
if(PCAPRM_SEPARATE_COMPILATION AND TARGET pcaprm_apps AND NOT PCAPRM_FUZZ)
  set(_tx90 "pcaprm::apps::tx90_sah_checker")
  set(_tx90_timed "pcaprm::timed_checker<pcaprm::apps::tx90_sah_checker>")
  set(_urdf "pcaprm::apps::robot_checker")
  set(_urdf_timed "pcaprm::timed_checker<pcaprm::apps::robot_checker>")
  set(_runs "PCAPRM_APPS_STRATEGY_RUNS(template, Eigen::Dynamic, pcaprm::box_space<>")
  set(_joint "pcaprm::ball_regions<Eigen::VectorXd>, pcaprm::space_distance")
  set(_tip "pcaprm::robots::urdf_tip_regions, pcaprm::space_distance")
  # One unit per region family with both checkers, plain and timed (& separates the lines): the
  # two share the headers, the regions' and the checker's code, so one unit compiles them once
  # (docs/benchmarks.md, "Build cost": 2 units of a pair cost ~1.5 merged ones).
  set(_units
    "grasp|grasp.hpp|PCAPRM_GRASP_INSTANCES(template, ${_tx90})&PCAPRM_GRASP_INSTANCES(template, ${_tx90_timed})"
    "robot_joint|robot_planning.hpp|${_runs}, ${_urdf}, ${_joint}, pcaprm::never_stop)&${_runs}, ${_urdf_timed}, ${_joint}, pcaprm::deadline_stop)"
    "robot_tip|robot_planning.hpp|${_runs}, ${_urdf}, ${_tip}, pcaprm::never_stop)&${_runs}, ${_urdf_timed}, ${_tip}, pcaprm::deadline_stop)"
    "scene_file|impl/scene_file.ipp|-"
    "robot_scene|impl/robot_scene.ipp|-"
    "robot_program|program.hpp+impl/narrowing.ipp|PCAPRM_PROGRAM_INSTANCE(template)")
  # Two libraries, so that a TX90 program (the demo) builds only what it uses: the grasp
  # instances and the scene reader; the URDF robot's instances and robot_scene on top.
  set(_sources "")
  set(_urdf_sources "")
  foreach(u IN LISTS _units)
    string(REPLACE "|" ";" u "${u}")
    list(GET u 0 _name)
    list(GET u 1 _header)
    list(GET u 2 _macro)
    if(_macro STREQUAL "-")
      set(_macro "")
    endif()
    string(REPLACE "&" "\n" _macro "${_macro}")
    # Several headers (a+b): one unit, so that what they share is compiled once (the narrowing
    # code rides on the program's unit, which has the checkers of both robots already).
    string(REPLACE "+" ">\n#include <pcaprm/apps/" _header "${_header}")
    file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/instances/${_name}.cpp
         CONTENT "// Generated by CMakeLists.txt (PCAPRM_SEPARATE_COMPILATION).\n#include <pcaprm/apps/${_header}>\n${_macro}\n")
    if(_name MATCHES "^robot")
      list(APPEND _urdf_sources ${PROJECT_BINARY_DIR}/instances/${_name}.cpp)
    else()
      list(APPEND _sources ${PROJECT_BINARY_DIR}/instances/${_name}.cpp)
    endif()
  endforeach()
  add_library(pcaprm_apps_compiled STATIC EXCLUDE_FROM_ALL ${_sources}) # built for its programs
  target_compile_definitions(pcaprm_apps_compiled PUBLIC PCAPRM_SEPARATE_COMPILATION)
  target_link_libraries(pcaprm_apps_compiled PUBLIC pcaprm_apps PRIVATE pcaprm_warnings)
  add_library(pcaprm_apps_compiled_urdf STATIC EXCLUDE_FROM_ALL ${_urdf_sources})
  target_link_libraries(pcaprm_apps_compiled_urdf PUBLIC pcaprm_apps_compiled PRIVATE pcaprm_warnings)
endif()
# Links pcaprm_apps_compiled (and with URDF, the URDF robot's part) into a program that uses the
# apps layer (when they are built).
function(pcaprm_use_apps_compiled target)
  cmake_parse_arguments(U "URDF" "" "" ${ARGN})
  if(U_URDF AND TARGET pcaprm_apps_compiled_urdf)
    target_link_libraries(${target} PRIVATE pcaprm_apps_compiled_urdf)
  elseif(TARGET pcaprm_apps_compiled)
    target_link_libraries(${target} PRIVATE pcaprm_apps_compiled)
  endif()
endfunction()

if(PCAPRM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PCAPRM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PCAPRM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
# The programs that use the apps layer (apps/grasp.hpp, robot_planning.hpp, scene_file.hpp).
foreach(t ompl_pca_sampler bench_table1 bench_fig6 bench_ompl_peer test_hand_arm
          test_profiles test_ompl test_collision test_urdf input_memory)
  if(TARGET ${t})
    pcaprm_use_apps_compiled(${t})
  endif()
endforeach()
foreach(t pcaprm_plan pcaprm_narrow tx90_sah_grasp bench_mbm bench_micro bench_certify certify_edges) # + the URDF robot's
  if(TARGET ${t})
    pcaprm_use_apps_compiled(${t} URDF)
  endif()
endforeach()
# Test programs with several sources that share heavy headers or instances as unity builds (one
# unit each): what their sources share is compiled once, not once per source (docs/benchmarks.md,
# "Build cost"). Not test_core: its sources share little, and five of them as one unit took more
# CPU time than as five units (137 s against 119 s).
foreach(t test_planner test_profiles test_ompl)
  if(TARGET ${t})
    set_target_properties(${t} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
endforeach()
# Separate compilation is real: the demo's object file defines no planner instance and no scene
# reader, and refers to those of pcaprm_apps_compiled (the compiled program over the shipped
# packages, apps/program.hpp's PCAPRM_PROGRAM_INSTANCE), so it is not vacuous.
if(PCAPRM_BUILD_TESTS AND TARGET pcaprm_apps_compiled AND TARGET tx90_sah_grasp)
  add_test(NAME separate_compilation_demo_compiles_no_planner
           COMMAND sh -c "o='$<TARGET_OBJECTS:tx90_sah_grasp>'; d=$(nm -C --defined-only \"$o\" | grep -cE 'strategy_run<|apps::parse_scene\\(|apps::load_scene\\('); u=$(nm -C --undefined-only \"$o\" | grep -cE 'strategy_run<|apps::load_scene\\(|apps::plan_program<'); echo defined=$d undefined=$u")
  set_tests_properties(separate_compilation_demo_compiles_no_planner PROPERTIES
    PASS_REGULAR_EXPRESSION "defined=0 undefined=[1-9]")
endif()
if(PCAPRM_BUILD_TESTS)
  include(tests/cmake/cli_tests.cmake) # needs the programs' targets
  include(tests/cmake/robot_tests.cmake)
  include(tests/cmake/mbm_tests.cmake)
  include(tests/cmake/reliability_tests.cmake)
  include(tests/cmake/narrowing_tests.cmake)
endif()
