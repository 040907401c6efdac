#include "geometry/MeshLoader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace hbf::geometry {
namespace {

namespace fs = std::filesystem;

class MeshLoaderTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("hbf_mesh_test_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path write(const std::string& name, const std::string& text) const {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }

    fs::path dir_;
};

// A unit cube with corners at 0 and 1, as OBJ text.
std::string cubeObj() {
    return "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
           "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
           "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
}

std::string expectError(const fs::path& file, const MeshLoadOptions& options = {}) {
    try {
        MeshLoader::load(file, options);
    } catch (const MeshError& e) {
        EXPECT_EQ(e.file(), file);
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no MeshError for " << file;
    return {};
}

TEST_F(MeshLoaderTest, LoadsObjWithScale) {
    const fs::path p = write("cube.obj", cubeObj());
    const TriangleMesh m = MeshLoader::load(p);
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_EQ(m.vertices.size(), 8u);
    EXPECT_TRUE(m.bounds().max().isApprox(Eigen::Vector3d(1, 1, 1)));

    MeshLoadOptions o;
    o.scale = {0.1, 0.2, 0.3};
    const TriangleMesh s = MeshLoader::load(p, o);
    EXPECT_TRUE(s.bounds().max().isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
    EXPECT_TRUE(s.bounds().min().isApprox(Eigen::Vector3d::Zero()));
}

TEST_F(MeshLoaderTest, LoadsAsciiStlAndPlyWithUpperCaseExtensions) {
    const fs::path stl =
        write("tri.STL",
              "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 3 0\n"
              "endloop\nendfacet\nendsolid t\n");
    const TriangleMesh a = MeshLoader::load(stl);
    ASSERT_EQ(a.triangles.size(), 1u);
    EXPECT_TRUE(a.bounds().max().isApprox(Eigen::Vector3d(2, 3, 0)));

    const fs::path ply = write(
        "quad.Ply",
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
    const TriangleMesh b = MeshLoader::load(ply);
    EXPECT_EQ(b.triangles.size(), 2u);  // the quad is triangulated
}

std::string base64(const std::string& bytes) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t v = static_cast<unsigned char>(bytes[i]) << 16;
        if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
        if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? table[v & 63] : '=';
    }
    return out;
}

TEST_F(MeshLoaderTest, LoadsGltfWithEmbeddedBuffer) {
    const float positions[9] = {0, 0, 0, 0.5f, 0, 0, 0, 0.25f, 0};
    const std::uint16_t indices[4] = {0, 1, 2, 0};  // padded to 4-byte alignment
    std::string buffer(reinterpret_cast<const char*>(positions), sizeof positions);
    buffer.append(reinterpret_cast<const char*>(indices), sizeof indices);
    const std::string gltf = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
"nodes":[{"mesh":0,"translation":[0,0,1]}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
"buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,)" +
                             base64(buffer) + R"("}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[0.5,0.25,0]},
{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
    const TriangleMesh m = MeshLoader::load(write("tri.gltf", gltf));
    ASSERT_EQ(m.triangles.size(), 1u);
    // The node's translation is applied.
    EXPECT_TRUE(m.bounds().max().isApprox(Eigen::Vector3d(0.5, 0.25, 1.0), 1e-6))
        << m.bounds().max().transpose();
}

TEST_F(MeshLoaderTest, LoadsBinaryGlb) {
    const float positions[9] = {0, 0, 0, 0.5f, 0, 0, 0, 0.25f, 0};
    const std::uint16_t indices[4] = {0, 1, 2, 0};
    std::string bin(reinterpret_cast<const char*>(positions), sizeof positions);
    bin.append(reinterpret_cast<const char*>(indices), sizeof indices);
    std::string json =
        R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],"buffers":[{"byteLength":44}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[0.5,0.25,0]},
{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}]})";
    while (json.size() % 4 != 0) json += ' ';
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    const std::uint32_t total = static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size());
    const std::string glb = u32(0x46546C67) + u32(2) + u32(total) +
                            u32(static_cast<std::uint32_t>(json.size())) + u32(0x4E4F534A) + json +
                            u32(static_cast<std::uint32_t>(bin.size())) + u32(0x004E4942) + bin;
    const TriangleMesh m = MeshLoader::load(write("tri.GLB", glb));
    ASSERT_EQ(m.triangles.size(), 1u);
    EXPECT_TRUE(m.bounds().max().isApprox(Eigen::Vector3d(0.5, 0.25, 0.0), 1e-6));
}

TEST_F(MeshLoaderTest, ColladaUnitIsHonoured) {
    // One triangle authored in centimetres; <unit meter="0.01"/> must make it 1 cm, not 1 m.
    const std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="tri" name="tri"><mesh>
      <source id="pos"><float_array id="pos-array" count="9">0 0 0 100 0 0 0 100 50</float_array>
        <technique_common><accessor source="#pos-array" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#verts" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene">
    <node id="n"><instance_geometry url="#tri"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
    const fs::path p = write("tri.dae", dae);
    const TriangleMesh m = MeshLoader::load(p);
    ASSERT_EQ(m.triangles.size(), 1u);
    // Z_UP is kept as authored (ROS convention), the unit applied: 100 cm = 1 m.
    EXPECT_TRUE(m.bounds().max().isApprox(Eigen::Vector3d(1.0, 1.0, 0.5), 1e-6))
        << m.bounds().max().transpose();

    MeshLoadOptions raw;
    raw.honourFileUnits = false;
    EXPECT_TRUE(
        MeshLoader::load(p, raw).bounds().max().isApprox(Eigen::Vector3d(100, 100, 50), 1e-6));
}

TEST_F(MeshLoaderTest, RejectsUnsupportedExtension) {
    const fs::path p = write("cube.3ds", cubeObj());
    const std::string msg = expectError(p);
    EXPECT_NE(msg.find("unsupported format '.3ds'"), std::string::npos) << msg;
    EXPECT_FALSE(MeshLoader::isSupportedExtension("a.fbx"));
    EXPECT_TRUE(MeshLoader::isSupportedExtension("a.GLB"));
}

TEST_F(MeshLoaderTest, RejectsMissingFile) {
    const std::string msg = expectError(dir_ / "nothere.obj");
    EXPECT_NE(msg.find("file not found"), std::string::npos) << msg;
}

TEST_F(MeshLoaderTest, RejectsNanVertex) {
    const fs::path p = write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string msg = expectError(p);
    EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
}

TEST_F(MeshLoaderTest, RejectsInvalidAndEmptyFiles) {
    EXPECT_NE(expectError(write("empty.stl", "")).find("empty"), std::string::npos);
    // Garbage that no importer accepts.
    const std::string garbage = expectError(write("junk.ply", "this is not a mesh\n\x01\x02\x03"));
    EXPECT_NE(garbage.find("cannot parse"), std::string::npos) << garbage;
    // Vertices but no face.
    const std::string noFace = expectError(write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"));
    EXPECT_TRUE(noFace.find("no triangle") != std::string::npos ||
                noFace.find("cannot parse") != std::string::npos)
        << noFace;
}

TEST_F(MeshLoaderTest, EnforcesSizeAndVertexLimits) {
    const fs::path p = write("cube.obj", cubeObj());
    MeshLoadOptions tiny;
    tiny.maxFileBytes = 10;
    EXPECT_NE(expectError(p, tiny).find("more than the limit"), std::string::npos);
    MeshLoadOptions few;
    few.maxVertices = 5;
    EXPECT_NE(expectError(p, few).find("vertices"), std::string::npos);

    // Binary STL: the triangle count in the header is checked before assimp reads the file.
    std::string bin(80, ' ');
    const std::uint32_t count = 2;
    bin.append(reinterpret_cast<const char*>(&count), 4);
    bin.append(2 * 50, '\0');
    const std::string stlMsg = expectError(write("two.stl", bin), few);
    EXPECT_NE(stlMsg.find("declares 2 triangles"), std::string::npos) << stlMsg;
    // OBJ and ASCII STL are counted while streaming, before assimp parses them.
    std::string manyV;
    for (int i = 0; i < 10; ++i) manyV += "v 0 0 " + std::to_string(i) + "\n";
    manyV += "vt 0 0\nvn 0 0 1\n  v 1 1 1\nf 1 2 3\n";
    MeshLoadOptions ten;
    ten.maxVertices = 10;
    const std::string objMsg = expectError(write("many.obj", manyV), ten);
    EXPECT_NE(objMsg.find("has 11 vertices"), std::string::npos) << objMsg;  // vt/vn not counted
    MeshLoadOptions two;
    two.maxVertices = 2;
    EXPECT_NE(expectError(write("tri3.stl",
                                "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                                "vertex 2 0 0\nvertex 0 3 0\nendloop\nendfacet\nendsolid t\n"),
                          two)
                  .find("has 3 vertices"),
              std::string::npos);
    // PLY: the vertex element count of the header.
    const fs::path ply =
        write("huge.ply",
              "ply\nformat ascii 1.0\nelement vertex 5000000\nproperty float x\nproperty float y\n"
              "property float z\nend_header\n0 0 0\n");
    const std::string msg = expectError(ply);
    EXPECT_NE(msg.find("declares 5000000 vertices"), std::string::npos) << msg;
}

TEST_F(MeshLoaderTest, RejectsZeroScale) {
    MeshLoadOptions o;
    o.scale = {1, 0, 1};
    EXPECT_NE(expectError(write("cube.obj", cubeObj()), o).find("scale"), std::string::npos);
}

}  // namespace
}  // namespace hbf::geometry
