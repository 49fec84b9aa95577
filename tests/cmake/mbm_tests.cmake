# MotionBenchMaker problems (docs/mbm.md): the converter data/tools/mbm_to_scene.py reproduces the
# shipped scene files and refuses each bad input of docs/errors.md ("MotionBenchMaker converter")
# with one line and exit code 2, writing nothing; pcaprm_plan plans the first shipped problem of
# each class. Included from the top-level CMakeLists.txt after robot_tests.cmake.
set(_src ${PROJECT_SOURCE_DIR})
set(_mbm_tool ${_src}/data/tools/mbm_to_scene.py)
set(_mbm_run ${_src}/tests/cmake/mbm_run_converter.cmake)
set(_mbm_good ${_src}/tests/data/mbm/cage_panda)
set(_mbm_bad ${_src}/tests/data/mbm/bad)
set(_mbm_robot ${_src}/data/robots/panda)
# Another robot: the Panda renamed and re-rooted (docs/mbm.md, "Another robot").
set(_mbm_renamed ${_src}/tests/data/urdf/renamed_panda/renamed_panda)
set(_mbm_renamed_args "--urdf^${_mbm_renamed}.urdf^--srdf^${_mbm_renamed}.srdf")

# The converter needs python3 with PyYAML (Debian: python3-yaml, in .ci/deps).
execute_process(COMMAND python3 -c "import yaml" RESULT_VARIABLE _mbm_no_yaml OUTPUT_QUIET ERROR_QUIET)
if(NOT _mbm_no_yaml EQUAL 0)
  message(STATUS "MotionBenchMaker converter tests skipped: needs python3 with PyYAML "
                 "(Debian: python3-yaml)")
else()
  # It compiles (without writing __pycache__ into the source tree).
  add_test(NAME mbm_converter_compiles
           COMMAND python3 -c "import sys; compile(open(sys.argv[1]).read(), sys.argv[1], 'exec')"
                   ${_mbm_tool})

  # (a) One problem's original YAML gives the shipped file, byte for byte: as two files, as its
  # class folder, and from an archive made of it.
  add_test(NAME mbm_convert_reproduces_shipped
           COMMAND ${CMAKE_COMMAND} -DTOOL=${_mbm_tool} -DWORK=${CMAKE_BINARY_DIR}/mbm/reproduce
                   -DROBOT=${_mbm_robot}
                   "-DARGS=${_mbm_good}/scene0001.yaml;${_mbm_good}/request0001.yaml"
                   -DCOMPARE=${_src}/data/mbm/panda -DCOUNT=1 -P ${_mbm_run})
  add_test(NAME mbm_convert_folder_reproduces_shipped
           COMMAND ${CMAKE_COMMAND} -DTOOL=${_mbm_tool} -DWORK=${CMAKE_BINARY_DIR}/mbm/folder
                   -DROBOT=${_mbm_robot} -DARGS=${_mbm_good}
                   -DCOMPARE=${_src}/data/mbm/panda -DCOUNT=1 -P ${_mbm_run})
  add_test(NAME mbm_convert_tarball_reproduces_shipped
           COMMAND ${CMAKE_COMMAND} -DTOOL=${_mbm_tool} -DWORK=${CMAKE_BINARY_DIR}/mbm/tarball
                   -DROBOT=${_mbm_robot} -DSETUP=tarball -DPROBLEM=${_mbm_good}
                   "-DARGS=--problems;${CMAKE_BINARY_DIR}/mbm/tarball/problems.tar.bz2"
                   -DCOMPARE=${_src}/data/mbm/panda -DCOUNT=1 -P ${_mbm_run})
  # Three problems' original YAML (cage, table_pick, bookshelf_thin 0001), as three class
  # folders, give the three shipped files byte for byte.
  add_test(NAME mbm_convert_three_classes_reproduce_shipped
           COMMAND ${CMAKE_COMMAND} -DTOOL=${_mbm_tool} -DWORK=${CMAKE_BINARY_DIR}/mbm/three
                   -DROBOT=${_mbm_robot}
                   "-DARGS=${_mbm_good};${_src}/tests/data/mbm/table_pick_panda;${_src}/tests/data/mbm/bookshelf_thin_panda"
                   -DCOMPARE=${_src}/data/mbm/panda -DCOUNT=3 -P ${_mbm_run})
  # The allowed collision matrix (tests/data/mbm/acm: a scene made for it): the pairs that
  # matter, in the expected file; two unknown names skipped with one warning line.
  add_test(NAME mbm_convert_allowed_collisions
           COMMAND ${CMAKE_COMMAND} -DTOOL=${_mbm_tool} -DWORK=${CMAKE_BINARY_DIR}/mbm/acm
                   -DROBOT=${_mbm_robot}
                   "-DARGS=${_src}/tests/data/mbm/acm/acm_panda;--source;a scene made for the converter's tests ({class} {number}), not from MotionBenchMaker"
                   -DCOMPARE=${_src}/tests/data/mbm/acm/expected -DCOUNT=1
                   "-DEXPECT_WARNING=acm_panda/scene0001.yaml: warning: /allowed_collision_matrix: 2 names neither a link of the URDF nor an obstacle of the scene, skipped: octomap, ghost$"
                   -P ${_mbm_run})
  # The renamed, re-rooted Panda (tests/data/urdf/renamed_panda, as --robot-dir) plans its SRDF
  # groups "gripper" (<joint> and <link> entries) and "arm" (a <chain>): the group's joints in
  # the URDF's order, the others held at the start's values or MoveIt's default (0), frames by
  # its root link arm_base (tests/data/mbm/renamed: problems made for it).
  add_test(NAME mbm_convert_renamed_robot_groups
           COMMAND ${CMAKE_COMMAND} -DTOOL=${_mbm_tool} -DWORK=${CMAKE_BINARY_DIR}/mbm/renamed_groups
                   -DROBOT=${_src}/tests/data/urdf/renamed_panda -DROBOT_LINK=renamed_panda
                   "-DARGS=${_src}/tests/data/mbm/renamed/joints_arm;--source;a problem made for the converter's tests ({class} {number}), not from MotionBenchMaker"
                   -DCOMPARE=${_src}/tests/data/mbm/renamed/expected -DCOUNT=2 -P ${_mbm_run})
  # VAMP's archive itself (shipped as data/mbm/problems.tar.bz2 since issue 29:
  # -DPCAPRM_MBM_TARBALL=data/mbm/problems.tar.bz2) gives the 21 shipped files.
  set(PCAPRM_MBM_TARBALL "" CACHE FILEPATH
      "VAMP's resources/panda/problems.tar.bz2, to check data/mbm/panda against (optional)")
  if(PCAPRM_MBM_TARBALL)
    add_test(NAME mbm_convert_vamp_archive_reproduces_shipped
             COMMAND ${CMAKE_COMMAND} -DTOOL=${_mbm_tool} -DWORK=${CMAKE_BINARY_DIR}/mbm/vamp
                     -DROBOT=${_mbm_robot}
                     "-DARGS=--problems;${PCAPRM_MBM_TARBALL};--first;3"
                     -DCOMPARE=${_src}/data/mbm/panda -DCOUNT=21 -P ${_mbm_run})
  endif()

  # (b) Bad inputs: tests/data/mbm/bad/<case>_panda/ (scene0001.yaml + request0001.yaml).
  foreach(case
      "truncated|truncated_panda/scene0001.yaml:7: not valid YAML: did not find expected node content"
      "empty|empty_panda/scene0001.yaml: /: expected a YAML mapping \\(a MoveIt message\\), got an empty file"
      "not_mapping|not_mapping_panda/scene0001.yaml: /: expected a YAML mapping \\(a MoveIt message\\), got list"
      "deep|deep_panda/scene0001.yaml:1: not valid YAML for a MoveIt message: nested deeper than 100 levels"
      "duplicate_key|duplicate_key_panda/scene0001.yaml:4: not valid YAML: duplicate key 'id'"
      "orphan_scene|orphan_scene_panda/scene0001.yaml: scene without its request \\(request0001.yaml missing\\)"
      "orphan_request|orphan_request_panda/request0001.yaml: request without its scene \\(scene0001.yaml missing\\)"
      "missing_world|missing_world_panda/scene0001.yaml: /: missing field 'world'"
      "unknown_type|unknown_type_panda/scene0001.yaml: /world/collision_objects/0/primitives/0/type: unknown primitive type 'cone' \\(box, cylinder, sphere\\)"
      "mesh|mesh_panda/scene0001.yaml: /world/collision_objects/0/primitives/0/type: meshes are not converted"
      "bad_dimensions|bad_dimensions_panda/scene0001.yaml: /world/collision_objects/0/primitives/0/dimensions/1: must be > 0, got -0.5"
      "zero_quaternion|zero_quaternion_panda/scene0001.yaml: /world/collision_objects/0/primitive_poses/0/orientation: must not be zero"
      "nan_position|nan_position_panda/scene0001.yaml: /world/collision_objects/0/primitive_poses/0/position/1: must be a finite number, got nan"
      "huge_number|huge_number_panda/scene0001.yaml: /world/collision_objects/0/primitive_poses/0/position/1: must be a finite number, got inf"
      "frame|frame_panda/scene0001.yaml: /world/collision_objects/0/header/frame_id: frame 'panda_hand' is not the world"
      "duplicate_id|duplicate_id_panda/scene0001.yaml: /world/collision_objects/1/id: duplicate obstacle name 'table'"
      "unknown_joint|unknown_joint_panda/request0001.yaml: /goal_constraints/0/joint_constraints/6/joint_name: unknown joint 'panda_joint9' \\(the URDF's panda_arm joints: panda_joint1, "
      "missing_joint|missing_joint_panda/request0001.yaml: /goal_constraints/0/joint_constraints: missing joint 'panda_joint7'"
      "goal_out_of_limits|goal_out_of_limits_panda/request0001.yaml: /goal_constraints/0/joint_constraints/3/position: panda_joint4 = 0.2 is outside the URDF's limits \\[-3.1416, 0.0873\\]"
      "start_out_of_limits|start_out_of_limits_panda/request0001.yaml: /start_state/joint_state/position/6: panda_joint7 = 3.0 is outside the URDF's limits \\[-2.9671, 2.9671\\]"
      "finger|finger_panda/request0001.yaml: /start_state/joint_state/position/7: panda_finger_joint1 = 0.04, but the URDF fixes this joint at 0.065"
      "pose_goal|pose_goal_panda/request0001.yaml: /goal_constraints/0/position_constraints: only joint goals are converted"
      "mixed|mixed_panda/scene0002.yaml: /world/collision_objects/0/primitives/0/type: unknown primitive type 'cone'"
      "unknown_group|unknown_group_panda/request0001.yaml: /group_name: group 'manipulator' is not a group of the robot \\(the SRDF's groups: panda_arm, hand, panda_arm_hand\\)$"
      "group_no_joint|group_no_joint_panda/request0001.yaml: /group_name: group 'hand' has no movable joint"
      "acm_asymmetric|acm_asymmetric_panda/scene0001.yaml: /allowed_collision_matrix/entry_values/1/0: \\(table, panda_hand\\) is false, but \\(panda_hand, table\\) at /allowed_collision_matrix/entry_values/0/1 is true \\(the matrix must be symmetric\\)")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 regex)
    add_test(NAME mbm_bad_${name}
             COMMAND ${CMAKE_COMMAND} -DTOOL=${_mbm_tool} -DWORK=${CMAKE_BINARY_DIR}/mbm/bad_${name}
                     -DARGS=${_mbm_bad}/${name}_panda "-DEXPECT_ERROR=${regex}" -P ${_mbm_run})
  endforeach()

  # Bad inputs made at test time: name|SETUP|arguments, separated by ^ (@W@ = the test's
  # folder)|regex.
  foreach(case
      "fifo|fifo|@W@/fifo_panda|fifo_panda/scene0001.yaml: not a regular file \\(a FIFO\\)"
      "fifo_named|fifo|@W@/fifo_panda/scene0001.yaml^@W@/fifo_panda/request0001.yaml|fifo_panda/scene0001.yaml: not a regular file \\(a FIFO\\)"
      "folder_as_file|dir|@W@/dir_panda|dir_panda/scene0001.yaml: not a regular file \\(a folder\\)"
      "device|none|/dev/null|/dev/null: not a regular file \\(a character device\\)"
      "too_big|big|@W@/big_panda|big_panda/scene0001.yaml: 17825792 bytes, above the 16777216 byte limit"
      "empty_folder|empty|@W@/empty_panda|empty_panda: no problem files"
      "no_class_folder|plain|@W@/plain/scene0001.yaml^@W@/plain/request0001.yaml|plain/scene0001.yaml: cannot tell the problem's class: the folder must be named <class>_<robot>"
      "not_tarball|none|--problems^${_mbm_good}/scene0001.yaml|scene0001.yaml: not a readable tar archive \\(not a tar file"
      "truncated_tarball|truncated_tarball|--problems^@W@/problems.tar.bz2|problems.tar.bz2: not a readable tar archive \\("
      "tar_symlink|tar_symlink|--problems^@W@/problems.tar|problems.tar:problems/cage_panda/scene0001.yaml: not a regular file \\(a symbolic link in the archive\\)"
      "unknown_class|tarball|--problems^@W@/problems.tar.bz2^--classes^boxes|--classes: no problems of class 'boxes' \\(found: cage\\)"
      "first_zero|none|${_mbm_good}^--first^0|--first: must be >= 1, got 0"
      "given_twice|none|${_mbm_good}^${_mbm_good}/scene0001.yaml|cage_panda/scene0001.yaml: cage problem 0001 given twice"
      "nothing|none||mbm_to_scene.py: nothing to convert"
      "robot_bad_limit|none|${_mbm_good}^--robot-dir^${_mbm_bad}/robot_bad_limit|robot_bad_limit/panda.urdf: <joint name=\"panda_joint1\"> <limit lower>: expected 1 finite number, got 'abc'"
      "robot_no_chain|none|${_mbm_good}^--robot-dir^${_mbm_bad}/robot_no_chain|robot_no_chain/panda.urdf: no chain of joints from panda_link0 to panda_link8 \\(the group panda_arm\\)"
      "robot_malformed|none|${_mbm_good}^--robot-dir^${_mbm_bad}/robot_malformed|robot_malformed/panda.urdf:4: malformed XML"
      "robot_dir_missing|none|${_mbm_good}^--robot-dir^@W@/nowhere|nowhere: --robot-dir: the folder does not exist$"
      "robot_dir_two_urdf|none|${_mbm_good}^--robot-dir^${_src}/tests/data/urdf|tests/data/urdf: --robot-dir: [0-9]+ .urdf files \\("
      "robot_dir_no_urdf|none|${_mbm_good}^--robot-dir^${_src}/tests/data/mbm|tests/data/mbm: --robot-dir: no .urdf file \\(the folder must hold one .urdf and one .srdf"
      "urdf_without_srdf|none|${_mbm_good}^--urdf^${_mbm_renamed}.urdf|mbm_to_scene.py: --urdf without --srdf \\(give both, or --robot-dir DIR\\)$"
      "srdf_without_urdf|none|${_mbm_good}^--srdf^${_mbm_renamed}.srdf|mbm_to_scene.py: --srdf without --urdf \\(give both, or --robot-dir DIR\\)$"
      "robot_dir_and_urdf|none|${_mbm_good}^--robot-dir^${_mbm_robot}^${_mbm_renamed_args}|mbm_to_scene.py: --robot-dir with --urdf/--srdf \\(give one or the other\\)$"
      "robot_model_name|none|${_mbm_good}^${_mbm_renamed_args}|cage_panda/scene0001.yaml: /robot_model_name: robot 'panda' is not the renamed_panda \\(the URDF's <robot name>\\)$"
      "frame_renamed_robot|none|${_mbm_bad}/frame_panda^${_mbm_renamed_args}|frame_panda/scene0001.yaml: /world/collision_objects/0/header/frame_id: frame 'panda_hand' is not the world \\('', 'world' or the robot base 'arm_base', at the world origin\\)$"
      "held_out_of_limits|none|${_mbm_bad}/held_out_of_limits_arm^${_mbm_renamed_args}|held_out_of_limits_arm/request0001.yaml: /start_state/joint_state/position/8: arm_finger_joint2 = 0.09 is outside the URDF's limits \\[0.0, 0.08\\]$")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 setup)
    list(GET parts 2 args)
    list(GET parts 3 regex)
    set(_mbm_w ${CMAKE_BINARY_DIR}/mbm/bad_${name})
    string(REPLACE "@W@" "${_mbm_w}" args "${args}")
    string(REPLACE "^" ";" args "${args}")
    add_test(NAME mbm_bad_${name}
             COMMAND ${CMAKE_COMMAND} -DTOOL=${_mbm_tool} -DWORK=${_mbm_w} -DSETUP=${setup}
                     -DPROBLEM=${_mbm_good} "-DARGS=${args}" "-DEXPECT_ERROR=${regex}" -P ${_mbm_run})
  endforeach()
  # The output folder must exist (not created: a typo would scatter files).
  add_test(NAME mbm_bad_out_missing
           COMMAND sh -c "python3 \"$0\" \"$1\" --out \"$2\" 2>&1; echo \"exit=$?\""
                   ${_mbm_tool} ${_mbm_good} ${CMAKE_BINARY_DIR}/mbm/no/such/folder)
  set_tests_properties(mbm_bad_out_missing PROPERTIES PASS_REGULAR_EXPRESSION
                       "no/such/folder: --out: the folder does not exist\nexit=2\n")
endif()

# (e) Another robot: the renamed, re-rooted Panda's copies of three problems convert (the group
# from group_name, the finger joints held at the start's values, the frames by the new root) and
# plan exactly the Panda's run of the originals (tests/cmake/mbm_renamed_robot.cmake).
if(TARGET pcaprm_plan AND _mbm_no_yaml EQUAL 0)
  foreach(cls cage table_pick bookshelf_thin)
    add_test(NAME mbm_renamed_robot_plans_like_panda_${cls}-0001
             COMMAND ${CMAKE_COMMAND} -DTOOL=${_mbm_tool} -DPLAN=$<TARGET_FILE:pcaprm_plan>
                     -DPROBLEM=${_src}/tests/data/mbm/${cls}_panda -DNUMBER=0001
                     -DROBOT=${_mbm_robot} -DURDF=${_mbm_renamed}.urdf -DSRDF=${_mbm_renamed}.srdf
                     -DWORK=${CMAKE_BINARY_DIR}/mbm/renamed_${cls}
                     -P ${_src}/tests/cmake/mbm_renamed_robot.cmake)
    set_tests_properties(mbm_renamed_robot_plans_like_panda_${cls}-0001 PROPERTIES TIMEOUT 300)
  endforeach()
  # The two group problems above, converted with --urdf/--srdf, plan and verify: the loader
  # takes the group, the held joints ("fixed") and the frames as written.
  set(_mbm_w ${CMAKE_BINARY_DIR}/mbm/renamed_groups_plan)
  add_test(NAME mbm_renamed_robot_groups_plan
           COMMAND sh -c "rm -rf \"$3\" && mkdir -p \"$3\" && python3 \"$0\" \"$1\" --urdf \"$2.urdf\" --srdf \"$2.srdf\" --out \"$3\" && \"$4\" --scene \"$3/joints-0001.json\" --seed 1 && \"$4\" --scene \"$3/joints-0002.json\" --seed 1"
                   ${_mbm_tool} ${_src}/tests/data/mbm/renamed/joints_arm ${_mbm_renamed} ${_mbm_w}
                   $<TARGET_FILE:pcaprm_plan>)
  set_tests_properties(mbm_renamed_robot_groups_plan PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
    "robot renamed_panda: 2 joints, [^\n]*\n.*\"robot\":\"renamed_panda\",[^\n]*\"solved\":true,[^\n]*\"task\":\"joints-0001\",[^\n]*\"verified\":true.*robot renamed_panda: 7 joints, [^\n]*\n.*\"solved\":true,[^\n]*\"task\":\"joints-0002\",[^\n]*\"verified\":true")
endif()

# (c) pcaprm_plan plans the first shipped problem of each class (each well under 3 s here:
# docs/mbm.md) and verifies the path.
if(TARGET pcaprm_plan)
  foreach(cls bookshelf_small bookshelf_tall bookshelf_thin box cage table_pick table_under_pick)
    add_test(NAME mbm_plan_${cls}-0001
             COMMAND pcaprm_plan --scene ${_src}/data/mbm/panda/${cls}-0001.json --seed 1
                     --set max_samples=20000)
    set_tests_properties(mbm_plan_${cls}-0001 PROPERTIES
      PASS_REGULAR_EXPRESSION "\"solved\":true.*\"task\":\"${cls}-0001\".*\"verified\":true"
      TIMEOUT 120)
  endforeach()
endif()

# (d) bench_mbm (benchmarks/mbm.cpp, docs/mbm.md): the 21 shipped problems with pcaprm (every path
# re-checked) and OMPL's RRTConnect on the same checker; shards merge to the unsharded records;
# bad arguments are one line and exit code 2; refused problems are records with their reason.
if(TARGET bench_mbm)
  # pcaprm's runs are deterministic under a sample budget (the time budget is only a guard here:
  # a loaded CI machine must not change the outcome); OMPL's RRTConnect runs on two problems.
  add_test(NAME bench_mbm_shipped
           COMMAND bench_mbm --planners pca-joint --set max_samples=40000 --time 300 --threads 2
                   --quiet --json ${CMAKE_BINARY_DIR}/mbm/bench_shipped.json)
  set_tests_properties(bench_mbm_shipped PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION
    "21 problems.*\nall\n.*\npca-joint +21/21.*pcaprm's best configuration per class: 21 of 21 solved and verified")
  add_test(NAME bench_mbm_ompl_side_by_side
           COMMAND bench_mbm --planners pca-joint,ompl-rrtconnect --classes table_pick,bookshelf_thin
                   --first 1 --set max_samples=40000 --time 30 --quiet)
  set_tests_properties(bench_mbm_ompl_side_by_side PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
    "\nall\n[^\n]*\npca-joint +2/2 [^\n]*\nompl-rrtconnect +[0-9]/2 .*\ntable_pick +pca-joint +1/1 [^\n]* ompl-rrtconnect +[01]/1 ")
  add_test(NAME bench_mbm_shards_merge
           COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:bench_mbm>
                   -DWORK=${CMAKE_BINARY_DIR}/mbm/shards -P ${_src}/tests/cmake/mbm_bench_shards.cmake)
  set_tests_properties(bench_mbm_shards_merge PROPERTIES TIMEOUT 300)
  # Every file of a folder of bad scenes is refused with its reason, counted, and named.
  add_test(NAME bench_mbm_refused_problems_are_counted
           COMMAND bench_mbm --problems ${_src}/tests/data/bad_scenes --planners pca-joint --quiet)
  set_tests_properties(bench_mbm_refused_problems_are_counted PROPERTIES PASS_REGULAR_EXPRESSION
    "pca-joint +0/[1-9][0-9]* .*[1-9][0-9]* runs refused.*urdf_start_in_collision: [^\n]*urdf_start_in_collision.json: /query/init: in collision: robot body '[^']+' with obstacle '[^']+'")
  # Another robot's MotionBenchMaker problems, converted with --robot-dir (the renamed Panda's
  # class folder joints_arm: no <class>_panda folder).
  add_test(NAME bench_mbm_another_robot
           COMMAND bench_mbm --problems ${_src}/tests/data/mbm/renamed
                   --robot-dir ${_src}/tests/data/urdf/renamed_panda --planners pca-joint --quiet)
  set_tests_properties(bench_mbm_another_robot PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
    "\njoints +pca-joint +2/2 .*2 of 2 solved and verified")
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/mbm/empty)
  foreach(case
      "empty_folder|--problems^${CMAKE_BINARY_DIR}/mbm/empty|error: --problems [^\n]*/mbm/empty: no problems \\(no scene files"
      "missing_folder|--problems^${CMAKE_BINARY_DIR}/mbm/no-such|error: --problems [^\n]*no-such: no such file or folder"
      "unknown_class|--classes^kitchen|error: --classes: no problems of class 'kitchen' in [^\n]* \\(its classes: bookshelf_small, "
      "unknown_planner|--planners^pca-joint,rrt|error: --planners: unknown planner 'rrt' \\(known: pca-joint, "
      "bad_setting|--set^k_vs=-1|error: [^\n]*k_vs"
      "verify_coarser|--verify-resolution^0.1|error: --verify-resolution must not be coarser than --resolution"
      "bad_time|--time^0|--time: '0' must be > 0\nRun with --help for more information."
      "bad_shard|--shard^2/2|error: --shard i/N needs 0 <= i < N"
      "robot_dir_with_scenes|--robot-dir^${_src}/tests/data/urdf/renamed_panda|error: --robot-dir: [^\n]* holds scene files, which name their robot; --robot-dir is for MotionBenchMaker problems to convert")
    string(REPLACE "|" ";" parts "${case}")
    list(GET parts 0 name)
    list(GET parts 1 args)
    list(GET parts 2 regex)
    string(REPLACE "^" ";" args "${args}")
    add_test(NAME bench_mbm_bad_${name}
             COMMAND sh -c "\"$0\" --json ${CMAKE_BINARY_DIR}/mbm/bad_${name}.json \"$@\" 2>&1; echo \"exit=$?\"; test -e ${CMAKE_BINARY_DIR}/mbm/bad_${name}.json && echo written"
                     $<TARGET_FILE:bench_mbm> ${args})
    set_tests_properties(bench_mbm_bad_${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "${regex}[^\n]*\nexit=2\n$" FAIL_REGULAR_EXPRESSION "written")
  endforeach()
endif()
