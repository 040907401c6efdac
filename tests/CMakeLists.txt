# Test suites. Core tests: GoogleTest, no display. GUI tests: QtTest, run under xvfb-run
# (Qt's offscreen platform cannot host a QOpenGLWidget, and OSG needs a real GL context).

# hbf_add_core_test(<name> <sources...>): one GoogleTest executable linked to hbf_core.
function(hbf_add_core_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hbf_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HBF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HBF_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  hbf_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS core)
endfunction()

find_program(HBF_XVFB_RUN xvfb-run)
# hbf_add_gui_test(<name> <sources...>): one QtTest executable, run under a virtual X server.
function(hbf_add_gui_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hbf_widgets Qt6::Test)
  target_compile_definitions(${name} PRIVATE HBF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  hbf_set_warnings(${name})
  if(NOT HBF_XVFB_RUN)
    message(FATAL_ERROR "xvfb-run is needed for the GUI tests: run scripts/setup")
  endif()
  add_test(NAME ${name}
           COMMAND ${HBF_XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:${name}>)
  set_tests_properties(${name} PROPERTIES LABELS gui TIMEOUT 300
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;HBF_SETTINGS_ISOLATED=1")
endfunction()

# The layer rule of docs/architecture.md, checked on the sources themselves.
add_test(NAME layering_core_has_no_qt_or_osg
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.cmake)
set_tests_properties(layering_core_has_no_qt_or_osg PROPERTIES LABELS core)

add_subdirectory(core)
if(HBF_BUILD_GUI)
  add_subdirectory(gui)
endif()
add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(reliability)
