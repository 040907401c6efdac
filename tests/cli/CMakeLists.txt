# Command-line behaviour of the `hbf` executable: exit codes and messages (docs/cli.md).
# hbf_add_cli_test(<name> EXIT <code> [STDOUT <regex>] [STDERR <regex>] ARGS <args...>
#                  [PREFIX <p>] [LABELS <labels...>]): the test <p>_<name> (default cli_<name>).
function(hbf_add_cli_test name)
  cmake_parse_arguments(T "" "EXIT;STDOUT;STDERR;PREFIX" "ARGS;LABELS" ${ARGN})
  if(NOT T_PREFIX)
    set(T_PREFIX cli)
  endif()
  if(NOT T_LABELS)
    set(T_LABELS cli)
  endif()
  add_test(NAME ${T_PREFIX}_${name}
           COMMAND ${CMAKE_COMMAND}
             -DHBF=$<TARGET_FILE:hbf> "-DARGS=${T_ARGS}" -DEXPECT_EXIT=${T_EXIT}
             "-DEXPECT_STDOUT=${T_STDOUT}" "-DEXPECT_STDERR=${T_STDERR}"
             -DWORKDIR=${PROJECT_SOURCE_DIR}
             -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run_cli.cmake)
  # Headless commands never need a display: run them with none.
  set_tests_properties(${T_PREFIX}_${name} PROPERTIES LABELS "${T_LABELS}"
                       ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=;QT_QPA_PLATFORM=")
endfunction()

hbf_add_cli_test(help EXIT 0 STDOUT "Usage: hbf \\[COMMAND\\].*Exit codes" ARGS --help)
hbf_add_cli_test(version EXIT 0 STDOUT "^hbf [0-9]+\\.[0-9]+\\.[0-9]+" ARGS --version)
hbf_add_cli_test(unknown_option EXIT 2 STDERR "unknown option '--frobnicate'" ARGS --frobnicate)
hbf_add_cli_test(help_unknown_command EXIT 2 STDERR "unknown command 'frob'" ARGS help frob)
if(HBF_BUILD_GUI)
  hbf_add_cli_test(gui_help EXIT 0 STDOUT "Open the HBF Workbench window" ARGS gui --help)
  hbf_add_cli_test(gui_missing_file EXIT 2 STDERR "no-such-scene.json: no such file" ARGS gui no-such-scene.json)
endif()
if(HBF_BUILD_GUI)
  hbf_add_cli_test(gui_without_display EXIT 2 STDERR "no display" ARGS gui)
endif()
hbf_add_cli_test(plan_blocksworld_json EXIT 0 STDOUT "\"length\":10.*\"seed\":1.*\"status\":\"solved\".*\"visited\":6" ARGS plan scenes/blocksworld/restack-10-5.json --heuristic ff --seed 1 --json)
hbf_add_cli_test(plan_blocksworld_summary EXIT 0 STDOUT "^solved: 8 actions" ARGS plan scenes/blocksworld/sussman.json)
hbf_add_cli_test(plan_blocksworld_hill_zero EXIT 0 STDOUT "^solved: 10 actions" ARGS plan scenes/blocksworld/restack-10-5.json --search hill --heuristic zero)
hbf_add_cli_test(plan_iteration_budget EXIT 1 STDOUT "^timeout: 0 actions" ARGS plan scenes/blocksworld/restack-10-5.json --max-iterations 2)
hbf_add_cli_test(plan_missing_file EXIT 2 STDERR "no-such-problem\\.json: cannot open: no such file" ARGS plan no-such-problem.json)
# Numeric options (cli::numberOption): one message form, "--NAME: 'VALUE' is not WHAT", exit 2.
hbf_add_cli_test(plan_bad_seed EXIT 2 STDERR "hbf plan: --seed: 'x' is not a non-negative integer" ARGS plan scenes/blocksworld/sussman.json --seed x)
hbf_add_cli_test(plan_nan_timeout EXIT 2 STDERR "hbf plan: --timeout: 'nan' is not a positive number of seconds" ARGS plan scenes/blocksworld/sussman.json --timeout nan)
hbf_add_cli_test(plan_inf_timeout EXIT 2 STDERR "hbf plan: --timeout: 'inf' is not a positive number of seconds" ARGS plan scenes/blocksworld/sussman.json --timeout inf)
if(HBF_BUILD_GUI)
  hbf_add_cli_test(render_nan_at EXIT 2 STDERR "hbf render: --at: 'nan' is not a time in seconds" ARGS render scenes/examples/push_cabinet.json --out render-nan --at nan)
endif()
hbf_add_cli_test(plan_bad_timeout EXIT 2 STDERR "hbf plan: --timeout: '0' is not a positive number of seconds" ARGS plan scenes/blocksworld/sussman.json --timeout 0)
hbf_add_cli_test(plan_bad_max_iterations EXIT 2 STDERR "hbf plan: --max-iterations: '-3' is not a non-negative integer" ARGS plan scenes/blocksworld/sussman.json --max-iterations -3)
hbf_add_cli_test(bench_bad_trials EXIT 2 STDERR "hbf bench: --trials: '0' is not a positive integer" ARGS bench scenes/blocksworld/sussman.json --trials 0)
hbf_add_cli_test(bench_bad_jobs EXIT 2 STDERR "hbf bench: --jobs: '999' is not an integer from 1 to 256" ARGS bench scenes/blocksworld/sussman.json --jobs 999)
hbf_add_cli_test(plan_syntax_error EXIT 2 STDERR "syntax-error\\.json:4:3: initial\\[0\\]: malformed JSON: expected ','" ARGS plan tests/data/blocksworld/syntax-error.json)
hbf_add_cli_test(plan_bad_field EXIT 2 STDERR "bad-block-name\\.json:1:[0-9]+: initial\\[1\\]\\[1\\]: a block name must be a string" ARGS plan tests/data/blocksworld/bad-block-name.json)
hbf_add_cli_test(plan_unknown_kind EXIT 2 STDERR "unknown-kind\\.json:1:10: kind: unknown kind 'warehouse' \\(expected 'tabletop' or 'blocksworld'\\)" ARGS plan tests/data/blocksworld/unknown-kind.json)
hbf_add_cli_test(plan_bad_heuristic EXIT 2 STDERR "unknown heuristic 'fast'" ARGS plan scenes/blocksworld/sussman.json --heuristic fast)

# hbf validate (scene helper): every shipped problem file is valid; every file of the invalid-input
# corpus (tests/data/scenes/invalid, one per loader rule) gives its own error, at its line, and exit 2.
hbf_add_cli_test(validate_help EXIT 0 STDOUT "Check scene or problem files" ARGS validate --help)
hbf_add_cli_test(validate_no_file EXIT 2 STDERR "expected a FILE" ARGS validate)
hbf_add_cli_test(validate_default_scene EXIT 0
  STDOUT "^scenes/examples/push_cabinet\\.json: OK: tabletop scene \"Push A into the yellow cabinet\": robot pusher \\(2 joints\\), 4 fixtures, 1 region, 2 objects, 1 goal constraint\n$"
  ARGS validate scenes/examples/push_cabinet.json)
file(GLOB_RECURSE HBF_SHIPPED_SCENES RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scenes/*.json)
list(SORT HBF_SHIPPED_SCENES)
hbf_add_cli_test(validate_all_shipped_scenes EXIT 0 STDOUT "sussman\\.json: OK: blocksworld problem.*push_cabinet\\.json: OK: tabletop scene.*p6_separate\\.json: OK: tabletop scene"
  ARGS validate ${HBF_SHIPPED_SCENES})
# (not anchored: minimal.json's initial-state warning comes first on stderr)
hbf_add_cli_test(validate_one_bad_among_good EXIT 2 STDOUT "minimal\\.json: OK" STDERR "hbf validate: [^\n]*nan\\.json:14:"
  ARGS validate tests/data/scenes/valid/minimal.json tests/data/scenes/invalid/nan.json)
hbf_add_cli_test(validate_missing_file EXIT 2 STDERR "no-such-scene\\.json: cannot open: no such file" ARGS validate no-such-scene.json)
hbf_add_cli_test(validate_invalid_malformed_json EXIT 2 STDERR "malformed_json\\.json:3:3: .*malformed JSON: expected ',' or '}' after an object member"
  ARGS validate tests/data/scenes/invalid/malformed_json.json)
hbf_add_cli_test(validate_invalid_trailing_comma EXIT 2 STDERR "trailing_comma\\.json:17:72: goal\\[1\\]: .*trailing comma"
  ARGS validate tests/data/scenes/invalid/trailing_comma.json)
hbf_add_cli_test(validate_invalid_unknown_key EXIT 2 STDERR "unknown_key\\.json:14:105: objects\\[1\\]\\.colr: .*unknown key 'colr' \\(did you mean 'color'\\?\\)"
  ARGS validate tests/data/scenes/invalid/unknown_key.json)
hbf_add_cli_test(validate_invalid_missing_field EXIT 2 STDERR "missing_field\\.json:14:5: objects\\[1\\]: .*missing required field 'pose'"
  ARGS validate tests/data/scenes/invalid/missing_field.json)
hbf_add_cli_test(validate_invalid_wrong_type EXIT 2 STDERR "wrong_type\\.json:4:44: robot\\.initial: .*must be an array of joint values, got a string"
  ARGS validate tests/data/scenes/invalid/wrong_type.json)
hbf_add_cli_test(validate_invalid_nan EXIT 2 STDERR "nan\\.json:14:88: objects\\[1\\]\\.pose\\.xyz\\[0\\]: .*'NaN' is not a JSON number: JSON has no NaN or Infinity"
  ARGS validate tests/data/scenes/invalid/nan.json)
hbf_add_cli_test(validate_invalid_infinity EXIT 2 STDERR "infinity\\.json:14:93: objects\\[1\\]\\.pose\\.xyz\\[1\\]: .*'-Infinity' is not a JSON number"
  ARGS validate tests/data/scenes/invalid/infinity.json)
hbf_add_cli_test(validate_invalid_overflow EXIT 2 STDERR "overflow\\.json:14:96: objects\\[1\\]\\.pose\\.xyz\\[2\\]: .*number 1e999 is too large for a double \\(overflows to infinity\\)"
  ARGS validate tests/data/scenes/invalid/overflow.json)
hbf_add_cli_test(validate_invalid_negative_size EXIT 2 STDERR "negative_size\\.json:15:57: objects\\[2\\]\\.shape\\.size\\[1\\]: .*must be positive, got -0\\.1"
  ARGS validate tests/data/scenes/invalid/negative_size.json)
hbf_add_cli_test(validate_invalid_zero_size EXIT 2 STDERR "zero_size\\.json:6:75: fixtures\\[0\\]\\.shape\\.size\\[1\\]: .*must be positive, got 0"
  ARGS validate tests/data/scenes/invalid/zero_size.json)
hbf_add_cli_test(validate_invalid_nan_size EXIT 2 STDERR "nan_size\\.json:6:75: fixtures\\[0\\]\\.shape\\.size\\[1\\]: .*'nan' is not a JSON number"
  ARGS validate tests/data/scenes/invalid/nan_size.json)
hbf_add_cli_test(validate_invalid_huge_extent EXIT 2 STDERR "huge_extent\\.json:14:88: objects\\[1\\]\\.pose\\.xyz\\[0\\]: .*must be within "
  ARGS validate tests/data/scenes/invalid/huge_extent.json)
hbf_add_cli_test(validate_invalid_huge_size EXIT 2 STDERR "huge_size\\.json:6:75: fixtures\\[0\\]\\.shape\\.size\\[1\\]: .*must be at most 1000 m, got 2000"
  ARGS validate tests/data/scenes/invalid/huge_size.json)
hbf_add_cli_test(validate_invalid_zero_quaternion EXIT 2 STDERR "zero_quaternion\\.json:14:112: objects\\[1\\]\\.pose\\.quat: .*zero quaternion"
  ARGS validate tests/data/scenes/invalid/zero_quaternion.json)
hbf_add_cli_test(validate_invalid_duplicate_id EXIT 2 STDERR "duplicate_id\\.json:15:12: objects\\[2\\]\\.id: .*duplicate id 'A' \\(already used by objects\\[0\\] at line 13\\)"
  ARGS validate tests/data/scenes/invalid/duplicate_id.json)
hbf_add_cli_test(validate_invalid_duplicate_id_across_kinds EXIT 2 STDERR "duplicate_id_across_kinds\\.json:15:12: objects\\[2\\]\\.id: .*duplicate id 'table' \\(already used by fixtures\\[0\\] at line 6\\)"
  ARGS validate tests/data/scenes/invalid/duplicate_id_across_kinds.json)
hbf_add_cli_test(validate_invalid_unknown_object EXIT 2 STDERR "unknown_object\\.json:17:44: goal\\[0\\]\\.object: .*unknown object 'D'"
  ARGS validate tests/data/scenes/invalid/unknown_object.json)
hbf_add_cli_test(validate_invalid_unknown_region EXIT 2 STDERR "unknown_region\\.json:17:59: goal\\[0\\]\\.region: .*unknown region 'goal_aera' \\(did you mean 'goal_area'\\?\\)"
  ARGS validate tests/data/scenes/invalid/unknown_region.json)
hbf_add_cli_test(validate_invalid_unknown_fixture EXIT 2 STDERR "unknown_fixture\\.json:10:36: regions\\[0\\]\\.fixture: .*unknown fixture 'tabel' \\(did you mean 'table'\\?\\)"
  ARGS validate tests/data/scenes/invalid/unknown_fixture.json)
hbf_add_cli_test(validate_invalid_reference_wrong_kind EXIT 2 STDERR "reference_wrong_kind\\.json:17:59: goal\\[0\\]\\.region: .*'table' is a fixture, not a region"
  ARGS validate tests/data/scenes/invalid/reference_wrong_kind.json)
hbf_add_cli_test(validate_invalid_missing_mesh EXIT 2 STDERR "missing_mesh\\.json:15:51: objects\\[2\\]\\.shape\\.path: .*'meshes/missing\\.stl' not found"
  ARGS validate tests/data/scenes/invalid/missing_mesh.json)
hbf_add_cli_test(validate_invalid_mesh_escapes_folder EXIT 2 STDERR "mesh_escapes_folder\\.json:15:51: objects\\[2\\]\\.shape\\.path: .*leads outside the scene's folder"
  ARGS validate tests/data/scenes/invalid/mesh_escapes_folder.json)
hbf_add_cli_test(validate_invalid_mesh_absolute_path EXIT 2 STDERR "mesh_absolute_path\\.json:15:51: objects\\[2\\]\\.shape\\.path: .*must be relative to the scene's folder, not absolute"
  ARGS validate tests/data/scenes/invalid/mesh_absolute_path.json)
hbf_add_cli_test(validate_invalid_mesh_unsupported_type EXIT 2 STDERR "mesh_unsupported_type\\.json:15:51: objects\\[2\\]\\.shape\\.path: .*unsupported file type"
  ARGS validate tests/data/scenes/invalid/mesh_unsupported_type.json)
hbf_add_cli_test(validate_invalid_wrong_version EXIT 2 STDERR "wrong_version\\.json:2:14: version: .*unsupported format version 2 \\(this build reads version 1\\)"
  ARGS validate tests/data/scenes/invalid/wrong_version.json)
hbf_add_cli_test(validate_invalid_missing_version EXIT 2 STDERR "missing_version\\.json:1:1: .*missing required field 'version'"
  ARGS validate tests/data/scenes/invalid/missing_version.json)
hbf_add_cli_test(validate_invalid_duplicate_key EXIT 2 STDERR "duplicate_key\\.json:4:60: robot\\.model: .*duplicate key 'model' \\(first at line 4\\)"
  ARGS validate tests/data/scenes/invalid/duplicate_key.json)
hbf_add_cli_test(validate_invalid_unknown_kind EXIT 2 STDERR "unknown_kind\\.json:3:11: kind: .*unknown kind 'tabletpo' \\(did you mean 'tabletop'\\?\\)"
  ARGS validate tests/data/scenes/invalid/unknown_kind.json)
hbf_add_cli_test(validate_invalid_color_out_of_range EXIT 2 STDERR "color_out_of_range\\.json:14:115: objects\\[1\\]\\.color\\[0\\]: .*must be within \\[0, 1\\], got 1\\.5"
  ARGS validate tests/data/scenes/invalid/color_out_of_range.json)
hbf_add_cli_test(validate_invalid_angle_in_degrees EXIT 2 STDERR "angle_in_degrees\\.json:14:118: objects\\[1\\]\\.pose\\.rpy\\[2\\]: .*must be within "
  ARGS validate tests/data/scenes/invalid/angle_in_degrees.json)
hbf_add_cli_test(validate_invalid_region_off_fixture EXIT 2 STDERR "region_off_fixture\\.json:10:53: regions\\[0\\]\\.area: .*extends beyond the top of fixture 'table'"
  ARGS validate tests/data/scenes/invalid/region_off_fixture.json)
hbf_add_cli_test(validate_invalid_region_empty EXIT 2 STDERR "region_empty\\.json:10:86: regions\\[0\\]\\.area\\.max\\[1\\]: .*must be greater than min\\[1\\] \\(0\\.2\\), got 0\\.2"
  ARGS validate tests/data/scenes/invalid/region_empty.json)
hbf_add_cli_test(validate_invalid_home_length_mismatch EXIT 2 STDERR "home_length_mismatch\\.json:4:68: robot\\.home: .*must have as many values as 'initial' \\(4\\), got 3"
  ARGS validate tests/data/scenes/invalid/home_length_mismatch.json)
hbf_add_cli_test(validate_invalid_robot_at_home_without_home EXIT 2 STDERR "robot_at_home_without_home\\.json:17:12: goal\\[0\\]: .*'robot_at_home' needs the robot's 'home' configuration"
  ARGS validate tests/data/scenes/invalid/robot_at_home_without_home.json)
hbf_add_cli_test(validate_invalid_pusher_holding EXIT 2 STDERR "pusher_holding\\.json:17:12: goal\\[0\\]: .*the pusher robot cannot hold objects"
  ARGS validate tests/data/scenes/invalid/pusher_holding.json)
hbf_add_cli_test(validate_invalid_cleaned_without_sink EXIT 2 STDERR "cleaned_without_sink\\.json:17:12: goal\\[0\\]: .*'cleaned' needs a region with role 'sink'"
  ARGS validate tests/data/scenes/invalid/cleaned_without_sink.json)
hbf_add_cli_test(validate_invalid_contradictory_goal EXIT 2 STDERR "contradictory_goal\\.json:17:48: goal\\[1\\]: .*contradicts goal\\[0\\]: the robot has one hand"
  ARGS validate tests/data/scenes/invalid/contradictory_goal.json)
hbf_add_cli_test(validate_invalid_duplicate_goal EXIT 2 STDERR "duplicate_goal\\.json:17:48: goal\\[1\\]: .*repeats goal\\[0\\]"
  ARGS validate tests/data/scenes/invalid/duplicate_goal.json)
hbf_add_cli_test(validate_invalid_on_itself EXIT 2 STDERR "on_itself\\.json:17:50: goal\\[0\\]\\.base: .*an object cannot rest on itself"
  ARGS validate tests/data/scenes/invalid/on_itself.json)
hbf_add_cli_test(validate_invalid_empty_goal EXIT 2 STDERR "empty_goal\\.json:17:11: goal: .*must have at least one constraint"
  ARGS validate tests/data/scenes/invalid/empty_goal.json)
hbf_add_cli_test(validate_invalid_unknown_robot_model EXIT 2 STDERR "unknown_robot_model\\.json:4:22: robot\\.model: .*unknown value 'pandas' \\(did you mean 'panda'\\?\\)"
  ARGS validate tests/data/scenes/invalid/unknown_robot_model.json)
hbf_add_cli_test(validate_invalid_unknown_goal_type EXIT 2 STDERR "unknown_goal_type\\.json:17:21: goal\\[0\\]\\.type: .*unknown value 'inside'"
  ARGS validate tests/data/scenes/invalid/unknown_goal_type.json)
hbf_add_cli_test(validate_invalid_not_an_object EXIT 2 STDERR "not_an_object\\.json:1:1: .*a scene must be a JSON object, got an array"
  ARGS validate tests/data/scenes/invalid/not_an_object.json)
hbf_add_cli_test(validate_invalid_empty_file EXIT 2 STDERR "empty_file\\.json:1:1: .*malformed JSON: empty document"
  ARGS validate tests/data/scenes/invalid/empty_file.json)
hbf_add_cli_test(validate_invalid_comment EXIT 2 STDERR "comment\\.json:2:3: .*comments are not allowed in JSON"
  ARGS validate tests/data/scenes/invalid/comment.json)
hbf_add_cli_test(validate_invalid_unterminated_string EXIT 2 STDERR "unterminated_string\\.json:3:11: name: .*unterminated string"
  ARGS validate tests/data/scenes/invalid/unterminated_string.json)
hbf_add_cli_test(validate_invalid_bad_id EXIT 2 STDERR "bad_id\\.json:14:12: objects\\[1\\]\\.id: .*'my object' is not a valid id"
  ARGS validate tests/data/scenes/invalid/bad_id.json)
hbf_add_cli_test(validate_invalid_negative_seed EXIT 2 STDERR "negative_seed\\.json:17:23: planner\\.seed: .*must not be negative, got -1"
  ARGS validate tests/data/scenes/invalid/negative_seed.json)
hbf_add_cli_test(validate_invalid_zero_timeout EXIT 2 STDERR "zero_timeout\\.json:17:28: planner\\.timeout_s: .*must be within \\(0, 1e\\+06. seconds, got 0"
  ARGS validate tests/data/scenes/invalid/zero_timeout.json)
hbf_add_cli_test(validate_invalid_fractional_iterations EXIT 2 STDERR "fractional_iterations\\.json:17:33: planner\\.max_iterations: .*must be a whole number, got 2\\.5"
  ARGS validate tests/data/scenes/invalid/fractional_iterations.json)
hbf_add_cli_test(validate_invalid_unknown_search EXIT 2 STDERR "unknown_search\\.json:17:25: planner\\.search: .*unknown value 'hill_climbing'"
  ARGS validate tests/data/scenes/invalid/unknown_search.json)
hbf_add_cli_test(validate_invalid_both_rpy_and_quat EXIT 2 STDERR "both_rpy_and_quat\\.json:14:122: objects\\[1\\]\\.pose\\.quat: .*give either 'rpy' or 'quat', not both"
  ARGS validate tests/data/scenes/invalid/both_rpy_and_quat.json)
hbf_add_cli_test(validate_invalid_blocksworld_kind EXIT 2 STDERR "blocksworld_kind\\.json: "
  ARGS validate tests/data/scenes/invalid/blocksworld_kind.json)
hbf_add_cli_test(validate_invalid_missing_robot EXIT 2 STDERR "missing_robot\\.json:1:1: .*missing required field 'robot'"
  ARGS validate tests/data/scenes/invalid/missing_robot.json)
hbf_add_cli_test(validate_invalid_leading_zero EXIT 2 STDERR "leading_zero\\.json:14:93: objects\\[1\\]\\.pose\\.xyz\\[1\\]: .*numbers must not have leading zeros"
  ARGS validate tests/data/scenes/invalid/leading_zero.json)
hbf_add_cli_test(validate_invalid_invalid_utf8 EXIT 2 STDERR "invalid_utf8\\.json:3:21: name: .*invalid UTF-8 in string"
  ARGS validate tests/data/scenes/invalid/invalid_utf8.json)
hbf_add_cli_test(validate_invalid_deep_nesting EXIT 2 STDERR "deep_nesting\\.json:3:74: name\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]\\[0\\]: .*malformed JSON: nesting deeper than 64 levels"
  ARGS validate tests/data/scenes/invalid/deep_nesting.json)
hbf_add_cli_test(validate_invalid_missing_urdf EXIT 2 STDERR "missing_urdf\\.json:4:21: robot\\.urdf: .*'robots/arm\\.urdf' not found"
  ARGS validate tests/data/scenes/invalid/missing_urdf.json)
hbf_add_cli_test(validate_invalid_model_and_urdf EXIT 2 STDERR "model_and_urdf\\.json:4:33: robot\\.urdf: .*give either 'model' or 'urdf', not both"
  ARGS validate tests/data/scenes/invalid/model_and_urdf.json)
hbf_add_cli_test(validate_invalid_no_robot_model EXIT 2 STDERR "no_robot_model\\.json:4:12: robot: .*missing required field 'model'"
  ARGS validate tests/data/scenes/invalid/no_robot_model.json)
hbf_add_cli_test(validate_urdf_robot EXIT 0 STDOUT "urdf_robot\\.json: OK: tabletop scene: robot robots/disk\\.urdf \\(2 joints\\)"
  ARGS validate tests/data/scenes/valid/urdf_robot.json)
# A 100 MB file is refused from its size alone (a sparse file: no disk used).
add_test(NAME cli_make_huge_scene COMMAND truncate -s 100M ${CMAKE_CURRENT_BINARY_DIR}/huge_scene.json)
add_test(NAME cli_remove_huge_scene COMMAND ${CMAKE_COMMAND} -E rm -f ${CMAKE_CURRENT_BINARY_DIR}/huge_scene.json)
set_tests_properties(cli_make_huge_scene PROPERTIES LABELS cli FIXTURES_SETUP huge_scene)
set_tests_properties(cli_remove_huge_scene PROPERTIES LABELS cli FIXTURES_CLEANUP huge_scene)
hbf_add_cli_test(validate_huge_file EXIT 2 STDERR "huge_scene\\.json: file too large \\(104857600 bytes. the limit is 16777216\\)"
  ARGS validate ${CMAKE_CURRENT_BINARY_DIR}/huge_scene.json)
set_tests_properties(cli_validate_huge_file PROPERTIES FIXTURES_REQUIRED huge_scene)
hbf_add_cli_test(plan_out_file EXIT 0 STDOUT "^solved: 4 actions" ARGS plan scenes/blocksworld/example.json --out ${CMAKE_CURRENT_BINARY_DIR}/example-plan.json)
# The tabletop kind: the default scene plans on seeds 1-5 (plan_seeds.cmake, docs/decisions/0060):
# at least 4 solve it (seeds 1-60 all do), each plan passes the validators and `hbf validate
# --plan`, and has 2 to 22 actions (A must be reached and pushed; the upper bound is SeedSweep.h's:
# 5 a goal constraint, 8 an object, 1 more).
add_test(NAME cli_plan_default_scene_seeds
         COMMAND ${CMAKE_COMMAND} -DHBF=$<TARGET_FILE:hbf> -DWORKDIR=${PROJECT_SOURCE_DIR}
                 -DSCENE=scenes/examples/push_cabinet.json "-DSEEDS=1;2;3;4;5" -DMIN_SOLVED=4
                 -DMIN_LENGTH=2 -DMAX_LENGTH=22 -DMAX_ITER=100
                 -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR}/default-scene-seeds
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/plan_seeds.cmake)
set_tests_properties(cli_plan_default_scene_seeds PROPERTIES LABELS cli
                     ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=;QT_QPA_PLATFORM=")
# A scene file without "kind" is a tabletop scene (docs/scene-format.md), for hbf plan as for the loader.
hbf_add_cli_test(plan_scene_without_kind EXIT 0 STDOUT "^solved: [0-9]+ actions" ARGS plan tests/data/scenes/valid/minimal.json --seed 1)
# --out is written atomically; a folder that does not exist is a clear error (exit 2).
hbf_add_cli_test(plan_out_missing_folder EXIT 2 STDERR "no-such-folder/plan\\.json: cannot save: folder .*no-such-folder does not exist" ARGS plan scenes/blocksworld/example.json --out no-such-folder/plan.json)

# Plan files (docs/plan-format.md): hbf plan --out writes format v1; hbf validate --plan re-validates
# it independently: valid (0), invalid with the step (1), bad plan file (2), another scene (2).
set(HBF_CLI_PLAN ${CMAKE_CURRENT_BINARY_DIR}/push-cabinet-plan.json)
set(HBF_CLI_TAMPERED ${CMAKE_CURRENT_BINARY_DIR}/push-cabinet-tampered.json)
hbf_add_cli_test(plan_out_push_cabinet EXIT 0 STDOUT "^solved: [1-9][0-9]* actions"
  ARGS plan scenes/examples/push_cabinet.json --seed 1 --out ${HBF_CLI_PLAN})
add_test(NAME cli_make_tampered_plan
         COMMAND ${CMAKE_COMMAND} -DIN=${HBF_CLI_PLAN} -DOUT=${HBF_CLI_TAMPERED}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/make_tampered_plan.cmake)
set_tests_properties(cli_plan_out_push_cabinet PROPERTIES FIXTURES_SETUP push_plan)
set_tests_properties(cli_make_tampered_plan PROPERTIES LABELS cli FIXTURES_REQUIRED push_plan FIXTURES_SETUP tampered_plan)
hbf_add_cli_test(validate_plan_valid EXIT 0
  STDOUT "push-cabinet-plan\\.json: valid plan for scenes/examples/push_cabinet\\.json: [1-9][0-9]* actions re-validated independently"
  ARGS validate scenes/examples/push_cabinet.json --plan ${HBF_CLI_PLAN})
hbf_add_cli_test(validate_plan_invalid_step EXIT 1
  STDERR "^hbf validate: invalid plan: [^\n]*push-cabinet-tampered\\.json:[0-9]+:[0-9]+: actions\\[0\\]: step 1 \\("
  ARGS validate scenes/examples/push_cabinet.json --plan ${HBF_CLI_TAMPERED})
hbf_add_cli_test(validate_plan_other_scene EXIT 2
  STDERR "scene mismatch: [^\n]*push-cabinet-plan\\.json: scene\\.hash: the plan was made for another scene"
  ARGS validate tests/data/scenes/valid/minimal.json --plan ${HBF_CLI_PLAN})
hbf_add_cli_test(validate_plan_other_kind EXIT 2
  STDERR "scene mismatch: [^\n]*scene\\.kind: the plan is for a tabletop problem"
  ARGS validate scenes/blocksworld/example.json --plan ${HBF_CLI_PLAN})
set_tests_properties(cli_validate_plan_valid cli_validate_plan_other_scene cli_validate_plan_other_kind
                     PROPERTIES FIXTURES_REQUIRED push_plan)
set_tests_properties(cli_validate_plan_invalid_step PROPERTIES FIXTURES_REQUIRED tampered_plan)
hbf_add_cli_test(validate_plan_unknown_key EXIT 2
  STDERR "unknown_key\\.json:10:[0-9]+: planner\\.timout_s: unknown key 'timout_s' \\(did you mean 'timeout_s'\\?\\)"
  ARGS validate scenes/blocksworld/example.json --plan tests/data/plans/unknown_key.json)
hbf_add_cli_test(validate_plan_wrong_version EXIT 2
  STDERR "wrong_version\\.json:3:14: version: unsupported plan format version 2"
  ARGS validate scenes/blocksworld/example.json --plan tests/data/plans/wrong_version.json)
hbf_add_cli_test(validate_plan_scene_as_plan EXIT 2
  STDERR "push_cabinet\\.json:1:1: not a plan file: missing required field 'format'"
  ARGS validate scenes/examples/push_cabinet.json --plan scenes/examples/push_cabinet.json)
hbf_add_cli_test(validate_plan_missing_file EXIT 2 STDERR "no-such-plan\\.json: "
  ARGS validate scenes/blocksworld/example.json --plan no-such-plan.json)
hbf_add_cli_test(validate_plan_two_scenes EXIT 2 STDERR "--plan needs exactly one scene FILE, got 2"
  ARGS validate scenes/blocksworld/example.json scenes/blocksworld/sussman.json --plan x.json)
# A blocksworld plan: written, then re-grounded through the domain and validated.
set(HBF_CLI_BW_PLAN ${CMAKE_CURRENT_BINARY_DIR}/sussman-plan.json)
hbf_add_cli_test(plan_out_blocksworld EXIT 0 STDOUT "^solved: 8 actions" ARGS plan scenes/blocksworld/sussman.json --out ${HBF_CLI_BW_PLAN})
hbf_add_cli_test(validate_plan_blocksworld EXIT 0 STDOUT "sussman-plan\\.json: valid plan for scenes/blocksworld/sussman\\.json: 8 actions"
  ARGS validate scenes/blocksworld/sussman.json --plan ${HBF_CLI_BW_PLAN})
set_tests_properties(cli_plan_out_blocksworld PROPERTIES FIXTURES_SETUP sussman_plan)
set_tests_properties(cli_validate_plan_blocksworld PROPERTIES FIXTURES_REQUIRED sussman_plan)

# --progress draws only on a terminal: under ctest stderr is a pipe, so nothing is written there.
hbf_add_cli_test(plan_progress_silent_without_tty EXIT 0 STDOUT "^solved: 8 actions" STDERR "^$"
  ARGS plan scenes/blocksworld/sussman.json --progress)
# --json carries the domain's statistics (planner::Problem::domainStatistics()).
hbf_add_cli_test(plan_json_domain_statistics EXIT 0 STDOUT "\"statistics\":\\{[^}]*\"collision_checks\":[1-9][0-9]*[^}]*\"motion_planning_s\":"
  ARGS plan scenes/examples/push_cabinet.json --seed 1 --json)

# hbf bench: two trials on the default scene, two at a time, rows checked in the CSV and JSON.
add_test(NAME cli_bench_short_run
         COMMAND ${CMAKE_COMMAND} -DHBF=$<TARGET_FILE:hbf> -DWORKDIR=${PROJECT_SOURCE_DIR}
                 -DCSV=${CMAKE_CURRENT_BINARY_DIR}/bench.csv -DJSON=${CMAKE_CURRENT_BINARY_DIR}/bench.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_check.cmake)
set_tests_properties(cli_bench_short_run PROPERTIES LABELS cli ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=;QT_QPA_PLATFORM=")
# scripts/bench-table (docs/benchmarks.md's generated table) on a committed bench JSON.
add_test(NAME cli_bench_table
         COMMAND ${CMAKE_COMMAND} -DWORKDIR=${PROJECT_SOURCE_DIR} -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_table_check.cmake)
set_tests_properties(cli_bench_table PROPERTIES LABELS cli)
hbf_add_cli_test(bench_help EXIT 0 STDOUT "Benchmark HBF.*--trials.*--jobs" ARGS bench --help)
hbf_add_cli_test(bench_no_file EXIT 2 STDERR "expected a FILE" ARGS bench)
hbf_add_cli_test(bench_bad_heuristic EXIT 2 STDERR "--heuristics: unknown heuristic 'fast'" ARGS bench scenes/blocksworld/sussman.json --heuristics ff,fast)
hbf_add_cli_test(bench_bad_file EXIT 2 STDERR "no-such-problem\\.json: " ARGS bench scenes/blocksworld/sussman.json no-such-problem.json)
hbf_add_cli_test(bench_blocksworld EXIT 0 STDOUT "sussman +ff +100 % .*sussman +zero +100 %" ARGS bench scenes/blocksworld/sussman.json --trials 2 --timeout 20)
# A crashing, a hung and a lying child: each is a failed trial, the batch goes on, exit 1. (The
# invalid plans are kept: in the build folder, through TMPDIR.)
set(HBF_CLI_NO_DISPLAY "DISPLAY=;WAYLAND_DISPLAY=;QT_QPA_PLATFORM=")
hbf_add_cli_test(bench_child_crash EXIT 1
  STDOUT "sussman +ff +0 % .*2 crashed/hung/error" STDERR "sussman ff seed 1: crash: killed by signal 11"
  ARGS bench scenes/blocksworld/sussman.json --trials 2 --jobs 2 --heuristics ff)
set_tests_properties(cli_bench_child_crash PROPERTIES ENVIRONMENT "${HBF_CLI_NO_DISPLAY};HBF_BENCH_CHILD=${CMAKE_CURRENT_SOURCE_DIR}/fake_plan_crash.sh")
hbf_add_cli_test(bench_child_hang EXIT 1
  STDOUT "sussman +ff +0 % .*1 crashed/hung/error" STDERR "sussman ff seed 1: killed: no answer"
  ARGS bench scenes/blocksworld/sussman.json --trials 1 --heuristics ff --timeout 0.5 --grace 0.5)
set_tests_properties(cli_bench_child_hang PROPERTIES ENVIRONMENT "${HBF_CLI_NO_DISPLAY};HBF_BENCH_CHILD=${CMAKE_CURRENT_SOURCE_DIR}/fake_plan_hang.sh")
hbf_add_cli_test(bench_invalid_plan EXIT 1
  STDOUT "sussman +ff +0 % .*2 INVALID" STDERR "sussman ff seed 2: INVALID PLAN: invalid: [^\n]*step 1"
  ARGS bench scenes/blocksworld/sussman.json --trials 2 --heuristics ff)
set_tests_properties(cli_bench_invalid_plan PROPERTIES ENVIRONMENT "${HBF_CLI_NO_DISPLAY};HBF_BENCH_CHILD=${CMAKE_CURRENT_SOURCE_DIR}/fake_plan_invalid.sh;HBF_REAL=$<TARGET_FILE:hbf>;TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME cli_plan_out_deterministic
         COMMAND ${CMAKE_COMMAND} -DHBF=$<TARGET_FILE:hbf> -DWORKDIR=${PROJECT_SOURCE_DIR}
                 -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/plan_deterministic.cmake)
set_tests_properties(cli_plan_out_deterministic PROPERTIES LABELS cli ENVIRONMENT "${HBF_CLI_NO_DISPLAY}")

# hbf bench --plot / hbf plot: the Benchmark dock's charts as PNG, without a display.
if(HBF_BUILD_GUI)
  hbf_add_cli_test(bench_plot EXIT 0 STDOUT "push_cabinet/benchmark-visited\\.png"
    ARGS bench scenes/examples/push_cabinet.json --trials 2 --jobs 2 --timeout 20
         --plot ${CMAKE_CURRENT_BINARY_DIR}/bench-plot)
  hbf_add_cli_test(plot_not_bench_rows EXIT 2 STDERR "push_cabinet\\.json:1:1: header: not the rows of hbf bench --csv"
    ARGS plot scenes/examples/push_cabinet.json --out ${CMAKE_CURRENT_BINARY_DIR}/plot-refused)
  hbf_add_cli_test(plot_usage EXIT 2 STDERR "usage: hbf plot ROWS.csv --out DIR" ARGS plot)
endif()

# Declared parameters (core/util/Params.h, planio::allParams): listed with unit, range and default;
# --set checks the name and the range and names the closest parameter for a typo.
hbf_add_cli_test(plan_list_params EXIT 0
  STDOUT "name +type +unit +range +default.*search\\.regeneration_penalty +real.*manip\\.ik\\.restarts +int +restarts +.1, "
  ARGS plan --list-params)
hbf_add_cli_test(plan_set_unknown_param EXIT 2
  STDERR "--set: unknown parameter 'search.regeneration_penalti' \\(did you mean 'search.regeneration_penalty'\\?\\)\n$"
  ARGS plan scenes/examples/push_cabinet.json --set search.regeneration_penalti=2)
hbf_add_cli_test(plan_set_out_of_range EXIT 2
  STDERR "--set: parameter 'manip.ik.restarts' must be an integer in .1, "
  ARGS plan scenes/examples/push_cabinet.json --set manip.ik.restarts=0)
hbf_add_cli_test(plan_set_params_solves EXIT 0 STDOUT "\"status\":\"solved\".*\"valid\":true"
  ARGS plan scenes/examples/push_cabinet.json --json --seed 1
       --set search.regeneration_penalty=2 --set manip.samples.per_batch=2)
hbf_add_cli_test(bench_list_params EXIT 0 STDOUT "search\\.regeneration_penalty.*manip\\.ik\\.restarts"
  ARGS bench --list-params)
hbf_add_cli_test(bench_set_unknown_param EXIT 2 STDERR "--set: unknown parameter 'manip.ik.restart' \\(did you mean 'manip.ik.restarts'\\?\\)\n$"
  ARGS bench scenes/examples/push_cabinet.json --set manip.ik.restart=3)
hbf_add_cli_test(bench_set_param_runs EXIT 0 STDOUT "push_cabinet +ff +100 %"
  ARGS bench scenes/examples/push_cabinet.json --trials 2 --heuristics ff --set manip.samples.per_batch=2)

# --print-plan: each action in words (planio::describePlan), its planner name in brackets (every
# '[' of a pattern closed by its ']': CMake reads an open bracket as grouping the argument list).
hbf_add_cli_test(plan_print_plan_push_words EXIT 0
  STDOUT "^solved: 2 actions[^\n]*\n  1\\. Move to push block  \\[Move\\(q0, q[0-9]+\\)\\]\n  2\\. Push block [0-9]+ cm towards \\+y \\(into goal\\)  \\[Push\\(q[0-9]+, q[0-9]+, block, p[0-9]+, p[0-9]+\\)\\]\n$"
  ARGS plan scenes/paper/p1_push.json --seed 1 --print-plan)
hbf_add_cli_test(plan_print_plan_stack_words EXIT 0
  STDOUT "\\. Pick [a-z]+ \\((top|side|diagonal) grasp[^\n]*\\)  \\[Pick\\(q[0-9]+, [a-z]+, [a-z]+/g[0-9]+\\)\\].*\\. Carry black over blue  \\[MoveHolding\\(q[0-9]+, q[0-9]+, black, black/g[0-9]+\\)\\]\n.*\\. Stack black on blue  \\[Stack\\(q[0-9]+, black, black/g[0-9]+, blue\\)\\]\n$"
  ARGS plan scenes/paper/p4_stacking.json --seed 2 --print-plan)
hbf_add_cli_test(plan_print_plan_blocksworld_words EXIT 0
  STDOUT "^solved: 8 actions[^\n]*\n  1\\. Unstack c from a  \\[unstack\\(c, a\\)\\]\n.*Put [a-z] down on the table  \\[place\\([a-z]\\)\\].*Pick up [a-z] from the table  \\[pick\\([a-z]\\)\\]"
  ARGS plan scenes/blocksworld/sussman.json --print-plan)

# The initial state's checks: a scene without a table says its object rests on nothing, and the
# file stays valid (exit 0).
hbf_add_cli_test(validate_initial_state_warning EXIT 0
  STDOUT "minimal\\.json: OK"
  STDERR "minimal\\.json: warning: object A rests on nothing"
  ARGS validate tests/data/scenes/valid/minimal.json)
