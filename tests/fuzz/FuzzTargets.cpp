#include "FuzzTargets.h"

#include "geometry/MeshBuffer.h"
#include "geometry/MeshLoader.h"
#include "io/JsonReader.h"
#include "io/JsonWriter.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

#include <cmath>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

namespace hbf::fuzz {

namespace {

void require(bool condition, const std::string& what) {
    if (!condition) throw InvariantBroken(what);
}

void checkMesh(const geometry::TriangleMesh& mesh, const geometry::MeshLoadOptions& limits) {
    require(!mesh.triangles.empty(), "a mesh was returned without triangles");
    require(mesh.vertices.size() <= limits.maxVertices, "a mesh exceeds the vertex limit");
    for (const auto& v : mesh.vertices) require(v.allFinite(), "a vertex is not finite");
    for (const auto& t : mesh.triangles) {
        for (std::uint32_t i : t) require(i < mesh.vertices.size(), "an index is out of range");
    }
}

// One temporary folder per process (libFuzzer may run several jobs side by side).
const std::filesystem::path& scratchDir() {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() /
                 ("hbf-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

}  // namespace

const char* meshModeExtension(int mode) {
    static const char* const exts[] = {".obj", ".stl", ".ply",  ".dae", ".gltf",
                                       ".glb", ".OBJ", ".STL", nullptr};
    return mode >= 0 && mode < kMeshModes ? exts[mode] : nullptr;
}

void fuzzSceneText(const std::uint8_t* data, std::size_t size,
                   const std::filesystem::path& sceneDir) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);

    // The JSON layer alone: the canonical text of any accepted document reads back to itself.
    try {
        const io::JsonValue doc = io::parseJson(text);
        const std::string once = io::writeJson(doc);
        const std::string twice = io::writeJson(io::parseJson(once));
        require(once == twice, "writeJson(parseJson(writeJson(doc))) differs from writeJson(doc)");
    } catch (const io::JsonSyntaxError& e) {
        require(e.pos().line >= 1 && e.pos().column >= 1, "a syntax error without a position");
    }

    scene::SceneLoadOptions options;
    options.meshImporter = [](const std::filesystem::path& file) {
        return geometry::MeshLoader::loadShared(file);
    };
    scene::Scene loaded;
    try {
        loaded = scene::parseScene(text, "fuzz.json", sceneDir, options);
    } catch (const scene::SceneError& e) {
        require(!e.message().empty(), "an error without a message");
        return;
    }
    const std::string canonical = scene::serializeScene(loaded);
    scene::Scene again;
    try {
        again = scene::parseScene(canonical, "fuzz-canonical.json", sceneDir, options);
    } catch (const scene::SceneError& e) {
        throw InvariantBroken(std::string("the saver wrote a file the loader refuses: ") +
                              e.what());
    }
    require(again == loaded, "parseScene(serializeScene(s)) != s");
    require(scene::serializeScene(again) == canonical, "serializeScene is not a fixed point");
}

void fuzzMeshImport(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return;
    const int mode = data[0] % kMeshModes;
    const std::string_view body(reinterpret_cast<const char*>(data + 1), size - 1);
    geometry::MeshLoadOptions limits;
    // Small limits so that the fuzzer explores the checks instead of allocating gigabytes.
    limits.maxVertices = 100'000;
    limits.maxFileBytes = 1u << 20;
    const char* ext = meshModeExtension(mode);
    if (ext == nullptr) {
        try {
            const geometry::TriangleMesh mesh = geometry::decodeMeshBuffer(body, "fuzz", limits);
            checkMesh(mesh, limits);
            require(geometry::encodeMeshBuffer(mesh) == body, "decode/encode changed the buffer");
        } catch (const geometry::MeshError&) {
        }
        return;
    }
    const std::filesystem::path file = scratchDir() / (std::string("input") + ext);
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(body.data(), static_cast<std::streamsize>(body.size()));
    }
    try {
        const geometry::TriangleMesh mesh = geometry::MeshLoader::load(file, limits);
        checkMesh(mesh, limits);
        const std::string buffer = geometry::encodeMeshBuffer(mesh);
        const geometry::TriangleMesh back = geometry::decodeMeshBuffer(buffer, file, limits);
        require(back.vertices == mesh.vertices && back.triangles == mesh.triangles,
                "encode/decode changed the mesh");
    } catch (const geometry::MeshError&) {
    }
}

}  // namespace hbf::fuzz
