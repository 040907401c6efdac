# Convex hulls are Bullet's (LinearMath's btConvexHullComputer).
hbf_core_library(geometry
  SOURCES ConvexHull.cpp IsolatedMeshImporter.cpp MeshBuffer.cpp MeshLoader.cpp Pose.cpp Shape.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE assimp::assimp hbf_dep_bullet)

# The child process that runs assimp for IsolatedMeshImporter (docs/reliability.md). Only the
# reader's sources: it must not depend on hbf_geometry, which depends on it being built.
add_executable(hbf-mesh-import MeshImportMain.cpp MeshBuffer.cpp MeshLoader.cpp)
target_include_directories(hbf-mesh-import PRIVATE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(hbf-mesh-import PRIVATE assimp::assimp Eigen3::Eigen)
hbf_set_warnings(hbf-mesh-import)
add_dependencies(hbf_geometry hbf-mesh-import)
set_source_files_properties(IsolatedMeshImporter.cpp TARGET_DIRECTORY hbf_geometry PROPERTIES
  COMPILE_DEFINITIONS "HBF_MESH_IMPORT_BUILD_PATH=\"$<TARGET_FILE:hbf-mesh-import>\"")
install(TARGETS hbf-mesh-import RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
