#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

namespace hbf::fuzz {

// The entry points shared by the libFuzzer targets (clang, HBF_FUZZ) and the corpus replay test
// (any compiler): each feeds one input to a loader and checks what must hold for every input.
// An expected refusal (SceneError, MeshError) is fine; a crash, a sanitizer report or an
// InvariantBroken exception is a bug.
class InvariantBroken : public std::logic_error {
  public:
    using std::logic_error::logic_error;
};

// The bytes as a scene file: strict JSON (round trip through the canonical writer) and the scene
// loader with meshes read in process; a scene that loads must survive serializeScene/parseScene
// unchanged and serialize to the same bytes again. Mesh paths resolve against `sceneDir`.
void fuzzSceneText(const std::uint8_t* data, std::size_t size,
                   const std::filesystem::path& sceneDir);

// data[0] picks what the rest is: 0-7 a mesh file of that extension (obj, stl, ply, dae, gltf,
// glb, OBJ, STL) read by MeshLoader through a temporary file, 8 and up a buffer from the import
// helper read by decodeMeshBuffer. A mesh that loads must have finite vertices within the limits
// and triangle indices in range, and survive encode/decode unchanged.
void fuzzMeshImport(const std::uint8_t* data, std::size_t size);

// How many mesh modes data[0] selects among, and the extension of mode m (nullptr for the buffer).
constexpr int kMeshModes = 9;
const char* meshModeExtension(int mode);

}  // namespace hbf::fuzz
