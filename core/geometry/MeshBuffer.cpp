#include "geometry/MeshBuffer.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace hbf::geometry {

namespace {

constexpr std::string_view kMagic = "HBFMESH1";
constexpr std::size_t kHeader = 8 + 8 + 8;

static_assert(std::endian::native == std::endian::little,
              "the mesh buffer is little endian; a big-endian port needs byte swapping here");

template <typename T>
void append(std::string& out, const T& value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    out.append(raw, sizeof(T));
}

template <typename T>
T readAt(std::string_view bytes, std::size_t offset) {
    T value;
    std::memcpy(&value, bytes.data() + offset, sizeof(T));
    return value;
}

}  // namespace

std::string encodeMeshBuffer(const TriangleMesh& mesh) {
    std::string out;
    out.reserve(kHeader + mesh.vertices.size() * 24 + mesh.triangles.size() * 12);
    out.append(kMagic);
    append<std::uint64_t>(out, mesh.vertices.size());
    append<std::uint64_t>(out, mesh.triangles.size());
    for (const Eigen::Vector3d& v : mesh.vertices) {
        for (int k = 0; k < 3; ++k) append<double>(out, v[k]);
    }
    for (const auto& t : mesh.triangles) {
        for (std::uint32_t i : t) append<std::uint32_t>(out, i);
    }
    return out;
}

TriangleMesh decodeMeshBuffer(std::string_view bytes, const std::filesystem::path& file,
                              const MeshLoadOptions& limits) {
    const std::string bad = "the mesh importer returned an invalid result: ";
    if (bytes.size() < kHeader || bytes.substr(0, kMagic.size()) != kMagic)
        throw MeshError(file, bad + "no header");
    const auto nv = readAt<std::uint64_t>(bytes, 8);
    const auto nt = readAt<std::uint64_t>(bytes, 16);
    if (nv > limits.maxVertices) {
        throw MeshError(file, "has " + std::to_string(nv) + " vertices, more than the limit of " +
                                  std::to_string(limits.maxVertices));
    }
    // Each triangle has three distinct corners at most once per triple: bound them like vertices
    // (a soup of 2 M vertices has at most ~4 M triangles in a closed mesh; 4x leaves room).
    if (nt > 4 * static_cast<std::uint64_t>(limits.maxVertices) + 4)
        throw MeshError(file, bad + std::to_string(nt) + " triangles");
    if (bytes.size() != kHeader + nv * 24 + nt * 12)
        throw MeshError(file, bad + "length " + std::to_string(bytes.size()) +
                                  " does not match its counts");
    if (nt == 0) throw MeshError(file, "contains no triangle");
    TriangleMesh mesh;
    mesh.vertices.reserve(nv);
    mesh.triangles.reserve(nt);
    std::size_t at = kHeader;
    for (std::uint64_t v = 0; v < nv; ++v) {
        Eigen::Vector3d p;
        for (int k = 0; k < 3; ++k, at += 8) p[k] = readAt<double>(bytes, at);
        if (!p.allFinite())
            throw MeshError(file, "vertex " + std::to_string(v) + " has a non-finite coordinate");
        mesh.vertices.push_back(p);
    }
    for (std::uint64_t t = 0; t < nt; ++t) {
        std::array<std::uint32_t, 3> tri{};
        for (int k = 0; k < 3; ++k, at += 4) {
            tri[static_cast<std::size_t>(k)] = readAt<std::uint32_t>(bytes, at);
            if (tri[static_cast<std::size_t>(k)] >= nv)
                throw MeshError(file, bad + "triangle " + std::to_string(t) +
                                          " refers to a missing vertex");
        }
        mesh.triangles.push_back(tri);
    }
    return mesh;
}

}  // namespace hbf::geometry
