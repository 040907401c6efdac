# Leaf: the seeded random engine, declared parameters, name suggestions, the version.
hbf_core_library(util SOURCES Params.cpp Random.cpp Suggest.cpp Version.cpp)
target_compile_definitions(hbf_util PRIVATE HBF_VERSION="${PROJECT_VERSION}")
