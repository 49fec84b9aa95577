add_executable(point_robot_slot point_robot_slot.cpp)
target_link_libraries(point_robot_slot PRIVATE pcaprm::core pcaprm_warnings)
add_executable(custom_sampler custom_sampler.cpp)
target_link_libraries(custom_sampler PRIVATE pcaprm::core pcaprm_warnings)
if(TARGET pcaprm::apps AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tx90_sah_grasp.cpp)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(tx90_sah_grasp tx90_sah_grasp.cpp)
  target_link_libraries(tx90_sah_grasp PRIVATE pcaprm::apps pcaprm_warnings)
endif()
if(TARGET pcaprm::ompl AND PCAPRM_WITH_FCL)
  add_executable(ompl_pca_sampler ompl_pca_sampler.cpp)
  target_link_libraries(ompl_pca_sampler PRIVATE pcaprm::ompl pcaprm::pcaprm pcaprm_warnings)
endif()
if(PCAPRM_BUILD_TESTS AND TARGET ompl_pca_sampler)
  # Runs, prints the side-by-side table (a smoke test; test_ompl asserts the success gain).
  add_test(NAME example_ompl_pca_sampler COMMAND ompl_pca_sampler --runs 1 --time 0.2)
  set_tests_properties(example_ompl_pca_sampler PROPERTIES
    PASS_REGULAR_EXPRESSION "t-object 11-D +RRTConnect +pcaprm.*t-object 11-D +RegionPRM")
endif()
if(PCAPRM_BUILD_TESTS)
  # The composed strategy plans the user's own problem (fixed seeds, deterministic).
  add_test(NAME example_custom_sampler COMMAND custom_sampler --runs 20)
  set_tests_properties(example_custom_sampler PROPERTIES
    PASS_REGULAR_EXPRESSION "mixture 70% pca \\+ 30% user +solved (19|20)/20")
endif()
if(TARGET pcaprm::apps)
  # Any URDF robot's scene file (the Panda's in data/examples).
  add_executable(pcaprm_plan pcaprm_plan.cpp)
  target_link_libraries(pcaprm_plan PRIVATE pcaprm::apps pcaprm_warnings)
  # The narrowness knob (issue 29): a scene's goal brought to a given clearance.
  add_executable(pcaprm_narrow pcaprm_narrow.cpp)
  target_link_libraries(pcaprm_narrow PRIVATE pcaprm::apps pcaprm_warnings)
endif()
