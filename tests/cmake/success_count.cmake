# cmake -DPROGRAM=... -DARGS="a;b" -DSEEDS=20 -DMIN=19 -P success_count.cmake
# Runs PROGRAM ARGS --seed S for S = 1..SEEDS and counts the runs whose JSON line says
# "verified":true; fails below MIN. Prints the count (the test's output).
set(solved 0)
foreach(seed RANGE 1 ${SEEDS})
  execute_process(COMMAND ${PROGRAM} ${ARGS} --seed ${seed} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(rc GREATER 1)
    message(FATAL_ERROR "${PROGRAM} ${ARGS} --seed ${seed}: exit ${rc}: ${err}")
  endif()
  if(out MATCHES "\"verified\":true")
    math(EXPR solved "${solved} + 1")
  endif()
endforeach()
message("solved and verified ${solved}/${SEEDS}")
if(solved LESS MIN)
  message(FATAL_ERROR "solved ${solved}/${SEEDS}, below ${MIN}")
endif()
