# Reliability (issue 19): output files that never destroy what their name points to, and the
# Kautham converter's bad inputs. Each case checks the exit code, the one-line message and that
# nothing was destroyed or written (docs/errors.md, "Output files" and "The Kautham converter").
# CI runs them as root: no case relies on a permission that root ignores. Included from the
# top-level CMakeLists.txt after robot_tests.cmake.
set(_rel ${CMAKE_BINARY_DIR}/reliability)
set(_src ${PROJECT_SOURCE_DIR})

# pcaprm_rel(NAME PROGRAM SCRIPT REGEX): runs the sh SCRIPT in a fresh folder $D (under the build
# dir) with $P the program (a target's file, or a command line such as "python3 x.py"); the
# output (stdout and stderr) must match REGEX. Every script ends with `echo "exit=$?"` and the
# checks it makes afterwards; a timeout of 60 s on each program run: a FIFO must never block.
function(pcaprm_rel name program script regex)
  if(TARGET ${program})
    set(_p $<TARGET_FILE:${program}>)
  elseif(program MATCHES "^python3 ")
    set(_p ${program})
  else()
    return()
  endif()
  add_test(NAME ${name}
           COMMAND sh -c "D=\"$1\"; P=\"$2\"; rm -rf \"$D\" && mkdir -p \"$D\" && cd \"$D\" && ${script}"
                   sh ${_rel}/${name} "${_p}")
  set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}" TIMEOUT 120)
  if(regex MATCHES "exit=2")  # refused before any work: no planner status line
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "status: |Traceback")
  endif()
endfunction()

# ---------------------------------------------------------------------------------------------
# Output files (include/pcaprm/apps/atomic_file.hpp): pcaprm_plan --out / --viewer-out.
set(_scene ${_src}/data/examples/panda-table-pick.json)
set(_run "timeout 60 $P --scene ${_scene}")
set(_refused "not a regular file")

# A character device is refused before planning (no "status:" line) and stays a device.
foreach(dev full null)
  pcaprm_rel(out_dev_${dev} pcaprm_plan
    "${_run} --out /dev/${dev} 2>&1; echo \"exit=$?\"; test -c /dev/${dev} && echo still-a-device"
    "error: pcaprm: i/o error: /dev/${dev}: not a regular file \\(a character device\\): refusing to write\nexit=2\nstill-a-device")
endforeach()
pcaprm_rel(viewer_out_dev_null pcaprm_plan
  "${_run} --viewer-out /dev/null 2>&1; echo \"exit=$?\"; test -c /dev/null && echo still-a-device"
  "/dev/null: not a regular file \\(a character device\\): refusing to write\nexit=2\nstill-a-device")
# A FIFO is refused without being opened (opening it for writing would block for ever).
pcaprm_rel(out_fifo pcaprm_plan
  "mkfifo out.fifo && ${_run} --out out.fifo 2>&1; echo \"exit=$?\"; test -p out.fifo && echo still-a-fifo"
  "out.fifo: not a regular file \\(a FIFO\\): refusing to write\nexit=2\nstill-a-fifo")
# A symbolic link to a device: refused by the link's name; link and device stay.
pcaprm_rel(out_symlink_to_device pcaprm_plan
  "ln -s /dev/null null.json && ${_run} --out null.json 2>&1; echo \"exit=$?\"; test -L null.json && test -c /dev/null && echo kept"
  "null.json \\(a link to /dev/null\\): not a regular file \\(a character device\\): refusing to write\nexit=2\nkept")
pcaprm_rel(out_directory pcaprm_plan
  "mkdir sub && ${_run} --out sub 2>&1; echo \"exit=$?\"; test -d sub && echo still-a-folder"
  "sub: not a regular file \\(a directory\\): refusing to write\nexit=2\nstill-a-folder")
# A symbolic link is followed: the file it names is replaced, the link stays.
pcaprm_rel(out_symlink_followed pcaprm_plan
  "mkdir real && echo old > real/path.json && ln -s real/path.json link.json && ${_run} --out link.json >/dev/null 2>&1; echo \"exit=$?\"; test -L link.json && grep -q '\"robot\": \"panda\"' real/path.json && echo replaced-through-link"
  "exit=0\nreplaced-through-link")
# A dangling link: its target is created (its folder exists).
pcaprm_rel(out_symlink_dangling pcaprm_plan
  "mkdir real && ln -s real/new.json link.json && ${_run} --viewer-out link.json >/dev/null 2>&1; echo \"exit=$?\"; test -L link.json && test -f real/new.json && echo created"
  "exit=0\ncreated")
# A 250-byte file name (legal: NAME_MAX is 255) is written; the temporary's name is short.
string(REPEAT "n" 246 _long)
pcaprm_rel(out_name_250_bytes pcaprm_plan
  "${_run} --out ${_long}.json > ../out_name_250_bytes.log 2>&1; echo \"exit=$?\"; grep -E 'error|path written' ../out_name_250_bytes.log; test -f ${_long}.json && ls -A | wc -l"
  "exit=0\npath written to n+\\.json\n1\n")
# Two outputs naming the same file, an output naming an input, an empty name: refused before any
# work, naming both flags and values; nothing written.
pcaprm_rel(out_same_file_twice pcaprm_plan
  "${_run} --out x.json --viewer-out ./x.json 2>&1; echo \"exit=$?\"; test -e x.json || echo nothing-written"
  "error: pcaprm: invalid parameter: --out x.json and --viewer-out ./x.json name the same file \\([^)]*/x.json\\): one would be lost\nexit=2\nnothing-written")
pcaprm_rel(out_is_the_scene pcaprm_plan
  "sed 's|\\.\\./robots|${_src}/data/robots|' ${_scene} > scene.json && sum1=$(cksum < scene.json) && timeout 60 $P --scene scene.json --out scene.json 2>&1; echo \"exit=$?\"; test \"$sum1\" = \"$(cksum < scene.json)\" && echo scene-intact"
  "--out scene.json names the input --scene scene.json \\([^)]*/scene.json\\): refusing to overwrite it\nexit=2\nscene-intact")
pcaprm_rel(out_is_the_srdf pcaprm_plan
  "${_run} --viewer-out ${_src}/data/robots/panda/panda.srdf 2>&1; echo \"exit=$?\""
  "--viewer-out [^ ]*panda.srdf names the input --scene /robot/srdf [^ ]*panda.srdf [^\n]*refusing to overwrite it\nexit=2")
pcaprm_rel(out_empty_name pcaprm_plan
  "${_run} --out '' 2>&1; echo \"exit=$?\""
  "error: pcaprm: invalid parameter: --out '': the output file name is empty\nexit=2")
