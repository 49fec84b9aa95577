# URDF robots through pcaprm_plan: the planar arm of examples/custom_sampler as a URDF, the shipped
# Panda in two MotionBenchMaker scenes, and the bad scene files of a URDF robot (docs/errors.md).
# Included from the top-level CMakeLists.txt after cli_tests.cmake (pcaprm_cli_error).
if(NOT TARGET pcaprm_plan)
  return()
endif()
set(_plan $<TARGET_FILE:pcaprm_plan>)
set(_src ${PROJECT_SOURCE_DIR})

# The custom_sampler example's problem as a URDF robot, regions in joint space: the example's
# PCA strategy solves 20/20 (CTest example_custom_sampler asserts 19-20/20 of its mixture); the
# URDF robot must too (its links are 0.02 m boxes, not segments: the slot is tighter).
add_test(NAME urdf_planar_arm_matches_custom_sampler
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${_plan}
                 "-DARGS=--scene;${_src}/tests/data/scenes/planar-arm-slot.json;--regions;joint"
                 -DSEEDS=20 -DMIN=19 -P ${_src}/tests/cmake/success_count.cmake)
# The goal as a tip pose, solved by the numeric IK, then planned.
add_test(NAME urdf_planar_arm_tip_goal_plans
         COMMAND pcaprm_plan --scene ${_src}/tests/data/scenes/planar-arm-tip-goal.json --seed 1)
set_tests_properties(urdf_planar_arm_tip_goal_plans PROPERTIES
  PASS_REGULAR_EXPRESSION "\"solved\":true.*\"verified\":true")
# Regions on the tip position (the IK lift) plan the same problem.
add_test(NAME urdf_planar_arm_tip_regions_plan
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${_plan}
                 "-DARGS=--scene;${_src}/tests/data/scenes/planar-arm-slot.json;--regions;tip"
                 -DSEEDS=3 -DMIN=2 -P ${_src}/tests/cmake/success_count.cmake)

# MoveIt's conventions: a start joint value 6.7e-5 rad above its limit (within
# robots::joint_limit_tolerance, 1e-4) is clamped onto the limit, said in one warning line, and
# the problem is planned.
add_test(NAME urdf_joint_near_limit_clamped
         COMMAND pcaprm_plan --scene ${_src}/tests/data/scenes/planar-arm-near-limit.json --seed 1)
set_tests_properties(urdf_joint_near_limit_clamped PROPERTIES
  PASS_REGULAR_EXPRESSION "pcaprm: warning: [^ ]*planar-arm-near-limit.json: /query/init/positions/0: 3.14165 is outside the limits of joint1 \\[-3.14159, 3.14159\\] by at most 0.0001: clamped onto 3.14159.*\"solved\":true")

# The scene's allowed collisions (MoveIt's allowed collision matrix): the start above touches
# hanging-block; allowed against every link, the problem plans.
add_test(NAME urdf_allowed_collisions_plan
         COMMAND pcaprm_plan --scene ${_src}/tests/data/scenes/planar-arm-allowed.json --seed 1)
set_tests_properties(urdf_allowed_collisions_plan PROPERTIES
  PASS_REGULAR_EXPRESSION "the scene allows 0 link pairs, 3 link-obstacle pairs.*\"solved\":true.*\"verified\":true")

# Paths are shortcut by default (apps::default_smooth_tries), and the path file records both
# lengths; --smooth 0 returns the planner's path.
add_test(NAME urdf_path_shortcut_by_default
         COMMAND sh -c "\"$0\" --scene '${_src}/data/examples/panda-bookshelf.json' --seed 1 --out '${CMAKE_BINARY_DIR}/shortcut-default-path.json' | tail -1 > '${CMAKE_BINARY_DIR}/shortcut-default.log' && \"$0\" --scene '${_src}/data/examples/panda-bookshelf.json' --seed 1 --smooth 0 | tail -1 >> '${CMAKE_BINARY_DIR}/shortcut-default.log' && python3 '${_src}/tests/cmake/check_shortcut_default.py' '${CMAKE_BINARY_DIR}/shortcut-default.log' '${CMAKE_BINARY_DIR}/shortcut-default-path.json'"
                 ${_plan})
set_tests_properties(urdf_path_shortcut_by_default PROPERTIES PASS_REGULAR_EXPRESSION "shortcut-ok")

# The Panda (data/robots/panda) in two MotionBenchMaker problems: planned, verified, written.
# The viewer files go to viewer-data/ for the browser test (viewer_browser, cli_tests.cmake).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/viewer-data)
foreach(scene panda-table-pick panda-bookshelf)
  set(_out ${CMAKE_BINARY_DIR}/viewer-data/${scene})
  add_test(NAME urdf_${scene}_plans
           COMMAND sh -c "rm -f '${_out}-path.json' '${_out}-view.json' && \"$0\" --scene '${_src}/data/examples/${scene}.json' --seed 1 --smooth 50 --out '${_out}-path.json' --viewer-out '${_out}-view.json' && test -s '${_out}-path.json' && test -s '${_out}-view.json' && echo files-written"
                   ${_plan})
  set_tests_properties(urdf_${scene}_plans PROPERTIES
    PASS_REGULAR_EXPRESSION "\"robot\":\"panda\".*\"solved\":true.*\"verified\":true.*files-written"
    FIXTURES_SETUP viewer_file_${scene})
endforeach()

# Bad scene files of a URDF robot: one line naming the file and the field, exit 2, nothing written.
set(_bad ${_src}/tests/data/bad_scenes)
foreach(case
    "urdf_missing|urdf_missing.json: /robot: [^ ]*no_such_robot.urdf: URDF file missing or not a file"
    "urdf_malformed|urdf_malformed.json: /robot: [^ ]*malformed.urdf:3: malformed XML"
    "urdf_group_without_srdf|/robot/group: a group needs an SRDF file"
    "urdf_group_unknown|/robot: [^ ]*planar_arm.srdf: no <group name=\"legs\">"
    "urdf_group_and_joints|/robot: give a group or a joint list, not both"
    "urdf_tip_unknown_link|/robot: [^ ]*planar_arm.urdf: tip: unknown link 'hand'"
    "urdf_joint_unknown|/query/init/joints/joint9: unknown joint 'joint9'"
    "urdf_joint_missing|/query/init/joints: missing joint 'joint3'"
    "urdf_joint_out_of_limits|/query/goal/joints/joint2: 4 is outside the limits of joint2 \\[-3.14159, 3.14159\\]"
    "urdf_joint_beyond_tolerance|/query/init/positions/0: 3.1418 is outside the limits of joint1 \\[-3.14159, 3.14159\\]"
    "urdf_positions_count|/query/init/positions: expected an array of 3 joint values \\(joint1 ... joint3\\), got 2"
    "urdf_query_form_unknown|/query/goal/pose: unknown form 'pose'"
    "urdf_tip_unreachable|/query/goal/tip: no IK solution for the tip 'link3' within the joint limits"
    "urdf_start_in_collision|/query/init: in collision: robot body 'link[23]' with obstacle 'hanging-block'"
    "urdf_allowed_unknown_body|/robot/allowed_collisions/0/1: 'no-such-block' is neither a link of the robot 'planar_arm' nor an obstacle of the scene")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 regex)
  pcaprm_cli_error(${name} pcaprm_plan "${regex}" --scene ${_bad}/${name}.json
                   --out ${CMAKE_BINARY_DIR}/${name}-never-written.json)
  set_tests_properties(cli_${name} PROPERTIES FAIL_REGULAR_EXPRESSION "status:|path written")
endforeach()
# One program for every robot (apps/program.hpp over apps/packages.hpp): pcaprm_plan plans a
# TX90 + SAH task and tx90_sah_grasp a URDF robot's scene, each the other's run exactly.
if(TARGET tx90_sah_grasp)
  add_test(NAME program_plans_tx90_scene_like_the_demo
           COMMAND ${CMAKE_COMMAND} -DDEMO=${_plan} -DOTHER=$<TARGET_FILE:tx90_sah_grasp>
                   "-DARGS=--scene;${_src}/data/tasks/t-object.json;--seed;2"
                   -P ${_src}/tests/cmake/same_program_run.cmake)
  add_test(NAME demo_plans_urdf_scene_like_pcaprm_plan
           COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:tx90_sah_grasp> -DOTHER=${_plan}
                   "-DARGS=--scene;${_src}/data/examples/panda-bookshelf.json;--seed;1"
                   -P ${_src}/tests/cmake/same_program_run.cmake)
endif()
# What one robot package takes and another refuses, by name (docs/errors.md r14, r15).
pcaprm_cli_error(plan_urdf_tx90_profile pcaprm_plan "--profile: 'paper' is not a profile of a URDF robot \\(defaults"
                 --scene ${_src}/data/examples/panda-bookshelf.json --profile paper)
pcaprm_cli_error(plan_urdf_self_collision pcaprm_plan "--self-collision: a TX90 \\+ SAH flag; a URDF robot checks every self pair"
                 --scene ${_src}/data/examples/panda-bookshelf.json --self-collision none)
pcaprm_cli_error(demo_tx90_unknown_profile tx90_sah_grasp "--profile: 'defaults' is not a profile of the TX90 \\+ SAH \\(strict, paper, kautham-2013\\)"
                 --task t-object --profile defaults)

# Robot #3 (docs/robots.md, "A third robot"): one more package in the program's list, a sphere
# in a box (tests/robot3/sphere_package.hpp), plans its own scene files, and the program plans
# the shipped robots' exactly as pcaprm_plan does.
if(TARGET plan_with_sphere)
  set(_s3 $<TARGET_FILE:plan_with_sphere>)
  set(_r3 ${_src}/tests/data/scenes/robot3)
  add_test(NAME robot3_sphere_plans
           COMMAND ${_s3} --scene ${_r3}/sphere-hole.json --seed 1)
  set_tests_properties(robot3_sphere_plans PROPERTIES
    PASS_REGULAR_EXPRESSION "sphere of radius 0.050000 m.*\"robot\":\"sphere\".*\"solved\":true.*\"verified\":true")
  add_test(NAME robot3_program_plans_urdf_like_pcaprm_plan
           COMMAND ${CMAKE_COMMAND} -DDEMO=${_s3} -DOTHER=${_plan}
                   "-DARGS=--scene;${_src}/data/examples/panda-table-pick.json;--seed;1"
                   -P ${_src}/tests/cmake/same_program_run.cmake)
  if(TARGET tx90_sah_grasp)
    add_test(NAME robot3_program_plans_tx90_like_the_demo
             COMMAND ${CMAKE_COMMAND} -DDEMO=${_s3} -DOTHER=$<TARGET_FILE:tx90_sah_grasp>
                     "-DARGS=--task;t-object;--seed;1"
                     -P ${_src}/tests/cmake/same_program_run.cmake)
  endif()
  # Bad input of the third package, by its loader (exit 2, nothing written), and what it lacks.
  pcaprm_cli_error(robot3_bad_radius plan_with_sphere "bad-radius.json: /robot/radius: must be a finite number > 0"
                   --scene ${_r3}/bad-radius.json --out ${CMAKE_BINARY_DIR}/robot3-never-written.json)
  pcaprm_cli_error(robot3_init_in_wall plan_with_sphere "init-in-wall.json: /query/init: in collision: robot 'sphere' with obstacle 'wall-low'"
                   --scene ${_r3}/init-in-wall.json)
  pcaprm_cli_error(robot3_no_view_file plan_with_sphere "--viewer-out: the robot package sphere has no view file"
                   --scene ${_r3}/sphere-hole.json --viewer-out ${CMAKE_BINARY_DIR}/robot3-never-written-view.json)
endif()
# A program without the package refuses the model by name.
pcaprm_cli_error(plan_unknown_robot_model pcaprm_plan "sphere-hole.json: /robot/model: unknown robot \\(tx90-sah, or give \"urdf\": a URDF file\\)"
                 --scene ${_src}/tests/data/scenes/robot3/sphere-hole.json)

# The side-by-side check of two benchmark runs (benchmarks/compare_records.py, docs/benchmarks.md
# "One stack") finds a changed field and a missing run, and ignores times.
add_test(NAME compare_records_self_test
         COMMAND python3 ${_src}/tests/cmake/check_compare_records.py
                 ${_src}/benchmarks/compare_records.py ${CMAKE_BINARY_DIR}/compare-records)
set_tests_properties(compare_records_self_test PROPERTIES PASS_REGULAR_EXPRESSION "compare-records-ok")
