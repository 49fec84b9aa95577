# Runs data/tools/mbm_to_scene.py once (ctest -P script, tests/cmake/mbm_tests.cmake).
#   -DTOOL=mbm_to_scene.py -DWORK=<fresh folder> -DARGS=<;-list, without --out>
#   -DSETUP=<none | fifo | dir | big | empty | plain | tarball | truncated_tarball | tar_symlink>
#       -DPROBLEM=<a problem folder: what SETUP copies into WORK>
#   -DROBOT=<data/robots/panda>: links it as WORK/robots/panda and passes --robot-dir, so that
#       the robot paths written (relative to WORK/mbm/panda) are those of data/mbm/panda
#       (-DROBOT_LINK=<name>: links it as WORK/robots/<name> instead)
# Then either
#   -DEXPECT_ERROR=<regex>: exit code 2, exactly one line on stderr matching it (no traceback,
#       no "internal error"), nothing written in the output folder, not even a temporary file;
# or
#   -DCOMPARE=<folder>: exit code 0, and the output folder holds exactly COMPARE's files for the
#       problems converted, byte for byte (-DCOUNT=<how many files>); stderr is the one line
#       "N scene files written to DIR", or, with -DEXPECT_WARNING=<regex>, one warning line
#       matching it before that line.
cmake_minimum_required(VERSION 3.16)
file(REMOVE_RECURSE "${WORK}")
set(out "${WORK}/mbm/panda")
file(MAKE_DIRECTORY "${out}" "${WORK}/robots")
if(ROBOT)
  if(NOT ROBOT_LINK)
    set(ROBOT_LINK panda)
  endif()
  file(CREATE_LINK "${ROBOT}" "${WORK}/robots/${ROBOT_LINK}" SYMBOLIC)
  list(APPEND ARGS --robot-dir "${WORK}/robots/${ROBOT_LINK}")
endif()
if(NOT SETUP)
  set(SETUP none)
endif()
# Test-time inputs that git cannot hold (a FIFO, a folder named like a file, a 17 MB file, an
# empty folder) or that are made from the shipped problem (archives).
if(SETUP STREQUAL "fifo" OR SETUP STREQUAL "dir" OR SETUP STREQUAL "big")
  file(MAKE_DIRECTORY "${WORK}/${SETUP}_panda")
  file(COPY "${PROBLEM}/request0001.yaml" DESTINATION "${WORK}/${SETUP}_panda")
  set(scene "${WORK}/${SETUP}_panda/scene0001.yaml")
  if(SETUP STREQUAL "fifo")
    execute_process(COMMAND mkfifo "${scene}" RESULT_VARIABLE rc)
  elseif(SETUP STREQUAL "dir")
    file(MAKE_DIRECTORY "${scene}")
    set(rc 0)
  else()
    execute_process(COMMAND python3 -c "import sys; open(sys.argv[1], 'wb').truncate(17 << 20)"
                            "${scene}" RESULT_VARIABLE rc)
  endif()
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "setting up ${scene} failed (${rc})")
  endif()
elseif(SETUP STREQUAL "empty")
  file(MAKE_DIRECTORY "${WORK}/empty_panda")
elseif(SETUP STREQUAL "plain")
  file(MAKE_DIRECTORY "${WORK}/plain")
  file(COPY "${PROBLEM}/scene0001.yaml" "${PROBLEM}/request0001.yaml" DESTINATION "${WORK}/plain")
elseif(SETUP STREQUAL "tarball" OR SETUP STREQUAL "truncated_tarball")
  get_filename_component(cls "${PROBLEM}" NAME)
  file(MAKE_DIRECTORY "${WORK}/tar/problems")
  file(COPY "${PROBLEM}" DESTINATION "${WORK}/tar/problems")
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar cjf "${WORK}/problems.tar.bz2" problems
                  WORKING_DIRECTORY "${WORK}/tar" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "making ${WORK}/problems.tar.bz2 failed (${rc})")
  endif()
  if(SETUP STREQUAL "truncated_tarball")
    execute_process(COMMAND python3 -c
                    "import os, sys; f = sys.argv[1]; os.truncate(f, os.path.getsize(f) // 2)"
                    "${WORK}/problems.tar.bz2")
  endif()
elseif(SETUP STREQUAL "tar_symlink")
  # An archive whose scene0001.yaml is a symbolic link (to the request beside it).
  execute_process(COMMAND python3 -c [=[
import io, sys, tarfile
with tarfile.open(sys.argv[1], "w") as t:
    data = open(sys.argv[2], "rb").read()
    info = tarfile.TarInfo("problems/cage_panda/request0001.yaml")
    info.size = len(data)
    t.addfile(info, io.BytesIO(data))
    link = tarfile.TarInfo("problems/cage_panda/scene0001.yaml")
    link.type = tarfile.SYMTYPE
    link.linkname = "request0001.yaml"
    t.addfile(link)
]=] "${WORK}/problems.tar" "${PROBLEM}/request0001.yaml" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "making ${WORK}/problems.tar failed (${rc})")
  endif()
elseif(NOT SETUP STREQUAL "none")
  message(FATAL_ERROR "unknown SETUP ${SETUP}")
endif()

execute_process(COMMAND python3 "${TOOL}" ${ARGS} --out "${out}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
message(STATUS "exit ${rc}; stderr: ${stderr}")
file(GLOB written LIST_DIRECTORIES true "${out}/*" "${out}/.*")

if(DEFINED EXPECT_ERROR)
  string(REGEX REPLACE "\n$" "" line "${stderr}")
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "exit code ${rc}, expected 2")
  endif()
  if(line MATCHES "\n" OR line STREQUAL "")
    message(FATAL_ERROR "expected exactly one line on stderr, got:\n${stderr}")
  endif()
  if(line MATCHES "Traceback|internal error")
    message(FATAL_ERROR "not a bad-input message: ${line}")
  endif()
  if(NOT line MATCHES "${EXPECT_ERROR}")
    message(FATAL_ERROR "stderr does not match '${EXPECT_ERROR}': ${line}")
  endif()
  if(written)
    message(FATAL_ERROR "files written on an error: ${written}")
  endif()
elseif(DEFINED COMPARE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "exit code ${rc}: ${stderr}")
  endif()
  if(DEFINED EXPECT_WARNING)
    if(NOT stderr MATCHES "^([^\n]+)\n${COUNT} scene files written to [^\n]+\n$")
      message(FATAL_ERROR "expected one warning line, then the summary; got:\n${stderr}")
    endif()
    if(NOT CMAKE_MATCH_1 MATCHES "${EXPECT_WARNING}")
      message(FATAL_ERROR "the warning does not match '${EXPECT_WARNING}': ${CMAKE_MATCH_1}")
    endif()
  elseif(NOT stderr MATCHES "^${COUNT} scene files written to [^\n]+\n$")
    message(FATAL_ERROR "expected the summary line alone on stderr; got:\n${stderr}")
  endif()
  list(LENGTH written n)
  if(NOT n EQUAL COUNT)
    message(FATAL_ERROR "${n} files written, expected ${COUNT}: ${written}")
  endif()
  foreach(f IN LISTS written)
    get_filename_component(name "${f}" NAME)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${f}" "${COMPARE}/${name}"
                    RESULT_VARIABLE differ)
    if(NOT differ EQUAL 0)
      message(FATAL_ERROR "${f} differs from ${COMPARE}/${name}")
    endif()
  endforeach()
  message(STATUS "${n} files identical to ${COMPARE}")
else()
  message(FATAL_ERROR "give EXPECT_ERROR or COMPARE")
endif()
