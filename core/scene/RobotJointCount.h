#pragma once

#include "scene/RobotSpec.h"
#include "scene/SceneLoader.h"

#include <cstddef>
#include <optional>

namespace hbf::scene {

// The number of joints of the robot a scene names, read from its URDF (a built-in one from
// resources/robots/, or the scene's own file). For SceneLoadOptions::robotJointCount, so that a
// configuration of the wrong length is reported at its line. Throws std::runtime_error when the
// URDF cannot be loaded (the loader reports it at the robot's field).
std::optional<std::size_t> robotJointCount(const RobotSpec& robot);

// The full checks, as `hbf validate`, `hbf plan` and the window load a scene: every mesh read
// with geometry::MeshLoader in a child process (geometry::IsolatedMeshImporter), and the robot's
// joint count from its URDF. One place, so that a bad
// file gets the same error everywhere (issue 7).
SceneLoadOptions fullLoadOptions();

}  // namespace hbf::scene
