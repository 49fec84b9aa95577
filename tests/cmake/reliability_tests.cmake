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
  if(regex MATCHES "exit=2") # refused before any work: no planner status line
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "status: |Traceback")
  else()
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "Traceback")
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
# (On a copy of the SRDF: a regression must not overwrite the source tree's file.)
pcaprm_rel(out_is_the_srdf pcaprm_plan
  "cp ${_src}/data/robots/panda/panda.srdf . && sed -e 's|\\.\\./robots/panda/panda.srdf|'\"$D\"'/panda.srdf|' -e 's|\\.\\./robots|${_src}/data/robots|' ${_scene} > scene.json && sum1=$(cksum < panda.srdf) && timeout 60 $P --scene scene.json --viewer-out panda.srdf 2>&1; echo \"exit=$?\"; test \"$sum1\" = \"$(cksum < panda.srdf)\" && echo srdf-intact"
  "--viewer-out panda.srdf names the input --scene /robot/srdf [^ ]*panda.srdf [^\n]*refusing to overwrite it\nexit=2\nsrdf-intact")
# A robot mesh the URDF pulls in is an input too (on a copy of the robot's folder).
pcaprm_rel(out_is_a_robot_mesh pcaprm_plan
  "mkdir robots && cp -r ${_src}/data/robots/panda robots/ && mkdir examples && cp ${_scene} examples/scene.json && sum1=$(cksum < robots/panda/meshes/collision/link5.obj) && timeout 60 $P --scene examples/scene.json --out robots/panda/meshes/collision/link5.obj 2>&1; echo \"exit=$?\"; test \"$sum1\" = \"$(cksum < robots/panda/meshes/collision/link5.obj)\" && echo mesh-intact"
  "--out robots/panda/meshes/collision/link5.obj names the input --scene /robot mesh [^ ]*link5.obj [^\n]*refusing to overwrite it\nexit=2\nmesh-intact")
pcaprm_rel(out_empty_name pcaprm_plan
  "${_run} --out '' 2>&1; echo \"exit=$?\""
  "error: pcaprm: invalid parameter: --out '': the output file name is empty\nexit=2")

# The benchmarks' --json / --csv / --ompl-log (benchmarks/bench_common.hpp): the same rules,
# checked before the runs (no progress line, no table).
set(_bench "timeout 60 $P --tasks t-object --runs 1 --quiet")
pcaprm_rel(bench_json_dev_full bench_table1
  "${_bench} --json /dev/full 2>&1; echo \"exit=$?\"; test -c /dev/full && echo still-a-device"
  "error: pcaprm: i/o error: /dev/full: not a regular file \\(a character device\\): refusing to write\nexit=2\nstill-a-device")
pcaprm_rel(bench_ompl_log_fifo bench_table1
  "mkfifo log.fifo && ${_bench} --ompl-log log.fifo 2>&1; echo \"exit=$?\"; test -p log.fifo && echo still-a-fifo"
  "log.fifo: not a regular file \\(a FIFO\\): refusing to write\nexit=2\nstill-a-fifo")
pcaprm_rel(bench_json_and_csv_same_file bench_table1
  "${_bench} --json r.json --csv ./r.json 2>&1; echo \"exit=$?\"; test -e r.json || echo nothing-written"
  "error: pcaprm: invalid parameter: --csv ./r.json and --json r.json name the same file \\([^)]*/r.json\\): one would be lost\nexit=2\nnothing-written")
pcaprm_rel(bench_json_is_a_merge_input bench_table1
  "echo '{}' > s0.json && ${_bench} --merge s0.json --json s0.json 2>&1; echo \"exit=$?\"; test \"$(cat s0.json)\" = '{}' && echo input-intact"
  "error: pcaprm: invalid parameter: --json s0.json names the input --merge s0.json \\([^)]*/s0.json\\): refusing to overwrite it\nexit=2\ninput-intact")
pcaprm_rel(bench_csv_empty_name bench_table1
  "${_bench} --csv '' 2>&1; echo \"exit=$?\""
  "--csv: the output file name is empty\n(.*\n)?exit=2")

# ---------------------------------------------------------------------------------------------
# Input files (include/pcaprm/io/input_file.hpp; docs/errors.md, "Input files"): a scene, mesh,
# URDF or SRDF file that is a FIFO (used to hang for ever), a device, a folder, or above its size
# limit is refused by name before it is opened or read, exit 2, nothing written; the FIFO stays.
set(_in_none "; echo \"exit=$?\"; test -e out.json || echo nothing-written")
set(_tx "timeout 60 $P --out out.json")
pcaprm_rel(in_scene_fifo tx90_sah_grasp
  "mkfifo s.json && ${_tx} --scene s.json 2>&1${_in_none}; test -p s.json && echo still-a-fifo"
  "error: pcaprm: i/o error: s.json: not a regular file \\(a FIFO\\): refusing to read the scene file\nexit=2\nnothing-written\nstill-a-fifo")
pcaprm_rel(in_scene_dev_zero tx90_sah_grasp
  "${_tx} --scene /dev/zero 2>&1${_in_none}"
  "error: pcaprm: i/o error: /dev/zero: not a regular file \\(a character device\\): refusing to read the scene file\nexit=2\nnothing-written")
pcaprm_rel(in_scene_directory tx90_sah_grasp
  "mkdir d && ${_tx} --scene d 2>&1${_in_none}"
  "error: pcaprm: i/o error: d: not a regular file \\(a directory\\): refusing to read the scene file\nexit=2\nnothing-written")
# Above 64 MB: refused before reading (a sparse file: no disk, no memory).
pcaprm_rel(in_scene_too_large tx90_sah_grasp
  "truncate -s 65M big.json && ${_tx} --scene big.json 2>&1${_in_none}"
  "error: pcaprm: i/o error: big.json: 68157440 bytes, above the 67108864 byte limit for scene files\nexit=2\nnothing-written")
# A mesh obstacle's file: named with the obstacle's JSON pointer.
set(_mesh_scene "cp ${_src}/tests/data/bad_scenes/mesh_missing.json . && mkdir meshes")
pcaprm_rel(in_mesh_fifo tx90_sah_grasp
  "${_mesh_scene} && mkfifo meshes/no_such_bowl.obj && ${_tx} --scene mesh_missing.json 2>&1${_in_none}; test -p meshes/no_such_bowl.obj && echo still-a-fifo"
  "mesh_missing.json: /obstacles/1/file: meshes/no_such_bowl.obj: not a regular file \\(a FIFO\\): refusing to read the mesh file\nexit=2\nnothing-written\nstill-a-fifo")
pcaprm_rel(in_mesh_too_large tx90_sah_grasp
  "${_mesh_scene} && truncate -s 257M meshes/no_such_bowl.obj && ${_tx} --scene mesh_missing.json 2>&1${_in_none}"
  "mesh_missing.json: /obstacles/1/file: meshes/no_such_bowl.obj: 269484032 bytes, above the 268435456 byte limit for mesh files\nexit=2\nnothing-written")
# The URDF and SRDF of a scene (pcaprm_plan): on copies of the Panda's scene, naming files in $D.
set(_robot_scene "sed -e 's|\\.\\./robots/panda/panda.urdf|'\"$D\"'/panda.urdf|' -e 's|\\.\\./robots/panda/panda.srdf|'\"$D\"'/panda.srdf|' -e 's|\\.\\./robots|${_src}/data/robots|' ${_scene} > scene.json && cp ${_src}/data/robots/panda/panda.urdf ${_src}/data/robots/panda/panda.srdf .")
set(_plan "timeout 60 $P --scene scene.json --out out.json")
pcaprm_rel(in_urdf_fifo pcaprm_plan
  "${_robot_scene} && rm panda.urdf && mkfifo panda.urdf && ${_plan} 2>&1${_in_none}; test -p panda.urdf && echo still-a-fifo"
  "scene.json: /robot: [^ ]*/panda.urdf: not a regular file \\(a FIFO\\): refusing to read the URDF file\nexit=2\nnothing-written\nstill-a-fifo")
pcaprm_rel(in_srdf_too_large pcaprm_plan
  "${_robot_scene} && truncate -s 17M panda.srdf && ${_plan} 2>&1${_in_none}"
  "scene.json: /robot: [^ ]*/panda.srdf: 17825792 bytes, above the 16777216 byte limit for SRDF files\nexit=2\nnothing-written")

# --viewer-step (issue 19, item 5): at most apps::max_view_frames = 100,000 frames. A step the
# straight line from init to goal already needs more for is refused before planning (1e-9 used
# to allocate until std::bad_alloc: 1.7 GB after 10 s), naming the number. ulimit: a regression
# must fail, not eat the machine.
pcaprm_rel(viewer_step_tiny tx90_sah_grasp
  "ulimit -v 4000000; timeout 60 $P --task t-object --viewer-out v.json --viewer-step 1e-9 2>&1; echo \"exit=$?\"; test -e v.json || echo nothing-written"
  "error: pcaprm: invalid parameter: --viewer-step 1e-09: even the straight line from init to goal would need [0-9.e+]+ frames, at most 100000 \\(give a larger step\\)\nexit=2\nnothing-written")
pcaprm_rel(viewer_step_tiny_plan pcaprm_plan
  "ulimit -v 4000000; timeout 60 $P --scene ${_scene} --viewer-out v.json --viewer-step 1e-12 2>&1; echo \"exit=$?\"; test -e v.json || echo nothing-written"
  "error: pcaprm: invalid parameter: --viewer-step 1e-12: even the straight line from init to goal would need [0-9.]+e\\+[0-9]+ frames, at most 100000 \\(give a larger step\\)\nexit=2\nnothing-written")

# Caps on the benchmarks' count flags (issue 19, item 5; docs/errors.md rows 67h-67l): the
# sample budgets take the registry's max_samples range [1, 10^9], bench_ompl_peer --time is at
# most 86400 s (as bench_mbm's), and the runs an experiment would make (runs x tasks x samplers
# x profiles, grid cells or planners) at most bench::max_total_runs = 10^7. Refused before any
# run (no progress line: the runs' count line "N runs in" never appears), exit 2, no --json.
set(_nojson "; echo \"exit=$?\"; test -e r.json || echo nothing-written")
set(_refused_cap "\n(.*\n)?exit=2\nnothing-written")
foreach(flag t-object yellow-can)
  pcaprm_rel(bench_fig6_max_samples_${flag}_cap bench_fig6
    "timeout 60 $P --json r.json --quiet --max-samples-${flag} 1000000001 2>&1${_nojson}"
    "--max-samples-${flag}: setting max_samples: '1000000001' is not an integer in \\[1, 1000000000\\][^\n]*${_refused_cap}")
endforeach()
pcaprm_rel(bench_fig6_runs_times_grid_cap bench_fig6
  "timeout 60 $P --json r.json --quiet --runs 1000000 --grid 1-20 2>&1${_nojson}"
  "error: --runs 1000000 x 2 tasks x 20\\^2 grid cells = 800000000 runs, at most 10000000 \\(bench::max_total_runs\\)${_refused_cap}")
pcaprm_rel(bench_table1_runs_product_cap bench_table1
  "timeout 60 $P --json r.json --quiet --runs 1000000 --profiles strict,paper --tasks t-object,yellow-can --samplers pca,gaussian,bridge,growth-region 2>&1${_nojson}"
  "error: --runs 1000000 x 2 profiles x 2 tasks x 4 samplers = 16000000 runs, at most 10000000 \\(bench::max_total_runs\\)${_refused_cap}")
pcaprm_rel(bench_ompl_peer_max_samples_cap bench_ompl_peer
  "timeout 60 $P --json r.json --quiet --max-samples 1000000001 2>&1${_nojson}"
  "--max-samples: setting max_samples: '1000000001' is not an integer in \\[1, 1000000000\\][^\n]*${_refused_cap}")
pcaprm_rel(bench_ompl_peer_time_cap bench_ompl_peer
  "timeout 60 $P --json r.json --quiet --time 86401 2>&1${_nojson}"
  "--time: Value 86401 not in range 0.000000 to 86400.000000${_refused_cap}")
foreach(flag range stddev) # 0 means OMPL's default; inf used to pass CLI::NonNegativeNumber
  pcaprm_rel(bench_ompl_peer_${flag}_inf bench_ompl_peer
    "timeout 60 $P --json r.json --quiet --${flag} inf 2>&1${_nojson}"
    "--${flag}: 'inf' is not a finite number${_refused_cap}")
endforeach()
pcaprm_rel(bench_ompl_peer_runs_product_cap bench_ompl_peer
  "timeout 60 $P --json r.json --quiet --runs 1000000 --ours pca,gaussian,bridge,growth-region --ompl rrtconnect,lazyprm 2>&1${_nojson}"
  "error: --runs 1000000 x 2 tasks x 6 planners = 12000000 runs, at most 10000000 \\(bench::max_total_runs\\)${_refused_cap}")

# ---------------------------------------------------------------------------------------------
# The Kautham converter (data/tools/kautham_to_scene.py): every bad input gets one line
# "error: kautham_to_scene: FILE: ELEMENT: problem", exit code 2, no traceback, nothing written
# (--out out.json is not created). The bad files are tests/data/kautham_bad/ (each good.xml with
# one change); FIFOs, 17 MB files and deep nesting are made at test time in $D.
execute_process(COMMAND python3 --version RESULT_VARIABLE _no_python OUTPUT_QUIET ERROR_QUIET)
if(_no_python)
  return()
endif()
set(_conv "python3 ${_src}/data/tools/kautham_to_scene.py")
set(_kb ${_src}/tests/data/kautham_bad)
set(_k "timeout 60 $P")
set(_none "; echo \"exit=$?\"; test -e out.json || echo nothing-written")
set(_nothing "\nexit=2\nnothing-written")
set(_e "error: kautham_to_scene: ")

# The good file converts, to the same bytes as before (strict JSON; --out and stdout agree).
pcaprm_rel(kautham_good_converts "${_conv}"
  "${_k} ${_kb}/good.xml --out out.json; echo \"exit=$?\"; cmp out.json ${_kb}/good.json && ${_k} ${_kb}/good.xml | cmp - out.json && python3 -c 'import json,sys; json.load(open(sys.argv[1]), parse_constant=lambda c: sys.exit(c))' out.json && echo same"
  "exit=0\nsame")
# The shipped conversion reproduces exactly (needs the authors' files: PCAPRM_KAUTHAM_DIR, the
# folder of TX90_RHand_PCA_TableSixCansGraspable.xml; docs/scene-format.md gives its source).
set(PCAPRM_KAUTHAM_DIR /work/shared/reference/kautham-auro2013 CACHE PATH
    "Folder of the authors' Kautham problem files (for the kautham_table_six_cans_reproduces CTest)")
if(EXISTS ${PCAPRM_KAUTHAM_DIR}/TX90_RHand_PCA_TableSixCansGraspable.xml)
  pcaprm_rel(kautham_table_six_cans_reproduces "${_conv}"
    "${_k} ${PCAPRM_KAUTHAM_DIR}/TX90_RHand_PCA_TableSixCansGraspable.xml --name table-six-cans --rename cangoal=yellow-can --rename can=can-2-top --rename can-5=can-4-top --rename largestick=large-stick --rename sceneRevistaICRA09-1=floor --rename sceneRevistaICRA09-2=table --out out.json 2>/dev/null; echo \"exit=$?\"; cmp out.json ${_src}/data/tasks/table-six-cans.json && echo same"
    "exit=0\nsame")
endif()

# Not a regular file, as the problem file: refused unopened (a FIFO would block, /dev/zero never
# ends), by os.stat.
pcaprm_rel(kautham_problem_fifo "${_conv}"
  "mkfifo p.xml && ${_k} p.xml --out out.json 2>&1${_none}; test -p p.xml && echo still-a-fifo"
  "${_e}p.xml: not a regular file \\(a FIFO\\): refusing to read the problem file${_nothing}\nstill-a-fifo")
pcaprm_rel(kautham_problem_dev_zero "${_conv}"
  "${_k} /dev/zero --out out.json 2>&1${_none}"
  "${_e}/dev/zero: not a regular file \\(a character device\\): refusing to read the problem file${_nothing}")
pcaprm_rel(kautham_problem_directory "${_conv}"
  "${_k} ${_kb} --out out.json 2>&1${_none}"
  "${_e}[^ ]*kautham_bad: not a regular file \\(a directory\\): refusing to read the problem file${_nothing}")
# Above the 16 MB limit: refused before reading (a sparse file: no disk, no memory).
pcaprm_rel(kautham_problem_too_large "${_conv}"
  "truncate -s 17M big.xml && ${_k} big.xml --out out.json 2>&1${_none}"
  "${_e}big.xml: 17825792 bytes, above the 16777216 byte limit for the problem file${_nothing}")
# 100,000 nested elements: refused by depth (64), by line and element.
pcaprm_rel(kautham_problem_deep_xml "${_conv}"
  "python3 -c \"print('<Problem>' + '<a>' * 100000 + '</a>' * 100000 + '</Problem>')\" > deep.xml && ${_k} deep.xml --out out.json 2>&1${_none}"
  "${_e}deep.xml:1: <a>: elements nested more than 64 deep${_nothing}")
pcaprm_rel(kautham_problem_malformed "${_conv}"
  "${_k} ${_kb}/malformed.xml --out out.json 2>&1${_none}"
  "${_e}[^ ]*malformed.xml: cannot read the problem file: mismatched tag: line [0-9]+, column [0-9]+${_nothing}")

# The same for an obstacle file, named with the <Obstacle> element that names it.
pcaprm_rel(kautham_obstacle_fifo "${_conv}"
  "cp ${_kb}/obstacle_fifo.xml . && mkfifo fifo.iv && ${_k} obstacle_fifo.xml --out out.json 2>&1${_none}; test -p fifo.iv && echo still-a-fifo"
  "${_e}obstacle_fifo.xml: <Obstacle obstacle=\"fifo.iv\">: [^ ]*fifo.iv: not a regular file \\(a FIFO\\): refusing to read the obstacle file${_nothing}\nstill-a-fifo")
pcaprm_rel(kautham_obstacle_dev_zero "${_conv}"
  "${_k} ${_kb}/obstacle_dev_zero.xml --out out.json 2>&1${_none}"
  "${_e}[^ ]*obstacle_dev_zero.xml: <Obstacle obstacle=\"/dev/zero\">: /dev/zero: not a regular file \\(a character device\\): refusing to read the obstacle file${_nothing}")
pcaprm_rel(kautham_obstacle_directory "${_conv}"
  "${_k} ${_kb}/obstacle_directory.xml --out out.json 2>&1${_none}"
  "${_e}[^ ]*obstacle_directory.xml: <Obstacle obstacle=\".\">: [^ ]*: not a regular file \\(a directory\\): refusing to read the obstacle file${_nothing}")
pcaprm_rel(kautham_obstacle_too_large "${_conv}"
  "cp ${_kb}/obstacle_too_large.xml . && truncate -s 17M big.iv && ${_k} obstacle_too_large.xml --out out.json 2>&1${_none}"
  "${_e}obstacle_too_large.xml: <Obstacle obstacle=\"big.iv\">: [^ ]*big.iv: 17825792 bytes, above the 16777216 byte limit for the obstacle file${_nothing}")
# 3,000 nested Inventor Separators (the recursive reader used to die with a RecursionError).
pcaprm_rel(kautham_obstacle_deep_iv "${_conv}"
  "cp ${_kb}/obstacle_deep.xml . && python3 -c \"print('#Inventor V2.1 ascii'); print('Separator { ' * 3000 + 'Cube { }' + ' }' * 3000)\" > deep.iv && ${_k} obstacle_deep.xml --out out.json 2>&1${_none}"
  "${_e}[^ ]*deep.iv: Separator: groups nested more than 64 deep${_nothing}")

# Numbers: not numbers (used to print a traceback), not finite or overflowing (used to exit 0
# with NaN or Infinity in the output: invalid JSON).
foreach(case
    "robot_scale_text|robot_scale_text.xml: <Robot scale>: 'one' is not a number"
    "obstacle_scale_text|scale_text.xml: <Obstacle obstacle=\"box.iv\">: <Obstacle scale=\"big\">: 'big' is not a number"
    "init_text|init_text.xml: <Init>: 'abc' is not a number"
    "home_inf|home_inf.xml: <Home X=\"1e999\">: '1e999' is not a finite number"
    "home_nan|home_nan.xml: <Obstacle obstacle=\"box.iv\">: <Home TH=\"nan\">: 'nan' is not a finite number"
    "cube_inf|cube_inf.iv: Cube.width: '1e999' is not a finite number"
    "overflow|overflow.xml: <Obstacle obstacle=\"cube_huge.iv\">: the box's size or position is not finite \\(inf. a number of the file overflows\\)")
  string(REPLACE "|" ";" _c "${case}")
  list(GET _c 0 _name)
  list(GET _c 1 _regex)
  string(REGEX MATCH "^[a-z_]+\\.xml" _file "${_regex}")
  if(NOT _file)
    set(_file ${_name}.xml)
  endif()
  pcaprm_rel(kautham_${_name} "${_conv}"
    "${_k} ${_kb}/${_file} --out out.json 2>&1${_none}"
    "${_e}[^ ]*${_regex}${_nothing}")
endforeach()

# Its output file follows the programs' rules (include/pcaprm/apps/atomic_file.hpp).
pcaprm_rel(kautham_out_dev_full "${_conv}"
  "${_k} ${_kb}/good.xml --out /dev/full 2>&1; echo \"exit=$?\"; test -c /dev/full && echo still-a-device"
  "${_e}/dev/full: not a regular file \\(a character device\\): refusing to write\nexit=2\nstill-a-device")
pcaprm_rel(kautham_out_is_the_problem "${_conv}"
  "cp ${_kb}/good.xml ${_kb}/box.iv . && ${_k} good.xml --out good.xml 2>&1; echo \"exit=$?\"; cmp good.xml ${_kb}/good.xml && echo intact"
  "${_e}--out good.xml names the input problem file good.xml: refusing to overwrite it\nexit=2\nintact")
pcaprm_rel(kautham_out_empty_name "${_conv}"
  "${_k} ${_kb}/good.xml --out '' 2>&1; echo \"exit=$?\""
  "${_e}--out '': the output file name is empty\nexit=2")
pcaprm_rel(kautham_stdout_full "${_conv}"
  "${_k} ${_kb}/good.xml 2>&1 >/dev/full; echo \"exit=$?\""
  "${_e}stdout: cannot write the scene: No space left on device\nexit=2")

# ---------------------------------------------------------------------------------------------
# Peak memory of reading an input (issue 19, item 2): tests/tools/input_memory reads a generated
# 8 MB scene file (box obstacles), binary STL and OBJ and fails if the peak RSS rises by more than
# the given multiple of the file (measured: 9.7, 2.7 and 2.0 near the size limits;
# docs/benchmarks.md, "Reading inputs").
set(_gen "python3 ${_src}/tests/tools/make_big_input.py")
foreach(case "scene|scene|big.json|14" "stl|mesh|big.stl|3.5" "obj|mesh|big.obj|3")
  string(REPLACE "|" ";" _c "${case}")
  list(GET _c 0 _fmt)
  list(GET _c 1 _kind)
  list(GET _c 2 _file)
  list(GET _c 3 _ratio)
  pcaprm_rel(input_memory_${_fmt} input_memory
    "${_gen} ${_fmt} 8e6 ${_file} && timeout 60 $P ${_kind} ${_file} ${_ratio}; echo \"exit=$?\""
    "${_file}: [0-9]+ bytes, [0-9]+ [a-z]+, peak RSS \\+[0-9]+ bytes over the start: [0-9.]+ x the file\nexit=0")
endforeach()
