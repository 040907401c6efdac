#include "geometry/MeshLoader.h"

#include <assimp/BaseImporter.h>
#include <assimp/config.h>
#include <assimp/importerdesc.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace hbf::geometry {

namespace {

std::string lowerExtension(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// Vertex counts checked before assimp allocates anything for them. Binary STL: an 80-byte header
// then a uint32 triangle count (three stored vertices each); PLY: "element vertex N" in the ASCII
// header; OBJ and ASCII STL: a streaming count of "v" lines / "vertex" keywords, since a 64 MB text
// file can hold several million vertices.
std::uintmax_t countTextVertices(std::ifstream& in, bool obj) {
    std::uintmax_t count = 0;
    std::array<char, 1 << 16> buffer{};
    // State carried across buffer boundaries: obj needs "line start, 'v', blank"; STL the keyword.
    const std::string keyword = "vertex";
    std::size_t matched = 0;
    int objState = 1;  // 1: at a line start, 2: saw 'v' at a line start, 0: elsewhere
    while (in) {
        in.read(buffer.data(), buffer.size());
        const std::streamsize got = in.gcount();
        for (std::streamsize i = 0; i < got; ++i) {
            const char c = buffer[static_cast<std::size_t>(i)];
            if (obj) {
                if (objState == 2 && (c == ' ' || c == '\t')) ++count;
                objState = c == '\n'                                    ? 1
                           : (objState == 1 && c == 'v')                ? 2
                           : (objState == 1 && (c == ' ' || c == '\t')) ? 1
                                                                        : 0;
            } else {
                const char lc = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
                matched = lc == keyword[matched] ? matched + 1 : (lc == keyword[0] ? 1 : 0);
                if (matched == keyword.size()) {
                    ++count;
                    matched = 0;
                }
            }
        }
    }
    return count;
}

void precheckDeclaredCounts(const std::filesystem::path& file, const std::string& ext,
                            std::uintmax_t bytes, const MeshLoadOptions& options) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw MeshError(file, "cannot open the file");
    if (ext == ".stl" && bytes >= 84) {
        std::array<char, 84> head{};
        in.read(head.data(), head.size());
        std::uint32_t triangles = 0;
        std::memcpy(&triangles, head.data() + 80, sizeof triangles);
        const bool binary = bytes == 84 + 50ull * triangles;
        if (binary && 3ull * triangles > options.maxVertices) {
            throw MeshError(file, "declares " + std::to_string(triangles) + " triangles (" +
                                      std::to_string(3ull * triangles) +
                                      " vertices), more than the limit of " +
                                      std::to_string(options.maxVertices) + " vertices");
        }
        if (!binary) {
            in.seekg(0);
            const std::uintmax_t n = countTextVertices(in, false);
            if (n > options.maxVertices) {
                throw MeshError(file, "has " + std::to_string(n) +
                                          " vertices, more than the limit of " +
                                          std::to_string(options.maxVertices));
            }
        }
    } else if (ext == ".obj") {
        const std::uintmax_t n = countTextVertices(in, true);
        if (n > options.maxVertices) {
            throw MeshError(file, "has " + std::to_string(n) +
                                      " vertices, more than the limit of " +
                                      std::to_string(options.maxVertices));
        }
    } else if (ext == ".ply") {
        std::string line;
        for (int i = 0; i < 200 && std::getline(in, line); ++i) {
            if (line.rfind("end_header", 0) == 0) break;
            std::istringstream ls(line);
            std::string element, name;
            unsigned long long count = 0;
            if (ls >> element >> name >> count && element == "element" && name == "vertex" &&
                count > options.maxVertices) {
                throw MeshError(file, "declares " + std::to_string(count) +
                                          " vertices, more than the limit of " +
                                          std::to_string(options.maxVertices));
            }
        }
    }
}

// assimp 5.2 picks a reader by extension, but falls back to sniffing the content with every
// reader it has (40-odd formats, several with known memory-safety bugs). Unregistering all readers
// except those that claim this extension means a file named .stl is read as STL or refused.
void keepOnlyImportersFor(Assimp::Importer& importer, const std::string& dotExt) {
    const std::string ext = dotExt.substr(1);
    std::vector<Assimp::BaseImporter*> others;
    for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
        const aiImporterDesc* info = importer.GetImporterInfo(i);
        bool claims = false;
        if (info != nullptr && info->mFileExtensions != nullptr) {
            std::istringstream list(info->mFileExtensions);
            std::string e;
            while (list >> e) claims = claims || e == ext;
        }
        if (!claims) others.push_back(importer.GetImporter(i));
    }
    // UnregisterLoader hands ownership back (assimp deletes only the readers still registered).
    for (Assimp::BaseImporter* other : others) {
        if (importer.UnregisterLoader(other) == aiReturn_SUCCESS) delete other;
    }
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
    Eigen::Matrix4d out;
    out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
        m.d4;
    return out;
}

// Extension, scale and file size, before any reader sees the file.
void requireLoadableFile(const std::filesystem::path& file, const MeshLoadOptions& options) {
    namespace fs = std::filesystem;
    if (!MeshLoader::isSupportedExtension(file)) {
        const std::string ext = file.extension().string();
        throw MeshError(file, "unsupported format '" +
                                  (ext.empty() ? std::string("(no extension)") : ext) +
                                  "' (supported: " + MeshLoader::supportedExtensionsText() + ")");
    }
    if (!options.scale.allFinite() || (options.scale.array() == 0.0).any()) {
        throw MeshError(file, "scale must be finite and non-zero on every axis");
    }
    std::error_code ec;
    if (!fs::exists(file, ec)) throw MeshError(file, "file not found");
    if (!fs::is_regular_file(file, ec)) throw MeshError(file, "not a regular file");
    const std::uintmax_t bytes = fs::file_size(file, ec);
    if (ec) throw MeshError(file, "cannot read the file size: " + ec.message());
    if (bytes > options.maxFileBytes) {
        throw MeshError(file, "file is " + std::to_string(bytes) +
                                  " bytes, more than the limit of " +
                                  std::to_string(options.maxFileBytes));
    }
    if (bytes == 0) throw MeshError(file, "file is empty");
    precheckDeclaredCounts(file, lowerExtension(file), bytes, options);
}

// The file read by the one reader its extension names, triangulated, within the vertex limit.
const aiScene* readScene(Assimp::Importer& importer, const std::filesystem::path& file,
                         const std::string& ext, const MeshLoadOptions& options) {
    keepOnlyImportersFor(importer, ext);
    // Points and lines are dropped: only triangles collide.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    // Keep the authored frame (ROS convention): assimp would otherwise rotate Z-up COLLADA to Y-up.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
    const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                           aiProcess_SortByPType | aiProcess_FindDegenerates |
                           aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(file.string(), flags);
    if (scene == nullptr)
        throw MeshError(file, std::string("cannot parse: ") + importer.GetErrorString());
    if (scene->mRootNode == nullptr) throw MeshError(file, "the file has no scene graph");
    std::size_t total = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) total += scene->mMeshes[m]->mNumVertices;
    if (total > options.maxVertices) {
        throw MeshError(file, "has " + std::to_string(total) +
                                  " vertices, more than the limit of " +
                                  std::to_string(options.maxVertices));
    }
    return scene;
}

// Appends the triangles of scene mesh `mi`, placed by `transform` and scaled, to `out`.
void appendMesh(const aiScene& scene, unsigned mi, const Eigen::Matrix4d& transform,
                const std::filesystem::path& file, const MeshLoadOptions& options,
                TriangleMesh& out) {
    if (mi >= scene.mNumMeshes) throw MeshError(file, "node refers to a missing mesh");
    const aiMesh* mesh = scene.mMeshes[mi];
    if ((mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) return;
    if (out.vertices.size() + mesh->mNumVertices > options.maxVertices) {
        throw MeshError(file, "instanced meshes exceed the limit of " +
                                  std::to_string(options.maxVertices) + " vertices");
    }
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D& a = mesh->mVertices[v];
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(a.z)) {
            throw MeshError(file, "vertex " + std::to_string(v) + " of mesh " + std::to_string(mi) +
                                      " has a non-finite coordinate");
        }
        const Eigen::Vector4d p = transform * Eigen::Vector4d(a.x, a.y, a.z, 1.0);
        Eigen::Vector3d s = p.head<3>().cwiseProduct(options.scale);
        if (!s.allFinite())
            throw MeshError(file, "vertex " + std::to_string(v) + " overflows after scaling");
        out.vertices.push_back(s);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) continue;
        std::array<std::uint32_t, 3> tri{};
        for (int c = 0; c < 3; ++c) {
            if (face.mIndices[c] >= mesh->mNumVertices)
                throw MeshError(file, "face index out of range");
            tri[static_cast<std::size_t>(c)] = base + face.mIndices[c];
        }
        out.triangles.push_back(tri);
    }
}

}  // namespace

MeshError::MeshError(const std::filesystem::path& file, const std::string& what)
    : std::runtime_error("mesh '" + file.string() + "': " + what), file_(file), reason_(what) {}

bool MeshLoader::isSupportedExtension(const std::filesystem::path& file) {
    static const std::array<const char*, 6> exts{".obj", ".stl", ".ply", ".dae", ".gltf", ".glb"};
    const std::string ext = lowerExtension(file);
    return std::any_of(exts.begin(), exts.end(), [&](const char* e) { return ext == e; });
}

const char* MeshLoader::supportedExtensionsText() {
    return "obj, stl, ply, dae, gltf, glb";
}

std::shared_ptr<const TriangleMesh> MeshLoader::loadShared(const std::filesystem::path& file,
                                                           const MeshLoadOptions& options) {
    return std::make_shared<const TriangleMesh>(load(file, options));
}

TriangleMesh MeshLoader::load(const std::filesystem::path& file, const MeshLoadOptions& options) {
    requireLoadableFile(file, options);
    const std::string ext = lowerExtension(file);
    Assimp::Importer importer;
    const aiScene* scene = readScene(importer, file, ext, options);

    // COLLADA's <unit meter="..."/> arrives as a scale on the root node; honour or strip it.
    Eigen::Matrix4d rootFix = Eigen::Matrix4d::Identity();
    if (!options.honourFileUnits && ext == ".dae") {
        const Eigen::Matrix4d root = toEigen(scene->mRootNode->mTransformation);
        const double unit = root.block<3, 1>(0, 0).norm();
        if (unit > 0 && std::isfinite(unit)) rootFix.topLeftCorner<3, 3>() /= unit;
    }

    // Every node's meshes, placed by the node's transform, depth first.
    std::size_t total = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) total += scene->mMeshes[m]->mNumVertices;
    TriangleMesh out;
    out.vertices.reserve(total);
    struct Item {
        const aiNode* node;
        Eigen::Matrix4d transform;
    };
    std::vector<Item> stack{
        {scene->mRootNode, rootFix * toEigen(scene->mRootNode->mTransformation)}};
    int depth = 0;
    while (!stack.empty()) {
        if (++depth > 1'000'000) throw MeshError(file, "scene graph too large");
        const Item item = stack.back();
        stack.pop_back();
        const aiNode* node = item.node;
        for (unsigned k = 0; k < node->mNumMeshes; ++k)
            appendMesh(*scene, node->mMeshes[k], item.transform, file, options, out);
        for (unsigned c = 0; c < node->mNumChildren; ++c) {
            stack.push_back({node->mChildren[c],
                             item.transform * toEigen(node->mChildren[c]->mTransformation)});
        }
    }
    // A negative scale determinant mirrors the mesh: flip windings so normals stay outward.
    if (options.scale.prod() < 0) {
        for (auto& t : out.triangles) std::swap(t[1], t[2]);
    }
    if (out.triangles.empty()) throw MeshError(file, "contains no triangle");
    return out;
}

}  // namespace hbf::geometry
