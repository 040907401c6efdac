# Core test suites, one executable per area. Each area adds its own sub-folder here.
add_subdirectory(util)
add_subdirectory(robot)
add_subdirectory(scene)
add_subdirectory(collision)
add_subdirectory(motion)
add_subdirectory(blocksworld)
add_subdirectory(geometry)
add_subdirectory(planner)
