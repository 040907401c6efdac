# The layers of core/ (docs/architecture.md) are enforced by the build; these tests show it.
# Each probe is a small library outside the default build, with the include path of one core
# layer; a test builds it and checks that the build refuses (or, for the control, accepts) it.
add_test(NAME layering_core_has_no_qt_or_osg
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${PROJECT_SOURCE_DIR}/core
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/no_qt_or_osg.cmake)

# hbf_layering_probe(<name> <source> <core library> <expect> [message])
function(hbf_layering_probe name source lib expect)
  set(target hbf_layering_probe_${name})
  add_library(${target} STATIC EXCLUDE_FROM_ALL ${source})
  target_include_directories(${target} BEFORE PRIVATE ${HBF_CORE_GUARD})
  target_link_libraries(${target} PRIVATE ${lib})
  add_test(NAME layering_${name}
           COMMAND ${CMAKE_COMMAND} -DTARGET=${target} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   -DEXPECT=${expect} "-DMESSAGE=${ARGN}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_build.cmake)
  # One probe build at a time: each runs cmake --build in the shared build tree.
  set_tests_properties(layering_${name} PROPERTIES RESOURCE_LOCK layering_probe_build)
endfunction()

hbf_layering_probe(geometry_cannot_include_planner refused_include.cpp hbf_geometry refused
                   "planner/model/Problem.h: No such file or directory")
hbf_layering_probe(core_cannot_include_osg refused_osg.cpp hbf_geometry refused
                   "core/ must not include OpenSceneGraph")
hbf_layering_probe(robot_may_include_geometry allowed_include.cpp hbf_robot builds)
set_tests_properties(layering_core_has_no_qt_or_osg layering_geometry_cannot_include_planner
                     layering_core_cannot_include_osg layering_robot_may_include_geometry
                     PROPERTIES LABELS core)

# The size limits of the code (scripts/code-limits): no function in core/, widgets/ or app/ over
# 120 lines, no file in core/ over 700.
add_test(NAME code_limits COMMAND ${PROJECT_SOURCE_DIR}/scripts/code-limits)
set_tests_properties(code_limits PROPERTIES LABELS core)
