# Command-line behaviour of the `hbf` executable: exit codes and messages (docs/cli.md).
# hbf_add_cli_test(<name> EXIT <code> [STDOUT <regex>] [STDERR <regex>] ARGS <args...>)
function(hbf_add_cli_test name)
  cmake_parse_arguments(T "" "EXIT;STDOUT;STDERR" "ARGS" ${ARGN})
  add_test(NAME cli_${name}
           COMMAND ${CMAKE_COMMAND}
             -DHBF=$<TARGET_FILE:hbf> "-DARGS=${T_ARGS}" -DEXPECT_EXIT=${T_EXIT}
             "-DEXPECT_STDOUT=${T_STDOUT}" "-DEXPECT_STDERR=${T_STDERR}"
             -DWORKDIR=${PROJECT_SOURCE_DIR}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  # Headless commands never need a display: run them with none.
  set_tests_properties(cli_${name} PROPERTIES LABELS cli ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=;QT_QPA_PLATFORM=")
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
hbf_add_cli_test(plan_missing_file EXIT 2 STDERR "no-such-problem.json: no such file" ARGS plan no-such-problem.json)
hbf_add_cli_test(plan_syntax_error EXIT 2 STDERR "syntax-error.json:4:[0-9]+: JSON syntax error" ARGS plan tests/data/blocksworld/syntax-error.json)
hbf_add_cli_test(plan_bad_field EXIT 2 STDERR "field 'initial\\[1\\]\\[1\\]': a block name must be a string" ARGS plan tests/data/blocksworld/bad-block-name.json)
hbf_add_cli_test(plan_unknown_kind EXIT 2 STDERR "unknown problem kind 'warehouse'" ARGS plan tests/data/blocksworld/unknown-kind.json)
hbf_add_cli_test(plan_bad_heuristic EXIT 2 STDERR "unknown heuristic 'fast'" ARGS plan scenes/blocksworld/sussman.json --heuristic fast)
