# CTest (tests/cmake/mbm_tests.cmake): the MotionBenchMaker converter on a robot that is not the
# Panda. tests/data/urdf/renamed_panda is the Panda renamed (links and joints panda_* -> arm_*,
# robot renamed_panda, groups arm/gripper/arm_gripper), re-rooted (a new root link arm_base above
# arm_link0, identity origin) and with prismatic fingers. This script
#   1. writes a renamed copy of one Panda problem (<class>_panda/scene+requestNNNN.yaml ->
#      WORK/problems/<class>_arm/): joint, link and group names, robot_model_name, and every
#      collision object given the header frame_id arm_base (the renamed robot's root link);
#   2. converts the original for the Panda (--robot-dir) and the copy for the renamed robot
#      (--urdf, --srdf);
#   3. checks the renamed scene file: the group arm, the start's finger joints held at their
#      values ("fixed"), and every other line the Panda's file with arm_joint -> panda_joint;
#   4. plans both with PLAN (pcaprm_plan) --seed 1 and checks that they plan the same run: exit
#      0, solved and verified, the same JSON line but the robot's name and the time, the same
#      robot summary line (joints, collision bodies, self pairs) and the same path file (every
#      waypoint and tip pose, to the bit) but the names.
#   cmake -DTOOL=mbm_to_scene.py -DPLAN=pcaprm_plan -DPROBLEM=<class>_panda -DNUMBER=0001
#         -DROBOT=data/robots/panda -DURDF=renamed_panda.urdf -DSRDF=renamed_panda.srdf
#         -DWORK=<fresh folder> -P mbm_renamed_robot.cmake
cmake_minimum_required(VERSION 3.16)
file(REMOVE_RECURSE "${WORK}")
get_filename_component(folder "${PROBLEM}" NAME)
string(REGEX REPLACE "_panda$" "" cls "${folder}")
set(copy "${WORK}/problems/${cls}_arm")
file(MAKE_DIRECTORY "${copy}" "${WORK}/out-panda" "${WORK}/out-renamed")

# 1. The renamed copy.
function(rename what)
  file(READ "${PROBLEM}/${what}${NUMBER}.yaml" text)
  string(REPLACE "group_name: panda_arm" "group_name: arm" text "${text}")
  string(REPLACE "robot_model_name: panda" "robot_model_name: renamed_panda" text "${text}")
  string(REPLACE "panda_" "arm_" text "${text}")
  if(what STREQUAL "scene")
    # The collision objects are the items of world.collision_objects, at 4 spaces.
    string(REGEX REPLACE "\n    - (id|primitives|primitive_poses):"
                         "\n    - header: {frame_id: arm_base}\n      \\1:" text "${text}")
    string(FIND "${text}" "frame_id: arm_base" at)
    if(at LESS 0)
      message(FATAL_ERROR "no collision object got a frame_id in ${PROBLEM}/${what}${NUMBER}.yaml")
    endif()
  endif()
  if(what STREQUAL "scene" AND NOT text MATCHES "\nrobot_model_name: renamed_panda\n" OR
     what STREQUAL "request" AND NOT text MATCHES "(^|\n)group_name: arm(\n|$)")
    message(FATAL_ERROR "renaming ${PROBLEM}/${what}${NUMBER}.yaml failed")
  endif()
  string(REPLACE "renamed_panda" "" rest "${text}")
  if(rest MATCHES "panda")
    message(FATAL_ERROR "${what}${NUMBER}.yaml: a name was not renamed")
  endif()
  file(WRITE "${copy}/${what}${NUMBER}.yaml" "${text}")
endfunction()
rename(scene)
rename(request)

# 2. Both conversions.
function(convert out)
  execute_process(COMMAND python3 "${TOOL}" ${ARGN} --out "${out}"
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT err STREQUAL "1 scene files written to ${out}\n")
    message(FATAL_ERROR "mbm_to_scene.py ${ARGN} failed (${rc}): ${err}")
  endif()
endfunction()
convert("${WORK}/out-panda" "${PROBLEM}/scene${NUMBER}.yaml" "${PROBLEM}/request${NUMBER}.yaml"
        --robot-dir "${ROBOT}")
convert("${WORK}/out-renamed" "${copy}" --urdf "${URDF}" --srdf "${SRDF}")

# 3. The renamed scene file.
set(panda_scene "${WORK}/out-panda/${cls}-${NUMBER}.json")
set(renamed_scene "${WORK}/out-renamed/${cls}-${NUMBER}.json")
file(STRINGS "${panda_scene}" a)
file(STRINGS "${renamed_scene}" b)
list(GET b 3 robot_line)
set(want "\"group\":\"arm\",\"fixed\":{\"arm_finger_joint1\":0.065,\"arm_finger_joint2\":0.065}},$")
if(NOT robot_line MATCHES "^ \"robot\": {\"urdf\":\"[^\"]*\\.urdf\",\"srdf\":\"[^\"]*\\.srdf\",${want}")
  message(FATAL_ERROR "${renamed_scene}: the robot line is not the renamed robot's:\n${robot_line}")
endif()
list(REMOVE_AT a 3)
list(REMOVE_AT b 3)
string(REPLACE "arm_joint" "panda_joint" b "${b}")
if(NOT a STREQUAL b)
  message(FATAL_ERROR "${renamed_scene} and ${panda_scene} differ in more than the robot and the "
                      "joint names")
endif()

# 4. The same run.
function(plan out scene path)
  execute_process(COMMAND "${PLAN}" --scene "${scene}" --seed 1 --set max_samples=20000
                          --out "${path}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pcaprm_plan --scene ${scene} failed (${rc}): ${err}")
  endif()
  string(STRIP "${text}" text)
  string(REGEX MATCH "^[^\n]*" first "${text}")
  string(REGEX REPLACE ".*\n" "" line "${text}")
  string(REGEX REPLACE "\"time_s\":[^,}]*" "" line "${line}")
  if(NOT line MATCHES "\"solved\":true.*\"verified\":true")
    message(FATAL_ERROR "${scene}: not solved and verified: ${line}")
  endif()
  set(${out} "${line}" PARENT_SCOPE)
  set(${out}_first "${first}" PARENT_SCOPE)
endfunction()
plan(pa "${panda_scene}" "${WORK}/panda-path.json")
plan(pb "${renamed_scene}" "${WORK}/renamed-path.json")
string(REPLACE "\"robot\":\"renamed_panda\"" "\"robot\":\"panda\"" pb_named "${pb}")
if(pb_named STREQUAL pb)
  message(FATAL_ERROR "the renamed robot's line does not name it:\n  ${pb}")
endif()
if(NOT pa STREQUAL pb_named)
  message(FATAL_ERROR "the Panda and the renamed robot plan differently:\n  ${pa}\n  ${pb}")
endif()
string(REPLACE "robot renamed_panda:" "robot panda:" fb "${pb_first}")
string(REPLACE "arm_" "panda_" fb "${fb}")
if(NOT pa_first MATCHES "^robot panda: 7 joints, " OR NOT pa_first STREQUAL fb)
  message(FATAL_ERROR "the robots differ:\n  ${pa_first}\n  ${pb_first}")
endif()
file(READ "${WORK}/panda-path.json" path_a)
file(READ "${WORK}/renamed-path.json" path_b)
string(REPLACE "\"robot\": \"renamed_panda\"" "\"robot\": \"panda\"" path_b "${path_b}")
string(REPLACE "arm_" "panda_" path_b "${path_b}")
if(NOT path_a STREQUAL path_b)
  message(FATAL_ERROR "the path files differ in more than the names: ${WORK}/panda-path.json "
                      "${WORK}/renamed-path.json")
endif()
message(STATUS "same run: ${pa}")
