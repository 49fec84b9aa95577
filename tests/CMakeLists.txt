find_package(doctest 2.4.9 REQUIRED)

# A few test executables (not one per file): template-heavy code compiles slowly on 2 cores.
# doctest's main is compiled once and linked into each of them.
add_library(pcaprm_test_main OBJECT test_main.cpp)
target_link_libraries(pcaprm_test_main PRIVATE doctest::doctest pcaprm_warnings)
function(pcaprm_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} $<TARGET_OBJECTS:pcaprm_test_main> ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} doctest::doctest pcaprm_warnings)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

find_package(CLI11 REQUIRED)
pcaprm_add_test(test_core SOURCES test_concepts.cpp test_pca.cpp test_regions.cpp test_neighbors.cpp
                test_apps.cpp test_output_files.cpp test_input_files.cpp LIBS pcaprm::core
                CLI11::CLI11)
pcaprm_add_test(test_planner SOURCES test_prm.cpp test_errors.cpp test_baselines.cpp test_composition.cpp
                test_lazy_edges.cpp
                LIBS pcaprm::core)
# The statistical narrow-passage tests (tens of seconds): not part of the sanitizer run.
pcaprm_add_test(test_narrow_passage SOURCES test_narrow_passage.cpp LIBS pcaprm::core)
if(PCAPRM_WITH_FCL)
  foreach(t robot hand_arm)
    pcaprm_add_test(test_${t} SOURCES test_${t}.cpp LIBS pcaprm::pcaprm)
  endforeach()
  pcaprm_add_test(test_collision SOURCES test_collision.cpp test_meshes.cpp test_broad_phase.cpp test_certified.cpp
                  test_narrow_phase.cpp
                  LIBS pcaprm::pcaprm)
  # The application layer: profiles, settings, scene files (reads data/tasks of the source tree).
  find_package(nlohmann_json 3 REQUIRED)
  pcaprm_add_test(test_profiles SOURCES test_profiles.cpp test_scene_file.cpp test_view_file.cpp
                  LIBS pcaprm::pcaprm nlohmann_json::nlohmann_json CLI11::CLI11)
  target_compile_definitions(test_profiles PRIVATE PCAPRM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The long differential test of the analytic narrow phase (10^6 configurations and more;
  # docs/benchmarks.md): built on demand, `cmake --build build --target narrow_phase_diff`.
  add_executable(narrow_phase_diff EXCLUDE_FROM_ALL tools/narrow_phase_diff.cpp)
  target_link_libraries(narrow_phase_diff PRIVATE pcaprm::pcaprm pcaprm_warnings)
  # The certified motion check against dense sampling on many random edges (docs/benchmarks.md,
  # "Certified motions"): built on demand, `cmake --build build --target certify_edges`.
  if(TARGET pcaprm::apps)
    add_executable(certify_edges EXCLUDE_FROM_ALL tools/certify_edges.cpp)
    target_link_libraries(certify_edges PRIVATE pcaprm::apps pcaprm_warnings)
    # The free space near a goal at narrowed clearances (docs/narrowness.md):
    # `cmake --build build --target goal_pocket`.
    add_executable(goal_pocket EXCLUDE_FROM_ALL tools/goal_pocket.cpp)
    target_link_libraries(goal_pocket PRIVATE pcaprm::apps pcaprm_warnings)
    pcaprm_use_apps_compiled(goal_pocket URDF)
    # The checker with and without its sphere tier on many configurations (docs/benchmarks.md,
    # "Covering spheres"): `cmake --build build --target sphere_tier_diff`.
    add_executable(sphere_tier_diff EXCLUDE_FROM_ALL tools/sphere_tier_diff.cpp)
    target_link_libraries(sphere_tier_diff PRIVATE pcaprm::apps pcaprm_warnings)
  endif()
  # Peak memory of reading a scene file or a mesh, as a multiple of its size (issue 19; the
  # CTests input_memory_* in tests/cmake/reliability_tests.cmake, docs/benchmarks.md).
  add_executable(input_memory tools/input_memory.cpp)
  target_link_libraries(input_memory PRIVATE pcaprm::pcaprm nlohmann_json::nlohmann_json
                                             pcaprm_warnings)
endif()

# Robots from URDF + SRDF (the planar arm of tests/data/urdf, the shipped Panda), checked with FCL.
if(TARGET pcaprm::urdf AND PCAPRM_WITH_FCL)
  set(_urdf_sources test_urdf.cpp test_certified_urdf.cpp test_covering_spheres.cpp test_sphere_batch.cpp)
  set(_urdf_libs pcaprm::urdf pcaprm::fcl)
  if(TARGET pcaprm::apps) # + URDF robots' scene files (allowed collisions, the writer)
    list(APPEND _urdf_sources test_robot_scene.cpp)
    list(APPEND _urdf_libs pcaprm::apps)
  endif()
  pcaprm_add_test(test_urdf SOURCES ${_urdf_sources} LIBS ${_urdf_libs})
  target_compile_definitions(test_urdf PRIVATE PCAPRM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  pcaprm_use_apps_compiled(test_urdf URDF)
endif()

# Robot #3 (docs/robots.md, "A third robot"): the one planning program with one more robot
# package, a sphere in a box (tests/robot3/sphere_package.hpp); CTests robot3_* in
# tests/cmake/robot_tests.cmake. Its build (a program over three packages, about a minute of CPU) is
# not in the README's test command: .ci/extras configures with -DPCAPRM_EXTRAS=ON afterwards and
# runs `ctest -R 'robot3|bench_micro'` (option in the top-level CMakeLists.txt).
if(PCAPRM_EXTRAS AND TARGET pcaprm::apps)
  add_executable(plan_with_sphere robot3/plan_with_sphere.cpp)
  target_link_libraries(plan_with_sphere PRIVATE pcaprm::apps pcaprm_warnings)
  pcaprm_use_apps_compiled(plan_with_sphere URDF)
endif()

if(TARGET pcaprm::ompl)
  if(PCAPRM_WITH_FCL) # + RegionPRM with the flagship's wrist regions behind OMPL
    pcaprm_add_test(test_ompl SOURCES test_ompl.cpp test_ompl_grasp.cpp LIBS pcaprm::ompl pcaprm::pcaprm)
  else()
    pcaprm_add_test(test_ompl SOURCES test_ompl.cpp LIBS pcaprm::ompl)
  endif()
endif()

# A type that misses a concept requirement must fail with a message naming the requirement.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
add_test(NAME concept_error_names_requirement
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
                 -isystem ${_eigen_inc} ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/missing_distance.cpp)
set_tests_properties(concept_error_names_requirement PROPERTIES
  PASS_REGULAR_EXPRESSION "required expression [^\n]*s\\.distance\\(a, b\\)[^\n]* is invalid")

# A temporary space passed to a planner or a motion validator (which keep pointers) must not
# compile: deleted rvalue constructors.
foreach(f temporary_space temporary_space_validator)
  add_test(NAME compile_fail_${f}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
                   -isystem ${_eigen_inc} ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/${f}.cpp)
  set_tests_properties(compile_fail_${f} PROPERTIES
    PASS_REGULAR_EXPRESSION "use of deleted function[^\n]*const Space&&")
endforeach()

# A strategy that misses a member fails where the planner is declared, naming the requirement.
add_test(NAME compile_fail_strategy_missing_observe
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
                 -isystem ${_eigen_inc} ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/strategy_missing_observe.cpp)
set_tests_properties(compile_fail_strategy_missing_observe PROPERTIES
  PASS_REGULAR_EXPRESSION "required expression [^\n]*s\\.observe\\(ctx, q, joins\\)[^\n]* is invalid")

# The CMake package works for downstream projects: installed + find_package (core alone with FCL
# and OMPL made unfindable; the fcl and ompl components; a missing component's message), and
# add_subdirectory.
set(_pkg ${CMAKE_CURRENT_BINARY_DIR}/package)
set(_consumer '${CMAKE_COMMAND}' -S '${CMAKE_CURRENT_SOURCE_DIR}/package' -DCMAKE_PREFIX_PATH='${_pkg}/prefix' -DCMAKE_BUILD_TYPE=Release)
list(JOIN _consumer " " _consumer)
add_test(NAME package_install
         COMMAND sh -c "'${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${_pkg}/prefix' >/dev/null")
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP pcaprm_installed)
add_test(NAME package_find_package
         COMMAND sh -c "${_consumer} -B '${_pkg}/fp' -DCMAKE_DISABLE_FIND_PACKAGE_fcl=ON -DCMAKE_DISABLE_FIND_PACKAGE_ompl=ON >/dev/null && '${CMAKE_COMMAND}' --build '${_pkg}/fp' && '${_pkg}/fp/consumer'")
set_tests_properties(package_find_package PROPERTIES FIXTURES_REQUIRED pcaprm_installed)
add_test(NAME package_component_missing
         COMMAND sh -c "${_consumer} -B '${_pkg}/missing' -DCOMPONENTS=fcl -DCMAKE_DISABLE_FIND_PACKAGE_fcl=ON 2>&1; echo exit=$?")
set_tests_properties(package_component_missing PROPERTIES FIXTURES_REQUIRED pcaprm_installed
  PASS_REGULAR_EXPRESSION "Component fcl: FCL 0.7 not found.*exit=1")
if(PCAPRM_WITH_FCL AND TARGET pcaprm_ompl)
  add_test(NAME package_components
           COMMAND sh -c "${_consumer} -B '${_pkg}/comp' -DCOMPONENTS=fcl,ompl >/dev/null && '${CMAKE_COMMAND}' --build '${_pkg}/comp' && '${_pkg}/comp/consumer_fcl' && '${_pkg}/comp/consumer_ompl'")
  set_tests_properties(package_components PROPERTIES FIXTURES_REQUIRED pcaprm_installed)
endif()
if(TARGET pcaprm_urdf) # the urdf component: found and used; its message when urdfdom is missing
  add_test(NAME package_component_urdf
           COMMAND sh -c "${_consumer} -B '${_pkg}/urdf' -DCOMPONENTS=urdf >/dev/null && '${CMAKE_COMMAND}' --build '${_pkg}/urdf' && '${_pkg}/urdf/consumer_urdf'")
  set_tests_properties(package_component_urdf PROPERTIES FIXTURES_REQUIRED pcaprm_installed)
  add_test(NAME package_component_urdf_missing
           COMMAND sh -c "${_consumer} -B '${_pkg}/urdf_missing' -DCOMPONENTS=urdf -DCMAKE_DISABLE_FIND_PACKAGE_urdfdom=ON 2>&1; echo exit=$?")
  set_tests_properties(package_component_urdf_missing PROPERTIES FIXTURES_REQUIRED pcaprm_installed
    PASS_REGULAR_EXPRESSION "Component urdf: urdfdom not found.*exit=1")
endif()
if(TARGET pcaprm_apps) # configure only: the application layer finds what its headers include
  add_test(NAME package_component_apps
           COMMAND sh -c "${_consumer} -B '${_pkg}/apps' -DCOMPONENTS=apps")
  set_tests_properties(package_component_apps PROPERTIES FIXTURES_REQUIRED pcaprm_installed
    PASS_REGULAR_EXPRESSION "pcaprm::apps with fcl, urdf, nlohmann-json and CLI11")
  add_test(NAME package_component_apps_missing
           COMMAND sh -c "${_consumer} -B '${_pkg}/apps_missing' -DCOMPONENTS=apps -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON 2>&1; echo exit=$?")
  set_tests_properties(package_component_apps_missing PROPERTIES FIXTURES_REQUIRED pcaprm_installed
    PASS_REGULAR_EXPRESSION "Component apps: nlohmann-json 3 not found.*exit=1")
endif()
add_test(NAME package_add_subdirectory
         COMMAND sh -c "'${CMAKE_COMMAND}' -S '${CMAKE_CURRENT_SOURCE_DIR}/package' -B '${_pkg}/sub' -DPCAPRM_SOURCE_DIR='${PROJECT_SOURCE_DIR}' -DCMAKE_BUILD_TYPE=Release >/dev/null && '${CMAKE_COMMAND}' --build '${_pkg}/sub' --target consumer && '${_pkg}/sub/consumer'")

# Layering, by folder: no header includes one of a folder above its own (the folder order is in
# tests/cmake/check_layering.py: settings, the core, geometry, robots, urdf, collision, tasks,
# scenarios, ompl, apps); the self-test checks that an upward include and an unknown folder are
# refused.
add_test(NAME layering_folder_order
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layering.py ${PROJECT_SOURCE_DIR}/include/pcaprm)
set_tests_properties(layering_folder_order PROPERTIES PASS_REGULAR_EXPRESSION "layering-ok")
add_test(NAME layering_folder_order_self_test
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layering.py --self-test)
set_tests_properties(layering_folder_order_self_test PROPERTIES PASS_REGULAR_EXPRESSION "self-test ok")

# Layering, by library: pcaprm::core's umbrella header, the settings machinery, the geometry
# (shapes, meshes, the analytic narrow phase, the covering spheres), the robots and the hand-arm
# regions include no FCL and no OMPL header (the checkers and the planning setup are in
# pcaprm::fcl's collision/ and apps/).
set(_deps_cmd "")
file(GLOB _geometry_headers RELATIVE ${PROJECT_SOURCE_DIR}/include/pcaprm ${PROJECT_SOURCE_DIR}/include/pcaprm/geometry/*.hpp)
foreach(h pcaprm.hpp settings/registry.hpp planner/settings.hpp ${_geometry_headers} robots/robot.hpp robots/tx90_sah/regions.hpp robots/tx90_sah/model.hpp robots/tx90_sah/geometry.hpp tasks/task.hpp collision/sphere_batch.hpp robots/frame_lanes.hpp)
  string(APPEND _deps_cmd "'${CMAKE_CXX_COMPILER}' -std=c++20 -M -I'${PROJECT_SOURCE_DIR}/include' -isystem '${_eigen_inc}' -x c++ '${PROJECT_SOURCE_DIR}/include/pcaprm/${h}' && ")
endforeach()
add_test(NAME layering_core_needs_no_fcl_or_ompl
         COMMAND sh -c "{ ${_deps_cmd} true; } > deps.txt && if grep -qE '/(fcl|ompl[^/]*)/' deps.txt; then grep -oE '[^ ]*/(fcl|ompl[^/]*)/[^ ]*' deps.txt | head -3; echo layering-broken; else echo layering-ok; fi")
set_tests_properties(layering_core_needs_no_fcl_or_ompl PROPERTIES PASS_REGULAR_EXPRESSION "layering-ok")
# pcaprm::urdf includes no FCL and no OMPL header either (a robot's checker is pcaprm::fcl's); the
# urdfdom and tinyxml2 headers must be among its dependencies, so the check is not vacuous.
if(TARGET pcaprm_urdf)
  set(_urdf_deps_cmd "")
  foreach(h urdf/urdf_robot.hpp urdf/srdf.hpp urdf/tip_ik.hpp)
    string(APPEND _urdf_deps_cmd "'${CMAKE_CXX_COMPILER}' -std=c++20 -M -I'${PROJECT_SOURCE_DIR}/include' -isystem '${_eigen_inc}' -x c++ '${PROJECT_SOURCE_DIR}/include/pcaprm/${h}' && ")
  endforeach()
  add_test(NAME layering_urdf_needs_no_fcl_or_ompl
           COMMAND sh -c "{ ${_urdf_deps_cmd} true; } > urdf_deps.txt && grep -q urdf_parser.h urdf_deps.txt && grep -q tinyxml2.h urdf_deps.txt && if grep -qE '/(fcl|ompl[^/]*)/' urdf_deps.txt; then grep -oE '[^ ]*/(fcl|ompl[^/]*)/[^ ]*' urdf_deps.txt | head -3; echo layering-broken; else echo layering-ok; fi")
  set_tests_properties(layering_urdf_needs_no_fcl_or_ompl PROPERTIES PASS_REGULAR_EXPRESSION "layering-ok")
endif()

# Reading a scene file pulls in no planner, no Boost.Graph and no collision library: the scene and
# task file readers (apps/scene_file.hpp, apps/task_files.hpp) need nlohmann-json and the core's
# data types only. nlohmann's header must be among the dependencies, so the check is not vacuous.
set(_scene_deps_cmd "")
foreach(h apps/scene_file.hpp apps/task_files.hpp)
  string(APPEND _scene_deps_cmd "'${CMAKE_CXX_COMPILER}' -std=c++20 -M -I'${PROJECT_SOURCE_DIR}/include' -isystem '${_eigen_inc}' -x c++ '${PROJECT_SOURCE_DIR}/include/pcaprm/${h}' && ")
endforeach()
add_test(NAME layering_scene_files_need_no_planner_or_fcl
         COMMAND sh -c "{ ${_scene_deps_cmd} true; } > scene_deps.txt && grep -q nlohmann/json.hpp scene_deps.txt && if grep -qE '/(fcl|ompl[^/]*)/|boost/graph|planner/region_prm.hpp|roadmap/roadmap.hpp' scene_deps.txt; then grep -oE '[^ ]*(/fcl/|boost/graph|region_prm|roadmap/roadmap.hpp)[^ ]*' scene_deps.txt | head -3; echo layering-broken; else echo layering-ok; fi")
set_tests_properties(layering_scene_files_need_no_planner_or_fcl PROPERTIES PASS_REGULAR_EXPRESSION "layering-ok")

# No pcaprm namespace hides another: with every pcaprm namespace opened, `ompl::`, urdfdom's
# `urdf::` and pcaprm's `detail::` still resolve (tests/compile_ok/namespaces.cpp). With the
# planner instances declared extern (PCAPRM_SEPARATE_COMPILATION) the names are the same and the
# check takes 33 s instead of 88 s.
if(TARGET pcaprm::ompl AND TARGET pcaprm::urdf AND PCAPRM_WITH_FCL)
  add_test(NAME namespaces_hide_nothing
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
                   -isystem ${_eigen_inc} -isystem ${OMPL_INCLUDE_DIRS} -DPCAPRM_DATA_DIR="x"
                   -DPCAPRM_SEPARATE_COMPILATION
                   ${CMAKE_CURRENT_SOURCE_DIR}/compile_ok/namespaces.cpp)
endif()

# The longest tests here (30-90 s each on 2 cores: a compile, the package builds, the
# statistical narrow-passage tests) start first (once their fixtures are done), so `ctest -j2` on
# a fresh build (no cost data yet) does not end with one of them running alone.
foreach(_long namespaces_hide_nothing package_components package_component_urdf
        test_narrow_passage)
  if(TEST ${_long})
    set_tests_properties(${_long} PROPERTIES COST 1000)
  endif()
endforeach()
