# Bad command-line input: exit code 2 and one line naming the problem (docs/errors.md lists them).
# Included from the top-level CMakeLists.txt after the programs are defined.
function(pcaprm_cli_error name target regex)
  if(NOT TARGET ${target})
    return()
  endif()
  add_test(NAME cli_${name}
           COMMAND sh -c "\"$0\" \"$@\" 2>&1; echo \"exit=$?\"" $<TARGET_FILE:${target}> ${ARGN})
  set_tests_properties(cli_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}[^\n]*\n(.*\n)?exit=2\n")
endfunction()

set(_demo tx90_sah_grasp)
pcaprm_cli_error(seed_negative ${_demo} "'-1' is not an integer" --seed=-1)
pcaprm_cli_error(seed_empty ${_demo} "--seed: 1 required" --seed=)
pcaprm_cli_error(seed_overflow ${_demo} "'18446744073709551616' is out of range" --seed 18446744073709551616)
pcaprm_cli_error(seed_text ${_demo} "'abc' is not an integer" --seed abc)
pcaprm_cli_error(max_samples_zero ${_demo} "--max-samples: setting max_samples: '0' is not an integer in \\[1, 1000000000\\]" --max-samples 0)
# Settings: --set, the shortcut flags and scene files share the registry's words (docs/settings.md).
pcaprm_cli_error(k_vs_too_large ${_demo} "--k-vs: setting k_vs: '1000001' is not an integer in \\[0, 1000000\\]" --k-vs 1000001)
pcaprm_cli_error(setting_k_vs_too_large ${_demo} "error: pcaprm: invalid parameter: setting k_vs: '1000001' is not an integer in \\[0, 1000000\\]" --set k_vs=1000001)
pcaprm_cli_error(k_vs_not_integer ${_demo} "--k-vs: setting k_vs: '1.5' is not an integer in \\[0, 1000000\\]" --k-vs 1.5)
pcaprm_cli_error(setting_k_vs_not_integer ${_demo} "error: pcaprm: invalid parameter: setting k_vs: '1.5' is not an integer in \\[0, 1000000\\]" --set k_vs=1.5)
pcaprm_cli_error(delta_i_text ${_demo} "--delta-i: setting delta_i: 'abc' is not a number" --delta-i abc)
pcaprm_cli_error(setting_delta_i_text ${_demo} "error: pcaprm: invalid parameter: setting delta_i: 'abc' is not a number" --set delta_i=abc)
pcaprm_cli_error(baseline_unknown_name ${_demo} "--baseline: setting baseline: 'sideways' is not component_ball, authors_2013 or fixed_goal_ball" --baseline sideways)
pcaprm_cli_error(setting_unknown_key ${_demo} "error: pcaprm: invalid parameter: unknown setting 'colour'" --set colour=red)
pcaprm_cli_error(setting_not_key_value ${_demo} "error: pcaprm: invalid parameter: setting 'baseline' is not of the form key=value" --set baseline)
pcaprm_cli_error(k_both_zero ${_demo} "k_VS and k_MS must be >= 0 and not both 0" --k-vs 0 --k-ms 0)
pcaprm_cli_error(neighbors_zero ${_demo} "--neighbors: setting neighbours: '0' is not an integer in \\[1, 100000\\]" --neighbors 0)
pcaprm_cli_error(smooth_unbounded ${_demo} "'2147483647' is out of range \\[0, 1000000\\]" --smooth 2147483647)
pcaprm_cli_error(resolution_tiny ${_demo} "max_checks_per_motion" --resolution 1e-20 --max-samples 50)
pcaprm_cli_error(resolution_inf ${_demo} "--resolution: setting resolution: 'inf' is not a finite number" --resolution inf)
pcaprm_cli_error(resolution_nan ${_demo} "--resolution: setting resolution: 'nan' is not a finite number" --resolution nan)
pcaprm_cli_error(resolution_text ${_demo} "--resolution: setting resolution: '0.01m' is not a number" --resolution 0.01m)
pcaprm_cli_error(resolution_negative ${_demo} "--resolution: setting resolution: '-0.1' is not a finite number > 0" --resolution -0.1)
pcaprm_cli_error(delta_r_negative ${_demo} "--delta-r: setting delta_r: '-1' is not a finite number > 0" --delta-r -1)
pcaprm_cli_error(half_width_zero ${_demo} "--half-width-sigmas: setting half_width_sigmas: '0' is not a finite number > 0" --half-width-sigmas 0)
pcaprm_cli_error(setting_inf ${_demo} "error: pcaprm: invalid parameter: setting delta_r: 'inf' is not a finite number" --set delta_r=inf)
pcaprm_cli_error(setting_unknown_value ${_demo} "error: pcaprm: invalid parameter: setting baseline: 'sideways' is not component_ball, authors_2013 or fixed_goal_ball" --set baseline=sideways)
pcaprm_cli_error(task_unknown ${_demo} "unknown task 'shelf-of-doom': no [^ ]*/data/tasks/shelf-of-doom.json \\(shipped: t-object, " --task shelf-of-doom)
pcaprm_cli_error(profile_unknown ${_demo} "--profile" --profile fast)
pcaprm_cli_error(out_folder_missing ${_demo} "folder [^ ]*no_such_folder does not exist"
                 --out ${CMAKE_BINARY_DIR}/no_such_folder/path.json)
pcaprm_cli_error(viewer_out_folder_missing ${_demo} "folder [^ ]*no_such_folder does not exist"
                 --viewer-out ${CMAKE_BINARY_DIR}/no_such_folder/view.json)
pcaprm_cli_error(viewer_step_zero ${_demo} "--viewer-step: '0' must be > 0" --viewer-step 0)
pcaprm_cli_error(viewer_step_nan ${_demo} "--viewer-step: 'nan' is not a finite number"
                 --viewer-step nan)
# The missing folder is found before planning: no status line is printed.
foreach(t out_folder_missing viewer_out_folder_missing)
  if(TEST cli_${t})
    set_tests_properties(cli_${t} PROPERTIES FAIL_REGULAR_EXPRESSION "status:")
  endif()
endforeach()

set(_t1 bench_table1)
pcaprm_cli_error(bench_runs_zero ${_t1} "'0' is out of range" --runs 0)
pcaprm_cli_error(bench_threads_negative ${_t1} "'-2' is not an integer" --threads=-2)
pcaprm_cli_error(bench_shard_bad ${_t1} "--shard a/2: 'a' is not an integer" --shard a/2)
pcaprm_cli_error(bench_shard_index ${_t1} "0 <= i < N" --shard 2/2)
pcaprm_cli_error(bench_merge_missing ${_t1} "cannot read" --merge ${CMAKE_BINARY_DIR}/no_such.json)
pcaprm_cli_error(bench_csv_folder_missing ${_t1} "no_such_folder does not exist"
                 --csv ${CMAKE_BINARY_DIR}/no_such_folder/t.csv)
pcaprm_cli_error(bench_unknown_profile ${_t1} "unknown profile" --profiles fastest)
pcaprm_cli_error(fig6_grid_descending bench_fig6 "--grid 3-1: range 3-1 is descending" --grid 3-1)
pcaprm_cli_error(fig6_grid_huge bench_fig6 "--grid 1-2147483647: .2147483647. is out of range" --grid 1-2147483647)

# Sharded + merged == unsharded, record by record.
if(TARGET bench_table1)
  add_test(NAME bench_table1_shard_merge
           COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:bench_table1>
                   -DWORK=${CMAKE_BINARY_DIR}/shard_merge -P ${CMAKE_CURRENT_LIST_DIR}/shard_merge.cmake)
endif()

# bench_ompl_peer: OMPL planner names are matched exactly; --probe reports the goal's pocket.
if(TARGET bench_ompl_peer)
  pcaprm_cli_error(peer_unknown_planner bench_ompl_peer "unknown OMPL planner prm" --ompl prm --runs 1)
  add_test(NAME bench_ompl_peer_probe COMMAND bench_ompl_peer --probe 20 --tasks t-object)
  set_tests_properties(bench_ompl_peer_probe PROPERTIES
    PASS_REGULAR_EXPRESSION "goal valid 1.*\ngoal +[0-9.]+%")
endif()

# Bad scene files (tests/data/bad_scenes): one line naming the file, the JSON pointer of the field
# and what is wrong; exit code 2; no output file (--out is given and must not be written).
set(_bad ${PROJECT_SOURCE_DIR}/tests/data/bad_scenes)
foreach(case
    "not_json|not_json.json: not valid JSON: parse error at line 2, column 1: syntax error"
    "nan_number|nan_number.json: not valid JSON: parse error at line 1, column [0-9]+: .*last read: '.yaw_deg.: N' .NaN and Inf are not JSON numbers"
    "huge_number|huge_number.json: not valid JSON: number overflow parsing '1e999' .not a finite double"
    "missing_format|missing_format.json: /: missing field 'format'"
    "wrong_format|wrong_format.json: /format: must be .pcaprm-scene/1"
    "missing_obstacles|missing_obstacles.json: /: missing field 'obstacles'"
    "obstacles_not_array|obstacles_not_array.json: /obstacles: expected an array of obstacles"
    "unknown_shape|unknown_shape.json: /obstacles/0/shape: unknown shape 'cone' .box, cylinder, sphere"
    "negative_size|negative_size.json: /obstacles/0/size/1: must be a finite number > 0, got -0.1"
    "zero_radius|zero_radius.json: /obstacles/1/radius: must be a finite number > 0, got 0"
    "wrong_type|wrong_type.json: /obstacles/1/radius: expected a number, got string"
    "controls_length|controls_length.json: /query/goal/controls: expected an array of 11 numbers, got 10"
    "controls_out_of_range|controls_out_of_range.json: /query/goal/controls/3: 1.5 is outside the controls' range .0, 1."
    "arm_deg_out_of_limits|arm_deg_out_of_limits.json: /query/init/arm_deg/1: 170 deg is outside joint 2's limits .-130, 147.5. deg"
    "unknown_field|unknown_field.json: /obstacle: unknown field 'obstacle'"
    "duplicate_name|duplicate_name.json: /obstacles/1/name: duplicate obstacle name 'floor'"
    "zero_quaternion|zero_quaternion.json: /obstacles/0/pose/rotation/quaternion_xyzw: must not be zero"
    "goal_in_collision|goal_in_collision.json: /query/goal: in collision: robot shape '[^']+' with obstacle 'intruder'"
    "mesh_missing|mesh_missing.json: /obstacles/1/file: [^ ]*/meshes/no_such_bowl.obj: mesh file missing or not a file"
    "mesh_bad_index|mesh_bad_index.json: /obstacles/1/file: [^ ]*/meshes/bad_index.obj:5: face index 4 out of range .3 vertices."
    "mesh_unknown_format|mesh_unknown_format.json: /obstacles/1/file: [^ ]*/meshes/bowl.ply: unknown mesh format '.ply' ..obj or .stl."
    "mesh_zero_scale|mesh_zero_scale.json: /obstacles/1/scale/1: must be a finite number > 0, got 0"
    "goal_unreachable|goal_unreachable.json: /query/goal/wrist: pose unreachable by the TX90 IK: the wrist centre is out of the arm's reach"
    "init_wrist_nearest|init_wrist_nearest.json: /query/init/wrist/branch: .nearest. means nearest init: give init's branch, 0..7"
    "bad_setting|bad_setting.json: /planner/settings/k_vs: setting k_vs: '-1' is not an integer in .0, 1000000."
    "bad_profile_setting|bad_profile_setting.json: /planner/profiles/strict/pca/k_ms: setting k_ms: '1.5' is not an integer in .0, 1000000."
    "unknown_profile_rows|unknown_profile_rows.json: /planner/profiles/fast: unknown profile 'fast' .strict, paper, kautham-2013."
    "unknown_profile|unknown_profile.json: /planner/profile: unknown profile 'fastest'"
    "two_goal_forms|two_goal_forms.json: /query/goal: give either controls or arm_deg with hand"
    "missing_file|no_such_scene.json: scene file missing or not a file"
    # Issue 19: a key twice in one object (the parser kept the last: no obstacles), geometry
    # above 1e6 m (a box of 1e300 around the robot was never tested), a box of 1e5 m around the
    # robot (within the bound: a colliding start, named).
    "duplicate_key|duplicate_key.json: /obstacles: duplicate key 'obstacles' .a JSON object has each key once."
    "duplicate_key_nested|duplicate_key_nested.json: /obstacles/0/pose/position: duplicate key 'position'"
    "huge_box|huge_box.json: /obstacles/1/size/0: 1e.300 is above 1e6 in absolute value .the bound of lengths .m. and scales."
    "huge_position|huge_position.json: /obstacles/1/pose/position/0: 2e.06 is above 1e6 in absolute value"
    "enclosing_box|enclosing_box.json: /query/init: in collision: robot shape '[^']+' with obstacle 'huge-block'")
  string(REPLACE "|" ";" _c "${case}")
  list(GET _c 0 _name)
  list(GET _c 1 _regex)
  string(REGEX MATCH "^[a-z_]+\\.json" _file "${_regex}")
  pcaprm_cli_error(scene_${_name} ${_demo} "${_regex}" --scene ${_bad}/${_file}
                   --out ${CMAKE_BINARY_DIR}/bad_scene_out.json)
  if(TEST cli_scene_${_name})
    set_tests_properties(cli_scene_${_name} PROPERTIES FAIL_REGULAR_EXPRESSION "path written")
  endif()
endforeach()

# A shipped task file plans exactly the built-in task's run (seed 3; every JSON field but time).
if(TARGET ${_demo})
  foreach(t t-object yellow-can)
    add_test(NAME scene_file_plans_like_task_${t}
             COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:${_demo}>
                     -DSCENE=${PROJECT_SOURCE_DIR}/data/tasks/${t}.json -DTASK=${t}
                     -P ${CMAKE_CURRENT_LIST_DIR}/scene_same_run.cmake)
  endforeach()
endif()

# A renamed copy of yellow-can (its file carries its strict tuning) plans the same run: the settings
# travel with the file's content, not its name (seed 1; every JSON field but task and time).
if(TARGET ${_demo})
  add_test(NAME scene_renamed_plans_like_original_yellow-can
           COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:${_demo}>
                   -DSCENE=${PROJECT_SOURCE_DIR}/data/tasks/yellow-can.json
                   -DWORK=${CMAKE_BINARY_DIR}/renamed-scenes
                   -P ${CMAKE_CURRENT_LIST_DIR}/renamed_scene_same_run.cmake)
  # An integer key takes 1e1 as it takes 10, from a flag as from --set.
  add_test(NAME cli_integer_in_scientific_form
           COMMAND ${_demo} --k-vs 1e1 --set k_ms=1e0 --max-samples 2e2 --seed 1)
  set_tests_properties(cli_integer_in_scientific_form PROPERTIES
    PASS_REGULAR_EXPRESSION "\"status\":" FAIL_REGULAR_EXPRESSION "error")
  # --list-settings: every key of the registry, with its type and range (docs/settings.md).
  add_test(NAME cli_list_settings COMMAND ${_demo} --list-settings)
  set_tests_properties(cli_list_settings PROPERTIES
    PASS_REGULAR_EXPRESSION "k_vs=VALUE +an integer in \\[0, 1000000\\].*metric=NAME +controls or joint_radians")
endif()
if(TARGET bench_table1)
  add_test(NAME cli_bench_list_settings COMMAND bench_table1 --list-settings)
  set_tests_properties(cli_bench_list_settings PROPERTIES PASS_REGULAR_EXPRESSION "neighbours=VALUE")
endif()

# --viewer-out: a consistent pcaprm-view/2 file, the same run; the browser test's input.
if(TARGET ${_demo})
  foreach(t t-object yellow-can)
    add_test(NAME viewer_file_${t}
             COMMAND ${CMAKE_COMMAND} -DDEMO=$<TARGET_FILE:${_demo}> -DTASK=${t}
                     -DOUT=${CMAKE_BINARY_DIR}/viewer-data/${t}-view.json
                     -P ${CMAKE_CURRENT_LIST_DIR}/viewer_file.cmake)
    set_tests_properties(viewer_file_${t} PROPERTIES FIXTURES_SETUP viewer_file_${t})
  endforeach()
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/viewer-data)
endif()

# The examples plan and verify: the T-object as one OBJ mesh, and the README's T-object moved
# 10 cm along the shelf with its goal given as the moved wrist pose (IK, nearest branch).
if(TARGET ${_demo})
  foreach(x t-object-mesh t-object-moved)
    add_test(NAME scene_example_${x}_plans
             COMMAND ${_demo} --scene ${PROJECT_SOURCE_DIR}/data/examples/${x}.json --seed 1
                     --smooth 200 --viewer-out ${CMAKE_BINARY_DIR}/viewer-data/${x}-view.json)
    set_tests_properties(scene_example_${x}_plans PROPERTIES
      PASS_REGULAR_EXPRESSION "\"verified\":true" FIXTURES_SETUP viewer_file_${x})
  endforeach()
endif()

# The browser viewer (viewer/) on real planner output, in Debian's chromium driven by
# playwright-core (viewer/test/browser-test.mjs). Needs node, chromium and `npm ci` in viewer/
# (.ci/deps does all three); skipped with a note where one is missing.
find_program(PCAPRM_NODE node)
find_program(PCAPRM_CHROMIUM NAMES chromium chromium-browser)
# The viewer's file validation (viewer/view.js) in Node alone: no browser, no npm packages.
if(PCAPRM_NODE)
  add_test(NAME viewer_unit COMMAND ${PCAPRM_NODE} ${PROJECT_SOURCE_DIR}/viewer/test/view-test.mjs)
endif()
if(PCAPRM_NODE AND PCAPRM_CHROMIUM AND EXISTS ${PROJECT_SOURCE_DIR}/viewer/node_modules/playwright-core
   AND TARGET ${_demo})
  # One browser for the three files; the file-independent checks (malformed variants, ...) run
  # on the first.
  set(_views "")
  foreach(t t-object yellow-can t-object-mesh)
    list(APPEND _views --view ${CMAKE_BINARY_DIR}/viewer-data/${t}-view.json
                       --screenshot ${CMAKE_BINARY_DIR}/viewer-data/${t}.png)
  endforeach()
  set(_view_fixtures "viewer_file_t-object;viewer_file_yellow-can;viewer_file_t-object-mesh")
  if(TARGET pcaprm_plan) # a URDF robot: the Panda's meshes (tests/cmake/robot_tests.cmake)
    list(APPEND _views --view ${CMAKE_BINARY_DIR}/viewer-data/panda-bookshelf-view.json
                       --screenshot ${CMAKE_BINARY_DIR}/viewer-data/panda-bookshelf.png)
    list(APPEND _view_fixtures viewer_file_panda-bookshelf)
  endif()
  add_test(NAME viewer_browser
           COMMAND ${PCAPRM_NODE} ${PROJECT_SOURCE_DIR}/viewer/test/browser-test.mjs ${_views})
  set_tests_properties(viewer_browser PROPERTIES
    FIXTURES_REQUIRED "${_view_fixtures}"
    ENVIRONMENT "CHROMIUM=${PCAPRM_CHROMIUM}" TIMEOUT 300)
else()
  message(STATUS "viewer browser tests skipped: needs node (${PCAPRM_NODE}), chromium "
                 "(${PCAPRM_CHROMIUM}) and viewer/node_modules (cd viewer && npm ci)")
endif()

# The shipped task files and the documented example follow data/scene.schema.json (Debian's
# python3-jsonschema; skipped where it is missing).
execute_process(COMMAND python3 -c "import jsonschema" RESULT_VARIABLE _no_jsonschema
                OUTPUT_QUIET ERROR_QUIET)
if(_no_jsonschema EQUAL 0)
  add_test(NAME scene_files_follow_schema
           COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/cmake/check_schema.py
                   ${PROJECT_SOURCE_DIR}/data/scene.schema.json ${PROJECT_SOURCE_DIR}/data
                   ${PROJECT_SOURCE_DIR}/docs/scene-format.md)
endif()

# --verify PATH_FILE (apps/path_file.hpp; docs/errors.md rows c6-c13): a bad path file gets one
# line and exit 2; a path is certified (exit 0) or not (exit 1, the verdict and the pair named).
set(_paths ${PROJECT_SOURCE_DIR}/tests/data/paths)
set(_bookshelf ${PROJECT_SOURCE_DIR}/data/examples/panda-bookshelf.json)
pcaprm_cli_error(verify_missing pcaprm_plan "missing.txt: path file missing or not a file"
                 --scene ${_bookshelf} --verify ${_paths}/missing.txt)
pcaprm_cli_error(verify_count pcaprm_plan "panda_six_numbers.txt: line 2: expected 7 numbers, got 6"
                 --scene ${_bookshelf} --verify ${_paths}/panda_six_numbers.txt)
pcaprm_cli_error(verify_word pcaprm_plan "panda_word.txt: line 1: 'abc 0 0 0' is not a number"
                 --scene ${_bookshelf} --verify ${_paths}/panda_word.txt)
pcaprm_cli_error(verify_nan pcaprm_plan "panda_nan.txt: line 2: a number is not finite"
                 --scene ${_bookshelf} --verify ${_paths}/panda_nan.txt)
pcaprm_cli_error(verify_limits pcaprm_plan "panda_limits.txt: waypoint 0: joint 'panda_joint7' = 9.000000 is outside its limits"
                 --scene ${_bookshelf} --verify ${_paths}/panda_limits.txt)
pcaprm_cli_error(verify_empty pcaprm_plan "panda_empty.txt: the file: has no configuration"
                 --scene ${_bookshelf} --verify ${_paths}/panda_empty.txt)
pcaprm_cli_error(verify_json_count pcaprm_plan "panda_short.json: /path/0/positions: expected 7 numbers, got 2"
                 --scene ${_bookshelf} --verify ${_paths}/panda_short.json)
pcaprm_cli_error(verify_not_json pcaprm_plan "panda_not_json.json: byte 31: not valid JSON"
                 --scene ${_bookshelf} --verify ${_paths}/panda_not_json.json)
pcaprm_cli_error(verify_with_out pcaprm_plan "--verify: checks a path only; --out and --viewer-out are for planning"
                 --scene ${_bookshelf} --verify ${_paths}/panda_straight.txt --out ${CMAKE_BINARY_DIR}/verify-out.json)
pcaprm_cli_error(verify_controls_range tx90_sah_grasp "tx90_controls_range.txt: waypoint 0: controls must be in \\[0, 1\\]"
                 --task t-object --verify ${_paths}/tx90_controls_range.txt)
if(TARGET pcaprm_plan AND TARGET tx90_sah_grasp)
  # The straight line from the bookshelf's start to its goal: not certified, a collision named.
  add_test(NAME verify_straight_line_collides
           COMMAND sh -c "\"$0\" \"$@\"; echo \"exit=$?\"" $<TARGET_FILE:pcaprm_plan>
                   --scene ${_bookshelf} --verify ${_paths}/panda_straight.txt)
  set_tests_properties(verify_straight_line_collides PROPERTIES PASS_REGULAR_EXPRESSION
    "\"certified\":false[^\n]*\"detail\":\"collision in segment 0 at t = [0-9.]+: panda_[a-z0-9]+ with [A-Za-z0-9]+\"[^\n]*\"verdict\":\"collision\"[^\n]*\nexit=1\n")
  # A planned path, written and read back: certified (exit 0), for both programs.
  add_test(NAME verify_planned_path_panda
           COMMAND sh -c "\"$0\" --scene ${_bookshelf} --seed 1 --smooth 20 --out ${CMAKE_BINARY_DIR}/verify-panda.json >/dev/null && \"$0\" --scene ${_bookshelf} --verify ${CMAKE_BINARY_DIR}/verify-panda.json; echo \"exit=$?\"" $<TARGET_FILE:pcaprm_plan>)
  set_tests_properties(verify_planned_path_panda PROPERTIES PASS_REGULAR_EXPRESSION
    "\"certified\":true[^\n]*\"verdict\":\"certified\"[^\n]*\nexit=0\n")
  add_test(NAME verify_planned_path_t-object
           COMMAND sh -c "\"$0\" --task t-object --seed 2 --out ${CMAKE_BINARY_DIR}/verify-t-object.json >/dev/null && grep -q '\"certified\": true' ${CMAKE_BINARY_DIR}/verify-t-object.json && \"$0\" --task t-object --verify ${CMAKE_BINARY_DIR}/verify-t-object.json; echo \"exit=$?\"" $<TARGET_FILE:tx90_sah_grasp>)
  set_tests_properties(verify_planned_path_t-object PROPERTIES PASS_REGULAR_EXPRESSION
    "\"certified\":true[^\n]*\"verdict\":\"certified\"[^\n]*\nexit=0\n")
endif()
