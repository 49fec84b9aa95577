# CTest: planning a shipped task file gives the built-in task's run (same JSON line but the time).
# cmake -DDEMO=<tx90_sah_grasp> -DSCENE=<data/tasks/t-object.json> -DTASK=t-object -P scene_same_run.cmake
function(last_line out)
  execute_process(COMMAND ${DEMO} ${ARGN} --seed 3 RESULT_VARIABLE rc OUTPUT_VARIABLE text
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tx90_sah_grasp ${ARGN} failed (${rc}): ${err}")
  endif()
  string(STRIP "${text}" text)
  string(REGEX REPLACE ".*\n" "" line "${text}")
  string(REGEX REPLACE "\"time_s\":[^,}]*" "" line "${line}")
  set(${out} "${line}" PARENT_SCOPE)
endfunction()
last_line(a --task ${TASK})
last_line(b --scene ${SCENE})
if(NOT a STREQUAL b)
  message(FATAL_ERROR "--task ${TASK} and --scene ${SCENE} differ:\n  ${a}\n  ${b}")
endif()
message(STATUS "same run: ${a}")
