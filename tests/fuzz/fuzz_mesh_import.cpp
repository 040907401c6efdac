// libFuzzer target: the mesh-import wrapper (MeshLoader over assimp, and the helper's buffer).
#include "FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    hbf::fuzz::fuzzMeshImport(data, size);
    return 0;
}
