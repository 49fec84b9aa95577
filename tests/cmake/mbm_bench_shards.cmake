# bench_mbm's shards merge to the unsharded run: the same records, field by field, except the
# times (run with -DBENCH=<bench_mbm> -DWORK=<folder>). pcaprm's runs only (OMPL seeds its
# generators once per process, so its runs depend on the shard). -DEXTRA: more arguments (a
# ;-list: --clearances;5,1), -DCOUNT the runs then expected, -DEXPECT what the merged table shows.
if(NOT DEFINED COUNT)
  set(COUNT 6)
endif()
if(NOT DEFINED EXPECT)
  set(EXPECT "pca-joint +3/3")
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(common --first 1 --classes table_pick,bookshelf_thin,box --planners pca-joint,gaussian-tip-lean
           --set max_samples=20000 --time 300 --quiet ${EXTRA})
foreach(run "whole|0/1" "a|0/2" "b|1/2")
  string(REPLACE "|" ";" parts "${run}")
  list(GET parts 0 name)
  list(GET parts 1 shard)
  execute_process(COMMAND ${BENCH} ${common} --shard ${shard} --json ${WORK}/${name}.json
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "bench_mbm --shard ${shard} failed (${rc}): ${err}")
  endif()
endforeach()
execute_process(COMMAND ${BENCH} --merge ${WORK}/a.json ${WORK}/b.json --json ${WORK}/merged.json
                        --csv ${WORK}/merged.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bench_mbm --merge failed (${rc}): ${err}")
endif()
if(NOT out MATCHES "${EXPECT}")
  message(FATAL_ERROR "the merged table does not show ${EXPECT}:\n${out}")
endif()
execute_process(COMMAND python3 -c [=[
import json, sys
def runs(f):
    rs = json.load(open(f))["runs"]
    for r in rs:
        for k in ("time_s", "collision_time_s", "shortcut_s", "verify_s"):
            r.pop(k)
    return rs
whole, merged = runs(sys.argv[1]), runs(sys.argv[2])
if len(whole) != int(sys.argv[3]) or whole != merged:
    sys.exit(f"{len(whole)} runs unsharded, {len(merged)} merged; they differ")
]=] ${WORK}/whole.json ${WORK}/merged.json ${COUNT} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "merged shards differ from the unsharded run: ${err}")
endif()
