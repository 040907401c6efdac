#pragma once

#include "geometry/Shape.h"
#include "io/JsonValue.h"
#include "scene/Scene.h"
#include "scene/SceneKind.h"
#include "util/Params.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace hbf::scene {

struct SceneLoadOptions {
    // Reads a mesh file into triangles (scaled by the loader afterwards); when unset, meshes are
    // checked to exist but not read, and ShapeSpec::shape.mesh stays empty. An exception it
    // throws becomes a SceneError at the mesh's "path" field.
    std::function<std::shared_ptr<const geometry::TriangleMesh>(const std::filesystem::path&)>
        meshImporter;
    // The number of joints of a robot (nullopt: unknown); when set, "initial" and "home" must
    // have that many values.
    std::function<std::optional<std::size_t>(const RobotSpec&)> robotJointCount;
    // The declared parameters (planio::allParams()) that planner.params is checked against: name,
    // type and range, with the line of a bad one. Null: any name with a number or boolean is kept.
    const ParamSet* declaredParams = nullptr;
};

// Reads and checks a tabletop scene file. Every problem is one SceneError naming the file, the
// line and column, the field path and what is wrong; a blocksworld file is refused with a message
// saying so (use detectSceneKind() to dispatch first).
Scene loadScene(const std::filesystem::path& file, const SceneLoadOptions& options = {});

// The same from text; `fileName` is used in messages, `baseDir` to resolve relative paths.
Scene parseScene(std::string_view text, const std::string& fileName,
                 const std::filesystem::path& baseDir, const SceneLoadOptions& options = {});

// Reads a problem file (size limit, strict JSON with positions) into a tree, for loaders of any
// kind. Throws SceneError.
io::JsonValue readProblemDocument(const std::filesystem::path& file);

// The kind of a problem file ("kind", tabletop when absent). Throws SceneError when the file
// cannot be read, is not JSON, or names an unknown kind.
SceneKind detectSceneKind(const std::filesystem::path& file);
SceneKind sceneKindOf(const io::JsonValue& document, const std::string& fileName);

}  // namespace hbf::scene
