#pragma once

#include <optional>
#include <string>

namespace hbf::scene {

// What a problem file describes. A tabletop scene (this folder) is the default when a file has
// no "kind"; a blocksworld problem is the planner's discrete kind, read by its own loader.
enum class SceneKind { Tabletop, Blocksworld };

const char* toString(SceneKind kind);
std::optional<SceneKind> sceneKindFromString(const std::string& name);

}  // namespace hbf::scene
