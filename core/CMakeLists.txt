# hbf_core: everything that plans. No Qt, no OpenSceneGraph (DESIGN.md §2).
# Qt's headers are not on this target's include path, and core/guard/ shadows the OSG headers with
# #error stubs, so an include of either fails to compile; tests/layering_check.cmake greps as well.
add_library(hbf_core STATIC)
add_library(hbf::core ALIAS hbf_core)
target_include_directories(hbf_core
  BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/guard
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbf_core PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_definitions(hbf_core PUBLIC HBF_VERSION="${PROJECT_VERSION}")
hbf_set_warnings(hbf_core)

# Each sub-folder lists its own sources with target_sources(hbf_core ...).
add_subdirectory(util)
add_subdirectory(geometry)
add_subdirectory(robot)
add_subdirectory(collision)
add_subdirectory(motion)
add_subdirectory(io)
add_subdirectory(scene)
add_subdirectory(planner)
add_subdirectory(blocksworld)
add_subdirectory(manipulation)
add_subdirectory(planio)
