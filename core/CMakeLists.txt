# core/: everything that plans. No Qt, no OpenSceneGraph. One static library per folder, linked in
# the layers docs/architecture.md draws; the build refuses an include that breaks them:
# - each library's include path holds only its own folder and those of the libraries it links
#   (hbf_core_library below gives every folder an include root of its own, with just that folder
#   in it), so `#include "manipulation/..."` from core/geometry is "No such file";
# - Qt's headers are on no core library's include path, and core/guard/ comes first on each with
#   #error stubs for the OpenSceneGraph headers (which Debian installs in the default path);
# - ctest's layering_* tests prove both (tests/layering/).
# Cached so that tests/layering/ gives its probes the same guard.
set(HBF_CORE_GUARD ${CMAKE_CURRENT_SOURCE_DIR}/guard CACHE INTERNAL "core/guard: the OSG #error stubs")
set(HBF_CORE_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/core-include)

# hbf_core_library(<folder> SOURCES <files...> [PUBLIC <libs...>] [PRIVATE <libs...>])
# Defines hbf_<folder> (alias hbf::<folder>) from the sources of core/<folder>. PUBLIC: libraries
# this folder's headers include; PRIVATE: libraries only its sources include.
function(hbf_core_library folder)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(target hbf_${folder})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(hbf::${folder} ALIAS ${target})
  set(root ${HBF_CORE_INCLUDE_ROOT}/${folder})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${folder} SYMBOLIC)
  target_include_directories(${target} BEFORE PRIVATE ${HBF_CORE_GUARD} PUBLIC ${root})
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  hbf_set_warnings(${target})
endfunction()

# Leaves first, then each folder after everything it uses.
add_subdirectory(util)
add_subdirectory(io)
add_subdirectory(geometry)
add_subdirectory(robot)
add_subdirectory(collision)
add_subdirectory(motion)
add_subdirectory(scene)
add_subdirectory(planner)
add_subdirectory(blocksworld)
add_subdirectory(manipulation)
add_subdirectory(planio)
add_subdirectory(bench)

# hbf_core: all of core, for the front ends (app/, widgets/) and the tests.
add_library(hbf_core INTERFACE)
add_library(hbf::core ALIAS hbf_core)
target_link_libraries(hbf_core INTERFACE
  hbf_util hbf_io hbf_geometry hbf_robot hbf_collision hbf_motion hbf_scene hbf_planner
  hbf_blocksworld hbf_manipulation hbf_planio hbf_bench)
