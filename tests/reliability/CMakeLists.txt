# Reliability tests (issue 7, docs/reliability.md): the invalid-input corpus through `hbf plan` as
# well as `hbf validate`, crash-safe saving, determinism across processes, cancel latency.

# --- Invalid-input corpus: one file per rule, each its own error and exit 2 in both commands. ---
# hbf_add_rel_cli_test(<name> EXIT <code> [STDOUT <re>] [STDERR <re>] ARGS <args...>)
# (tests/cli's hbf_add_cli_test, named rel_<name> and labelled reliability and cli)
function(hbf_add_rel_cli_test name)
  hbf_add_cli_test(${name} ${ARGN} PREFIX rel LABELS reliability cli)
endfunction()

# rule(<name> <file> <stderr regex>): `hbf validate FILE` and `hbf plan FILE` both exit 2 with it.
function(rule name file regex)
  foreach(command validate plan)
    hbf_add_rel_cli_test(${command}_rule_${name} EXIT 2 STDERR "${regex}" ARGS ${command} ${file})
  endforeach()
endfunction()

set(bad tests/data/scenes/invalid)
rule(nan ${bad}/nan.json "nan\\.json:14:88: objects\\[1\\]\\.pose\\.xyz\\[0\\]: .*'NaN' is not a JSON number")
rule(infinity ${bad}/infinity.json "infinity\\.json:14:93: objects\\[1\\]\\.pose\\.xyz\\[1\\]: .*'-Infinity' is not a JSON number")
rule(zero_quaternion ${bad}/zero_quaternion.json "zero_quaternion\\.json:14:112: objects\\[1\\]\\.pose\\.quat: .*zero quaternion")
rule(negative_size ${bad}/negative_size.json "negative_size\\.json:15:57: objects\\[2\\]\\.shape\\.size\\[1\\]: .*must be positive, got -0\\.1")
rule(nan_size ${bad}/nan_size.json "nan_size\\.json:6:75: fixtures\\[0\\]\\.shape\\.size\\[1\\]: .*'nan' is not a JSON number")
rule(huge_extent ${bad}/huge_extent.json "huge_extent\\.json:14:88: objects\\[1\\]\\.pose\\.xyz\\[0\\]: .*must be within ")
rule(huge_size ${bad}/huge_size.json "huge_size\\.json:6:75: fixtures\\[0\\]\\.shape\\.size\\[1\\]: .*must be at most 1000 m, got 2000")
rule(duplicate_id ${bad}/duplicate_id.json "duplicate_id\\.json:15:12: objects\\[2\\]\\.id: .*duplicate id 'A' \\(already used by objects\\[0\\] at line 13\\)")
rule(unknown_key ${bad}/unknown_key.json "unknown_key\\.json:14:105: objects\\[1\\]\\.colr: .*unknown key 'colr' \\(did you mean 'color'\\?\\)")
rule(unknown_object ${bad}/unknown_object.json "unknown_object\\.json:17:44: goal\\[0\\]\\.object: .*unknown object 'D'")
rule(unknown_region ${bad}/unknown_region.json "unknown_region\\.json:17:59: goal\\[0\\]\\.region: .*unknown region 'goal_aera' \\(did you mean 'goal_area'\\?\\)")
rule(missing_mesh ${bad}/missing_mesh.json "missing_mesh\\.json:15:51: objects\\[2\\]\\.shape\\.path: .*'meshes/missing\\.stl' not found")
rule(mesh_escapes_folder ${bad}/mesh_escapes_folder.json "mesh_escapes_folder\\.json:15:51: objects\\[2\\]\\.shape\\.path: .*leads outside the scene's folder")
rule(mesh_absolute_path ${bad}/mesh_absolute_path.json "mesh_absolute_path\\.json:15:51: objects\\[2\\]\\.shape\\.path: .*must be relative to the scene's folder, not absolute")

# The inputs too big to commit, generated when the tests run (make_inputs.cmake).
set(gen ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_test(NAME rel_make_inputs
         COMMAND ${CMAKE_COMMAND} -DOUT=${gen} -DDATA=${PROJECT_SOURCE_DIR}/tests/data
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/make_inputs.cmake)
add_test(NAME rel_remove_inputs COMMAND ${CMAKE_COMMAND} -E rm -rf ${gen})
set_tests_properties(rel_make_inputs PROPERTIES LABELS reliability FIXTURES_SETUP rel_inputs)
set_tests_properties(rel_remove_inputs PROPERTIES LABELS reliability FIXTURES_CLEANUP rel_inputs)
rule(deep_nesting_10000 ${gen}/deep_nesting_10000.json "deep_nesting_10000\\.json:3:74: name(\\[0\\])+: .*malformed JSON: nesting deeper than 64 levels")
rule(huge_100mb ${gen}/huge_100mb.json "huge_100mb\\.json: file too large \\(104857600 bytes. the limit is 16777216\\)")
rule(mesh_link_escapes_folder ${gen}/link_escape/scene.json "scene\\.json:15:51: objects\\[2\\]\\.shape\\.path: .*'meshes/cube\\.stl' resolves \\(through a link\\) outside the scene's folder")
foreach(r deep_nesting_10000 huge_100mb mesh_link_escapes_folder)
  set_tests_properties(rel_validate_rule_${r} rel_plan_rule_${r} PROPERTIES FIXTURES_REQUIRED rel_inputs)
endforeach()

# --- Crash-safe saving. ---
hbf_add_core_test(reliability_tests CrashSafeSaveTest.cpp)

# --- Invariances: a moved world, renamed objects, a far obstacle keep problems solvable. ---
hbf_add_core_test(invariance_tests InvarianceTest.cpp)

# --- Plan soundness on generated random scenes (a few here; scripts/random-scenes runs hundreds). ---
hbf_add_core_test(random_scene_tests RandomSceneTest.cpp RandomScene.cpp)

# --- Cancel latency (short version; the 100-instant measurement is in docs/reliability.md). ---
hbf_add_core_test(cancel_latency_tests CancelLatencyTest.cpp PauseResumeTest.cpp)

# --- The window: the open dialog's errors, autosave recovery after SIGKILL (xvfb). ---
if(HBF_BUILD_GUI)
  set(CMAKE_AUTOMOC ON)
  add_executable(hbf_autosave_helper AutosaveHelper.cpp)
  target_link_libraries(hbf_autosave_helper PRIVATE hbf_widgets)
  hbf_set_warnings(hbf_autosave_helper)
  hbf_add_gui_test(reliability_gui_tests ReliabilityGuiTest.cpp)
  add_dependencies(reliability_gui_tests hbf_autosave_helper)
  target_compile_definitions(reliability_gui_tests PRIVATE
    HBF_AUTOSAVE_HELPER="$<TARGET_FILE:hbf_autosave_helper>")
  set_tests_properties(reliability_gui_tests PROPERTIES LABELS "gui;reliability")
endif()

# --- Determinism across processes: every scene in scenes/, three fresh `hbf plan --seed 1` runs,
# byte-identical plan files. Budgets (expansions) keep each test under ~10 s on a loaded 2-core
# machine; p5_crowded needs 8 s for its first expansion, so it runs only in the full check
# (scripts/check-determinism, docs/reliability.md).
set(HBF_DETERMINISM_BUDGET_p2_distractors 1)
set(HBF_DETERMINISM_BUDGET_p3_regrasp 20)
set(HBF_DETERMINISM_BUDGET_p4_stacking 2)
set(HBF_DETERMINISM_BUDGET_p6_separate 2)
set(HBF_DETERMINISM_SKIP p5_crowded)
file(GLOB_RECURSE HBF_DETERMINISM_SCENES RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scenes/*.json)
list(SORT HBF_DETERMINISM_SCENES)
foreach(scene ${HBF_DETERMINISM_SCENES})
  get_filename_component(stem ${scene} NAME_WE)
  if(stem IN_LIST HBF_DETERMINISM_SKIP)
    continue()
  endif()
  set(budget 50)
  if(DEFINED HBF_DETERMINISM_BUDGET_${stem})
    set(budget ${HBF_DETERMINISM_BUDGET_${stem}})
  endif()
  add_test(NAME rel_determinism_${stem}
           COMMAND ${CMAKE_COMMAND} -DHBF=$<TARGET_FILE:hbf> -DSCENE=${scene} -DITER=${budget}
                   -DTIMEOUT=120 -DWORKDIR=${PROJECT_SOURCE_DIR}
                   -DOUTDIR=${CMAKE_CURRENT_BINARY_DIR}/determinism/${stem}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism.cmake)
  set_tests_properties(rel_determinism_${stem} PROPERTIES LABELS reliability TIMEOUT 300
                       ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=;QT_QPA_PLATFORM=")
endforeach()

# A mesh that crashes assimp's reader (tests/data/mesh_crashers): the child process dies, the command
# answers with one clear error and exit 2.
rule(mesh_crashes_importer tests/data/mesh_crashers/ply_header/scene.json "scene\\.json:15:51: objects\\[2\\]\\.shape\\.path: cannot read mesh: .*bad\\.ply': the importer crashed reading this file \\(signal 11")
rule(mesh_aborts_importer tests/data/mesh_crashers/ply_binary_abort/scene.json "scene\\.json:15:51: objects\\[2\\]\\.shape\\.path: cannot read mesh: .*bad\\.ply': the importer crashed reading this file \\(signal 6")
rule(mesh_crashes_importer_binary tests/data/mesh_crashers/ply_binary_segv/scene.json "scene\\.json:15:51: objects\\[2\\]\\.shape\\.path: cannot read mesh: .*bad\\.ply': the importer crashed reading this file \\(signal 11")
