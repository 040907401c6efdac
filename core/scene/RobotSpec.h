#pragma once

#include "scene/RobotCapabilities.h"
#include "scene/ScenePose.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hbf::scene {

// Which robot, where its base stands, and its joint values. Exactly one of `model` (a built-in:
// "pusher", "gripper", "panda") and `urdf` (a path relative to the scene's folder) is set.
struct RobotSpec {
    std::string model;
    std::string urdf;                // as written
    std::filesystem::path urdfFile;  // resolved
    ScenePose base;
    std::vector<double> initial;  // joint values, metres or radians per joint
    std::optional<std::vector<double>> home;
    // The scene's `capabilities` block, completed with the model's own for the fields it leaves
    // out; nullopt when the scene declares none.
    std::optional<RobotCapabilities> capabilities;

    // The declared capabilities, else the built-in model's, else a URDF robot's default.
    RobotCapabilities effectiveCapabilities() const;

    bool operator==(const RobotSpec& other) const;
};

// The built-in robot names, in the order documented.
const std::vector<std::string>& builtInRobotModels();

}  // namespace hbf::scene
