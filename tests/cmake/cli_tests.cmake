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
pcaprm_cli_error(max_samples_zero ${_demo} "'0' is out of range \\[1," --max-samples 0)
pcaprm_cli_error(k_vs_too_large ${_demo} "'1000001' is out of range \\[0, 1000000\\]" --k-vs 1000001)
pcaprm_cli_error(k_both_zero ${_demo} "k_VS and k_MS must be >= 0 and not both 0" --k-vs 0 --k-ms 0)
pcaprm_cli_error(neighbors_zero ${_demo} "'0' is out of range" --neighbors 0)
pcaprm_cli_error(smooth_unbounded ${_demo} "'2147483647' is out of range \\[0, 1000000\\]" --smooth 2147483647)
pcaprm_cli_error(resolution_tiny ${_demo} "max_checks_per_motion" --resolution 1e-20 --max-samples 50)
pcaprm_cli_error(resolution_inf ${_demo} "--resolution: .inf. is not a finite number" --resolution inf)
pcaprm_cli_error(resolution_nan ${_demo} "--resolution: .nan. is not a finite number" --resolution nan)
pcaprm_cli_error(resolution_text ${_demo} "--resolution: .0.01m. is not a number" --resolution 0.01m)
pcaprm_cli_error(resolution_negative ${_demo} "resolution" --resolution -0.1)
pcaprm_cli_error(delta_r_negative ${_demo} "delta-r" --delta-r -1)
pcaprm_cli_error(half_width_zero ${_demo} "half-width-sigmas" --half-width-sigmas 0)
pcaprm_cli_error(setting_inf ${_demo} "delta_r" --set delta_r=inf)
pcaprm_cli_error(setting_unknown_value ${_demo} "baseline" --set baseline=sideways)
pcaprm_cli_error(task_unknown ${_demo} "--task" --task shelf-of-doom)
pcaprm_cli_error(profile_unknown ${_demo} "--profile" --profile fast)
pcaprm_cli_error(out_folder_missing ${_demo} "folder [^ ]*no_such_folder does not exist"
                 --out ${CMAKE_BINARY_DIR}/no_such_folder/path.json)
# The missing folder is found before planning: no status line is printed.
if(TEST cli_out_folder_missing)
  set_tests_properties(cli_out_folder_missing PROPERTIES FAIL_REGULAR_EXPRESSION "status:")
endif()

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
