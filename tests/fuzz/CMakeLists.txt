# Fuzzing the loaders (docs/reliability.md): libFuzzer targets in a clang build with HBF_FUZZ=ON
# (preset "fuzz", build/fuzz), and in every build a replay of the seed corpus and of every input
# that once crashed, through the same entry points (FuzzTargets.cpp), as an ordinary test.
option(HBF_FUZZ "Build the libFuzzer targets (clang only)" OFF)

set(HBF_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

hbf_add_core_test(fuzz_corpus_replay_tests CorpusReplayTest.cpp FuzzTargets.cpp)
target_include_directories(fuzz_corpus_replay_tests PRIVATE ${HBF_FUZZ_DIR})
target_compile_definitions(fuzz_corpus_replay_tests PRIVATE HBF_FUZZ_DIR="${HBF_FUZZ_DIR}")

if(HBF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HBF_FUZZ needs clang (libFuzzer): configure with the 'fuzz' preset")
  endif()
  # Only the loaders' sources, instrumented for coverage: building all of hbf_core with clang
  # would cost a quarter of an hour for code the fuzzers never reach.
  set(core ${PROJECT_SOURCE_DIR}/core)
  add_library(hbf_fuzz_loaders STATIC
    ${core}/io/FileIo.cpp ${core}/io/LocatedError.cpp ${core}/io/JsonReader.cpp ${core}/io/JsonValue.cpp
    ${core}/io/JsonWriter.cpp ${core}/io/NumberFormat.cpp
    ${core}/scene/RobotCapabilities.cpp ${core}/scene/Scene.cpp ${core}/scene/SceneFieldReader.cpp
    ${core}/scene/SceneLoader.cpp
    ${core}/scene/ScenePose.cpp ${core}/scene/SceneWriter.cpp ${core}/util/Suggest.cpp
    ${core}/geometry/MeshBuffer.cpp ${core}/geometry/MeshLoader.cpp ${core}/geometry/Pose.cpp
    ${core}/geometry/Shape.cpp
    FuzzTargets.cpp)
  target_include_directories(hbf_fuzz_loaders PUBLIC ${core} ${HBF_FUZZ_DIR})
  target_link_libraries(hbf_fuzz_loaders PUBLIC Eigen3::Eigen assimp::assimp)
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  target_compile_options(hbf_fuzz_loaders PUBLIC -g -fno-omit-frame-pointer
                         -fsanitize=fuzzer-no-link ${sanitizers})
  target_link_options(hbf_fuzz_loaders PUBLIC ${sanitizers})
  foreach(target fuzz_scene_loader fuzz_mesh_import)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE hbf_fuzz_loaders)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${target} PRIVATE
      HBF_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/tests/data/scenes/valid")
  endforeach()
  # A short run for CI (docs/reliability.md): `ctest --test-dir build/fuzz -L fuzz`. The scene
  # loader only: the mesh target finds crashes inside assimp 5.2 within minutes (contained by the
  # child-process import, tests/data/mesh_crashers), which would make a mesh run fail at random.
  # New inputs go to the first folder (build/fuzz/tests/fuzz/short-corpus), never to the seeds.
  set(short ${CMAKE_CURRENT_BINARY_DIR}/short-corpus)
  add_test(NAME fuzz_scene_loader_short
           COMMAND sh -c "mkdir -p '${short}' && exec \"$0\" \"$@\""
                   $<TARGET_FILE:fuzz_scene_loader> -max_total_time=30 -rss_limit_mb=2048
                   -max_len=65536 -timeout=20 ${short} ${PROJECT_SOURCE_DIR}/scenes/examples
                   ${PROJECT_SOURCE_DIR}/scenes/paper ${PROJECT_SOURCE_DIR}/tests/data/scenes/valid
                   ${PROJECT_SOURCE_DIR}/tests/data/scenes/invalid)
  set_tests_properties(fuzz_scene_loader_short PROPERTIES LABELS fuzz TIMEOUT 120)
endif()
