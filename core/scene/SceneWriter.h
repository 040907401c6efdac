#pragma once

#include "scene/Scene.h"

#include <filesystem>
#include <string>

namespace hbf::scene {

// The canonical text of a scene: fixed key order, shortest round-trip numbers, fixed layout
// (io::writeJson). parseScene(serializeScene(s)) == s, and serializeScene(loadScene(f)) is f's
// bytes for any file this function wrote.
std::string serializeScene(const Scene& scene);

// Writes the scene atomically (io::writeFileAtomically): a failure leaves the old file intact and
// throws SceneError naming the file and the reason. When the scene was loaded from another folder
// (Scene::baseDir), relative mesh and URDF paths are rewritten to stay valid from the new folder;
// a file that would end up outside the new folder is refused.
void saveScene(const Scene& scene, const std::filesystem::path& file);

}  // namespace hbf::scene
