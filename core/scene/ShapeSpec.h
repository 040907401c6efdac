#pragma once

#include "geometry/Shape.h"

#include <Eigen/Core>

#include <filesystem>

namespace hbf::scene {

// The shape of a fixture or an object as the scene states it. For a mesh, `shape.meshPath` is
// the path as written (relative to the scene's folder), `meshFile` the file it resolved to, and
// `meshScale` the per-axis scale applied to the file's vertices. `shape.mesh` holds the triangles
// only when the loader was given a mesh importer (SceneLoadOptions::meshImporter).
struct ShapeSpec {
    geometry::Shape shape;
    Eigen::Vector3d meshScale = Eigen::Vector3d::Ones();
    std::filesystem::path meshFile;

    // Same kind and dimensions (and mesh path and scale); loaded triangles are not compared.
    bool operator==(const ShapeSpec& other) const;
};

}  // namespace hbf::scene
