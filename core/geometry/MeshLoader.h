#pragma once

#include "geometry/Shape.h"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

namespace hbf::geometry {

// Any failure to load or validate a mesh. The message names the file and what is wrong with it.
class MeshError : public std::runtime_error {
  public:
    MeshError(const std::filesystem::path& file, const std::string& what);
    const std::filesystem::path& file() const { return file_; }
    // What is wrong, without the file name (what() is "mesh 'FILE': REASON").
    const std::string& reason() const { return reason_; }

  private:
    std::filesystem::path file_;
    std::string reason_;
};

struct MeshLoadOptions {
    // Per-axis scale applied after the file's own units (a URDF <mesh scale="...">).
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    // COLLADA files carry <unit meter="..."/>; assimp applies it to the root node, which we keep.
    // Set false to read the raw coordinates.
    bool honourFileUnits = true;
    // Limits checked before and while loading, so a hostile or broken file fails fast.
    std::uintmax_t maxFileBytes = 64ull * 1024 * 1024;
    std::size_t maxVertices = 2'000'000;
};

// Loads a triangle mesh (OBJ, STL, PLY, DAE, glTF/GLB, chosen by the extension, case-insensitive)
// into the file's own frame: node transforms are applied, COLLADA up-axis conversion is not (the
// ROS convention, so URDF meshes sit as authored). Throws MeshError on an unsupported extension,
// a missing or oversized file, a parse failure, non-finite coordinates, too many vertices, or no
// triangle.
class MeshLoader {
  public:
    static TriangleMesh load(const std::filesystem::path& file,
                             const MeshLoadOptions& options = {});
    static std::shared_ptr<const TriangleMesh> loadShared(const std::filesystem::path& file,
                                                          const MeshLoadOptions& options = {});
    // True for the extensions load() accepts (".obj", ".STL", ...).
    static bool isSupportedExtension(const std::filesystem::path& file);
    static const char* supportedExtensionsText();  // "obj, stl, ply, dae, gltf, glb"
};

}  // namespace hbf::geometry
