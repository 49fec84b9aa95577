# CTest: planning a shipped task file gives the built-in task's run (same JSON line but the time).
# cmake -DDEMO=<tx90_sah_grasp> -DSCENE=<data/tasks/t-object.json> -DTASK=t-object -P scene_same_run.cmake
include(${CMAKE_CURRENT_LIST_DIR}/demo_line.cmake)
demo_line(a --task ${TASK} --seed 3)
demo_line(b --scene ${SCENE} --seed 3)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "--task ${TASK} and --scene ${SCENE} differ:\n  ${a}\n  ${b}")
endif()
message(STATUS "same run: ${a}")
