# The narrowness knob (issue 29): pcaprm_narrow (apps/narrowing.hpp) and bench_mbm --clearances.
# Bad input: one line naming the file and the field, exit 2, nothing written (each case runs in a
# fresh folder and counts what is left in it: docs/errors.md w1-w7). Included from the top-level
# CMakeLists.txt after reliability_tests.cmake (pcaprm_rel).
set(_slot ${_src}/tests/data/scenes/planar-arm-slot.json)
set(_narrow "timeout 60 $P --scene ${_slot} --out out.json")
set(_left "test -z \"$(ls -A)\" && echo nothing-written")
pcaprm_rel(narrow_clearance_negative pcaprm_narrow
  "${_narrow} --clearance=-0.001 2>&1; echo \"exit=$?\"; ${_left}"
  "^error: pcaprm: invalid parameter: --clearance: must be a finite number > 0 \\(metres\\), not -0.001[0-9]*\nexit=2\nnothing-written\n$")
pcaprm_rel(narrow_clearance_nan pcaprm_narrow
  "${_narrow} --clearance nan 2>&1; echo \"exit=$?\"; ${_left}"
  "--clearance: must be a finite number > 0 \\(metres\\), not nan\nexit=2\nnothing-written")
pcaprm_rel(narrow_clearance_above_the_goals pcaprm_narrow
  "${_narrow} --clearance 0.03 2>&1; echo \"exit=$?\"; ${_left}"
  "--clearance: 0.03 m is larger than the goal's clearance in [^\n]*planar-arm-slot.json \\(0.02 m\\)\nexit=2\nnothing-written")
pcaprm_rel(narrow_nothing_near_the_goal pcaprm_narrow
  "${_narrow} --clearance 0.005 --near 0.001 2>&1; echo \"exit=$?\"; ${_left}"
  "planar-arm-slot.json: no obstacle to grow within --near 0.001 m of the robot at the goal \\(its clearance is 0.02 m\\)\nexit=2\nnothing-written")
pcaprm_rel(narrow_start_collides pcaprm_narrow
  "timeout 60 $P --scene ${_src}/tests/data/scenes/narrowing/planar-arm-start-by-slot.json --out out.json --clearance 0.001 2>&1; echo \"exit=$?\"; ${_left}"
  "planar-arm-start-by-slot.json: /query/init: in collision after growing the obstacles near the goal by 0.019 m \\(to a goal clearance of 0.001 m\\): robot body 'link3' with obstacle 'block-above-slot'\nexit=2\nnothing-written")
pcaprm_rel(narrow_out_is_the_scene pcaprm_narrow
  "cp ${_slot} scene.json && sum1=$(cksum < scene.json) && timeout 60 $P --scene scene.json --out scene.json --clearance 0.005 2>&1; echo \"exit=$?\"; test \"$sum1\" = \"$(cksum < scene.json)\" && echo scene-intact"
  "--out scene.json names the input --scene scene.json \\([^)]*\\): refusing to overwrite it\nexit=2\nscene-intact")
# (On copies: a regression must not overwrite the source tree's files.)
pcaprm_rel(narrow_out_is_the_urdf pcaprm_narrow
  "mkdir -p scenes urdf && cp ${_slot} scenes/s.json && cp ${_src}/tests/data/urdf/planar_arm.urdf urdf/ && sum1=$(cksum < urdf/planar_arm.urdf) && timeout 60 $P --scene scenes/s.json --out urdf/planar_arm.urdf --clearance 0.005 2>&1; echo \"exit=$?\"; test \"$sum1\" = \"$(cksum < urdf/planar_arm.urdf)\" && echo urdf-intact"
  "--out urdf/planar_arm.urdf names the input --scene /robot/urdf [^\n]*planar_arm.urdf [^\n]*refusing to overwrite it\nexit=2\nurdf-intact")
pcaprm_rel(narrow_other_robot_package pcaprm_narrow
  "timeout 60 $P --scene ${_src}/tests/data/scenes/robot3/sphere-hole.json --out out.json --clearance 0.001 2>&1; echo \"exit=$?\"; ${_left}"
  "sphere-hole.json: /robot/model: unknown robot \\(tx90-sah, or give \"urdf\": a URDF file\\)\nexit=2\nnothing-written")
pcaprm_rel(narrow_goal_in_collision pcaprm_narrow
  "timeout 60 $P --scene ${_src}/tests/data/bad_scenes/goal_in_collision.json --out out.json --clearance 0.001 2>&1; echo \"exit=$?\"; ${_left}"
  "goal_in_collision.json: /query/goal: in collision with obstacle 'intruder'\nexit=2\nnothing-written")
# A narrowed scene is a scene file: written into another folder (its robot's paths rewritten),
# pcaprm_plan plans it, the goal's clearance recorded.
pcaprm_rel(narrow_then_plan pcaprm_narrow
  "mkdir elsewhere && timeout 60 $P --scene ${_slot} --clearance 0.01 --out elsewhere/slot-10mm.json; echo \"exit=$?\"; grep -o '\"narrowing\": {\"clearance\":0.01[0-9]*' elsewhere/slot-10mm.json; timeout 120 $<TARGET_FILE:pcaprm_plan> --scene elsewhere/slot-10mm.json --seed 1 | tail -1 | grep -o '\"solved\":true'"
  "goal clearance 0.02 m -> 0.01[0-9]* m \\(target 0.01 m\\): 2 obstacles grown by 0.0[01][0-9]* m \\(block-above-slot, block-below-slot\\)[^\n]*wrote elsewhere/slot-10mm.json\nexit=0\n\"narrowing\": {\"clearance\":0.01[0-9]*\n\"solved\":true")
pcaprm_rel(narrow_tx90_task pcaprm_narrow
  "timeout 60 $P --task t-object --clearance 0.001 --out t-1mm.json; echo \"exit=$?\"; grep -c '\"name\": \"t-object-c1mm\"' t-1mm.json"
  "t-object.json: goal clearance 0.00198[0-9]* m -> 0.00100[0-9]* m \\(target 0.001 m\\)[^\n]*\nexit=0\n1\n")

# bench_mbm --clearances: each problem at each level, a level above the goal's clearance refused
# and counted (box-0001's goal has 32.3 mm). pcaprm's runs under a sample budget (deterministic).
if(TARGET bench_mbm)
  add_test(NAME bench_mbm_narrowed_levels
           COMMAND bench_mbm --problems ${_src}/data/mbm/panda --classes box --first 1
                   --clearances 40,2 --planners pca-joint --set max_samples=20000 --time 300 --quiet)
  set_tests_properties(bench_mbm_narrowed_levels PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
    "\nbox@40mm\n[^\n]*\npca-joint +0/1 .*\nbox@2mm\n[^\n]*\npca-joint +1/1 .*1 runs refused[^\n]*\n  box-0001@40mm: [^\n]*--clearance: 0.04 m is larger than the goal's clearance in [^\n]*box-0001.json \\(0.0323[0-9]* m\\)")
  add_test(NAME bench_mbm_shards_merge_narrowed
           COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:bench_mbm> "-DEXTRA=--clearances;5,1"
                   -DCOUNT=12 -DEXPECT=pca-joint
                   -DWORK=${CMAKE_BINARY_DIR}/mbm/shards-narrowed -P ${_src}/tests/cmake/mbm_bench_shards.cmake)
  set_tests_properties(bench_mbm_shards_merge_narrowed PROPERTIES TIMEOUT 300)
endif()

# The statistics (benchmarks/narrowness_stats.py) make the recorded tables from the recorded runs,
# byte for byte (synthetic and MotionBenchMaker sweeps); their outputs never overwrite the records
# nor write into a FIFO (docs/errors.md n6, n7).
set(_stats "python3 ${_src}/benchmarks/narrowness_stats.py")
foreach(r synthetic-pcaprm.json mbm-panda.json.gz)
  string(REGEX REPLACE "\\.json(\\.gz)?$" "" _md ${r})
  if(EXISTS ${_src}/data/narrowness/${r})
    pcaprm_rel(narrowness_stats_reproduce_${_md} "python3 "
      "${_stats} ${_src}/data/narrowness/${r} --md out.md; echo \"exit=$?\"; cmp out.md ${_src}/data/narrowness/${_md}.md && echo same-tables"
      "exit=0\nsame-tables")
  endif()
endforeach()
pcaprm_rel(narrowness_stats_md_is_the_records "python3 "
  "cp ${_src}/data/narrowness/synthetic-ompl.json r.json && sum1=$(cksum < r.json) && ${_stats} r.json --md ./r.json 2>&1; echo \"exit=$?\"; test \"$sum1\" = \"$(cksum < r.json)\" && echo records-intact"
  "error: ./r.json names the records r.json: refusing to overwrite them\nexit=2\nrecords-intact")
pcaprm_rel(narrowness_stats_md_fifo "python3 "
  "mkfifo out.fifo && timeout 60 ${_stats} ${_src}/data/narrowness/synthetic-ompl.json --md out.fifo 2>&1; echo \"exit=$?\"; test -p out.fifo && echo still-a-fifo"
  "error: out.fifo: a FIFO: refusing to write\nexit=2\nstill-a-fifo")
