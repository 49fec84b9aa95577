# demo_line(OUT args...): runs ${DEMO} with args, fails on a non-zero exit, and sets OUT to the
# program's last output line (its JSON summary) without the time_s field.
function(demo_line out)
  execute_process(COMMAND ${DEMO} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE text
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tx90_sah_grasp ${ARGN} failed (${rc}): ${err}")
  endif()
  string(STRIP "${text}" text)
  string(REGEX REPLACE ".*\n" "" line "${text}")
  string(REGEX REPLACE "\"time_s\":[^,}]*" "" line "${line}")
  set(${out} "${line}" PARENT_SCOPE)
endfunction()
