#pragma once

#include "geometry/MeshLoader.h"
#include "geometry/Shape.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace hbf::geometry {

// The bytes the mesh-import helper (hbf-mesh-import) writes to its parent: "HBFMESH1", the vertex
// and triangle counts (uint64, little endian), the vertices (3 doubles each) and the triangles
// (3 uint32 indices each). The parent trusts none of it: decodeMeshBuffer() checks the length,
// the limits, that every coordinate is finite and every index in range (docs/reliability.md).
std::string encodeMeshBuffer(const TriangleMesh& mesh);

// Throws MeshError naming `file` when the bytes are not a valid buffer within `limits`.
TriangleMesh decodeMeshBuffer(std::string_view bytes, const std::filesystem::path& file,
                              const MeshLoadOptions& limits);

}  // namespace hbf::geometry
