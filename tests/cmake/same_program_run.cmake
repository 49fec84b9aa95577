# CTest: one program for every robot package (apps/program.hpp): two programs plan the same
# arguments to the same JSON line but the time.
# cmake -DDEMO=<program A> -DOTHER=<program B> "-DARGS=--scene;FILE;--seed;1" -P same_program_run.cmake
include(${CMAKE_CURRENT_LIST_DIR}/demo_line.cmake)
demo_line(a ${ARGS})
set(DEMO ${OTHER})
demo_line(b ${ARGS})
if(NOT a STREQUAL b)
  message(FATAL_ERROR "the two programs differ on ${ARGS}:\n  ${a}\n  ${b}")
endif()
if(NOT a MATCHES "\"solved\":true.*\"verified\":true")
  message(FATAL_ERROR "not solved and verified: ${a}")
endif()
message(STATUS "same run: ${a}")
