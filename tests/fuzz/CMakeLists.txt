# libFuzzer targets (built only with -DPCAPRM_FUZZ=ON, which builds nothing else of the project):
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DPCAPRM_FUZZ=ON -DPCAPRM_WITH_FCL=OFF
#   cmake --build build-fuzz -j2
#   build-fuzz/tests/fuzz/fuzz_planner -max_total_time=60 <a writable copy of corpus/fuzz_planner>
# .ci/fuzz does all of that for the eight targets. Seeds: corpus/<target>/ (make_corpus.py).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PCAPRM_FUZZ needs clang with libFuzzer (e.g. -DCMAKE_CXX_COMPILER=clang++-14); "
                      "the compiler is ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}")
endif()

set(PCAPRM_FUZZ_SANITIZERS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
set(PCAPRM_FUZZ_TARGETS fuzz_pca fuzz_neighbors fuzz_regions fuzz_planner)

foreach(t IN LISTS PCAPRM_FUZZ_TARGETS)
  add_executable(${t} ${t}.cpp fuzz_input.hpp)
  target_link_libraries(${t} PRIVATE pcaprm::core)
  # -O1 -g after the build type's flags (the last -O wins); -UNDEBUG keeps Eigen's assertions
  # (and the library's) on whatever CMAKE_BUILD_TYPE says.
  target_compile_options(${t} PRIVATE ${PCAPRM_FUZZ_SANITIZERS} -O1 -g -fno-omit-frame-pointer
                                      -UNDEBUG -Wall -Wextra)
  target_link_options(${t} PRIVATE ${PCAPRM_FUZZ_SANITIZERS})
endforeach()

# The analytic narrow phase against FCL (the one target that needs FCL; its headers only, no
# pcaprm::fcl, which needs the robots).
find_package(fcl 0.7 REQUIRED)
add_executable(fuzz_narrow_phase fuzz_narrow_phase.cpp fuzz_input.hpp)
target_link_libraries(fuzz_narrow_phase PRIVATE pcaprm::core fcl)
target_compile_options(fuzz_narrow_phase PRIVATE ${PCAPRM_FUZZ_SANITIZERS} -O1 -g
                                                 -fno-omit-frame-pointer -UNDEBUG -Wall -Wextra)
target_link_options(fuzz_narrow_phase PRIVATE ${PCAPRM_FUZZ_SANITIZERS})
list(APPEND PCAPRM_FUZZ_TARGETS fuzz_narrow_phase)

# The readers of the files a user gives (issue 28): meshes (OBJ, STL), URDF + SRDF (urdfdom,
# tinyxml2), scene files (nlohmann-json). Seeds: small shipped files (corpus/<target>/).
function(pcaprm_fuzz_reader t)
  add_executable(${t} ${t}.cpp fuzz_input.hpp)
  target_link_libraries(${t} PRIVATE ${ARGN})
  target_compile_options(${t} PRIVATE ${PCAPRM_FUZZ_SANITIZERS} -O1 -g -fno-omit-frame-pointer
                                      -UNDEBUG -Wall -Wextra)
  target_link_options(${t} PRIVATE ${PCAPRM_FUZZ_SANITIZERS})
endfunction()
find_package(nlohmann_json 3 REQUIRED)
pcaprm_fuzz_reader(fuzz_mesh pcaprm::core)
pcaprm_fuzz_reader(fuzz_scene pcaprm::core nlohmann_json::nlohmann_json)
list(APPEND PCAPRM_FUZZ_TARGETS fuzz_mesh fuzz_scene)
if(TARGET pcaprm::urdf)
  pcaprm_fuzz_reader(fuzz_urdf pcaprm::urdf)
  list(APPEND PCAPRM_FUZZ_TARGETS fuzz_urdf)
endif()

add_custom_target(fuzz DEPENDS ${PCAPRM_FUZZ_TARGETS})
