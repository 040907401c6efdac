#pragma once

#include "geometry/MeshLoader.h"
#include "geometry/Shape.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>

namespace hbf::geometry {

struct IsolatedImportOptions {
    MeshLoadOptions mesh;
    // The helper executable; empty: IsolatedMeshImporter::defaultHelper().
    std::filesystem::path helper;
    // A reader stuck in a loop is killed after this long.
    std::chrono::milliseconds timeout{20'000};
    // Address-space limit of the helper (RLIMIT_AS): a reader that allocates without bound fails
    // there with "out of memory" instead of pushing the workbench into swap.
    std::uint64_t memoryLimitBytes = 4ull << 30;
};

// Reads a mesh with MeshLoader in a child process (the hbf-mesh-import helper) and returns the
// triangles it sends back, after checking them again (decodeMeshBuffer). assimp 5.2 has known
// memory-safety bugs in its readers: this way a file that crashes, hangs or exhausts memory in
// the reader costs one clear MeshError ("the importer crashed reading this file (signal 11 ...)")
// and never the program holding the user's work (docs/reliability.md). The child is started with
// posix_spawn, which is safe from a multi-threaded (Qt) process, unlike fork() without exec.
class IsolatedMeshImporter {
  public:
    static TriangleMesh load(const std::filesystem::path& file,
                             const IsolatedImportOptions& options = {});
    static std::shared_ptr<const TriangleMesh> loadShared(
        const std::filesystem::path& file, const IsolatedImportOptions& options = {});

    // $HBF_MESH_IMPORTER when set, else hbf-mesh-import next to the running executable, else the
    // one in the build tree this library was built in. Throws MeshError when none exists.
    static std::filesystem::path defaultHelper();
};

}  // namespace hbf::geometry
