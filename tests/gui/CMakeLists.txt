set(CMAKE_AUTOMOC ON)
hbf_add_gui_test(gui_main_window MainWindowTest.cpp)
hbf_add_gui_test(gui_scene_view SceneViewTest.cpp)
hbf_add_gui_test(gui_scene_document SceneDocumentTest.cpp)
hbf_add_gui_test(gui_planner_runner PlannerRunnerTest.cpp)
hbf_add_gui_test(gui_goals_panel GoalsPanelTest.cpp)
hbf_add_gui_test(gui_drag DragTest.cpp)
hbf_add_gui_test(gui_plan_panel PlanPanelTest.cpp)
hbf_add_gui_test(gui_param_editor ParamEditorTest.cpp)
hbf_add_gui_test(gui_why_it_failed WhyItFailedTest.cpp)

# hbf render: no display is exit 2 with a clear message; under a virtual X server, a scene image
# and plan frames (tests/data/gui/push_cabinet.plan.json: exported by the Plan dock from
# push_cabinet.json, seed 1).
function(hbf_add_render_test name)
  cmake_parse_arguments(T "NODISPLAY" "EXIT;STDOUT;STDERR" "ARGS" ${ARGN})
  if(T_NODISPLAY)
    set(runner $<TARGET_FILE:hbf>)
    set(args ${T_ARGS})
    set(env "DISPLAY=;WAYLAND_DISPLAY=;QT_QPA_PLATFORM=")
  else()
    set(runner ${HBF_XVFB_RUN})
    set(args -a -s "-screen 0 1280x800x24" $<TARGET_FILE:hbf> ${T_ARGS})
    set(env "QT_QPA_PLATFORM=xcb;HBF_SETTINGS_ISOLATED=1")
  endif()
  add_test(NAME gui_render_${name}
           COMMAND ${CMAKE_COMMAND} -DHBF=${runner} "-DARGS=${args}" -DEXPECT_EXIT=${T_EXIT}
             "-DEXPECT_STDOUT=${T_STDOUT}" "-DEXPECT_STDERR=${T_STDERR}" -DWORKDIR=${PROJECT_SOURCE_DIR}
             -P ${PROJECT_SOURCE_DIR}/tests/cli/run_cli.cmake)
  set_tests_properties(gui_render_${name} PROPERTIES LABELS gui TIMEOUT 120 ENVIRONMENT "${env}")
endfunction()
set(render_out ${CMAKE_CURRENT_BINARY_DIR}/render_out)
hbf_add_render_test(without_display NODISPLAY EXIT 2 STDERR "no display"
                    ARGS render scenes/examples/push_cabinet.json --out ${render_out}/none)
hbf_add_render_test(needs_out NODISPLAY EXIT 2 STDERR "--out DIR is required" ARGS render scenes/examples/push_cabinet.json)
hbf_add_render_test(scene EXIT 0 STDOUT "scene.png"
                    ARGS render scenes/examples/push_cabinet.json --out ${render_out}/scene --size 640x400)
hbf_add_render_test(plan_frames EXIT 0 STDOUT "^[0-9]+ frames \\([0-9.]+ s of plan at 2 fps\\) written"
                    ARGS render scenes/examples/push_cabinet.json --plan tests/data/gui/push_cabinet.plan.json
                         --out ${render_out}/frames --fps 2 --size 480x300)
hbf_add_render_test(plan_for_another_scene EXIT 2 STDERR "push_cabinet.plan.json: scene_hash: the plan was made for another scene"
                    ARGS render scenes/examples/pick_place_gripper.json --plan tests/data/gui/push_cabinet.plan.json
                         --out ${render_out}/wrong)
hbf_add_gui_test(gui_benchmark BenchmarkTest.cpp)
target_link_libraries(gui_benchmark PRIVATE Qt6::Charts)
# The dock's trials are child processes of the real hbf (and of the tests/cli stand-ins).
add_dependencies(gui_benchmark hbf)
target_compile_definitions(gui_benchmark PRIVATE
  HBF_EXECUTABLE="$<TARGET_FILE:hbf>" HBF_CLI_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/cli")
hbf_add_gui_test(gui_backward_search_scale BackwardSearchScaleTest.cpp)
hbf_add_gui_test(gui_stepping SteppingTest.cpp)
# The scrub of a 5,000-expansion p6 run: minutes of planning in the window on a loaded machine.
add_test(NAME gui_stepping_scrub
         COMMAND ${HBF_XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:gui_stepping>
                 scrubbingAP6RunOf5000ExpansionsStaysInteractive)
set_tests_properties(gui_stepping_scrub PROPERTIES LABELS gui TIMEOUT 900
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;HBF_SETTINGS_ISOLATED=1")

# Every bundled tabletop scene opens, draws, and (the small ones) plans and plays from the window:
# one executable, one ctest test per scene (its QtTest data row), each well under 10 s.
add_executable(gui_every_scene EverySceneTest.cpp)
target_link_libraries(gui_every_scene PRIVATE hbf_widgets Qt6::Test)
target_compile_definitions(gui_every_scene PRIVATE HBF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hbf_set_warnings(gui_every_scene)
file(GLOB hbf_every_scene_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/examples/*.json
     ${PROJECT_SOURCE_DIR}/scenes/paper/*.json)
foreach(scene_file ${hbf_every_scene_files})
  get_filename_component(scene_name ${scene_file} NAME_WE)
  add_test(NAME gui_every_scene_${scene_name}
           COMMAND ${HBF_XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:gui_every_scene>
                   opensDrawsPlansAndPlays:${scene_name})
  set_tests_properties(gui_every_scene_${scene_name} PROPERTIES LABELS gui TIMEOUT 120
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;HBF_SETTINGS_ISOLATED=1")
endforeach()

# One document, one run; the keys from a Properties field (the Benchmark trial runs the real hbf).
hbf_add_gui_test(gui_document_run DocumentRunTest.cpp)
add_dependencies(gui_document_run hbf)
target_compile_definitions(gui_document_run PRIVATE HBF_EXECUTABLE="$<TARGET_FILE:hbf>")
# The default layout at the two common screen sizes.
hbf_add_gui_test(gui_window_layout WindowLayoutTest.cpp)
target_link_libraries(gui_window_layout PRIVATE Qt6::Charts)
add_test(NAME gui_window_layout_1920x1080
         COMMAND ${HBF_XVFB_RUN} -a -s "-screen 0 1920x1080x24" $<TARGET_FILE:gui_window_layout>)
set_tests_properties(gui_window_layout_1920x1080 PROPERTIES LABELS gui TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;HBF_SETTINGS_ISOLATED=1")
