cmake_minimum_required(VERSION 3.25)
project(hbf_workbench VERSION 0.1.0 DESCRIPTION "HBF Workbench: Hybrid Backward-Forward task and motion planning"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HBF_BUILD_GUI "Build the Qt/OpenSceneGraph workbench (widgets/, GUI tests)" ON)
option(HBF_BUILD_TESTS "Build the test suites" ON)
option(HBF_BUILD_BENCH "Build the Google Benchmark targets in bench/" ON)
option(HBF_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

find_program(HBF_CCACHE ccache)
if(HBF_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HBF_CCACHE})
endif()

if(HBF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

enable_testing()

add_subdirectory(core)
if(HBF_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(HBF_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(HBF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
