#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hbf::scene {

// The ways a hand can come to a grasp: from above (the tool pointing down), from a side (the tool
// horizontal), or diagonally (the tool tilted down into a side).
enum class GraspDirection { Top, Side, Diagonal };

const char* toString(GraspDirection d);
// "top", "side", "diagonal", in that order.
const std::vector<std::string>& graspDirectionNames();

// What a robot can do to the objects, declared (by the built-in model's table, or by the scene's
// `robot.capabilities` block) rather than guessed from its kinematics (docs/scene-format.md).
struct RobotCapabilities {
    bool grasp = true;  // picks and places objects
    // Pushes objects: with the tool when it cannot grasp (the disk pusher), else with the hand,
    // only the objects no grasp fits.
    bool push = true;
    // How the hand may come to a grasp (empty when it cannot grasp).
    std::vector<GraspDirection> graspDirections{GraspDirection::Top, GraspDirection::Side};
    // A jointed arm: its hand moves on curves along straight joint-space lines, so it leaves and
    // enters every grasp through its retreat, and keeps free placements away from its base. False
    // for a Cartesian robot (the gantry gripper, the pusher), whose joint lines are hand lines.
    bool articulated = true;
    // The free gap between the fingers, m; nullopt: measured from the hand's geometry.
    std::optional<double> fingerGap;

    bool graspsFrom(GraspDirection d) const;
    bool operator==(const RobotCapabilities& other) const = default;
};

// The declared capabilities of a built-in robot model ("pusher", "gripper", "panda").
RobotCapabilities builtInCapabilities(const std::string& model);

// The capabilities of a URDF robot whose scene declares none: a general arm (grasps from the top
// and the sides, pushes what no grasp fits, articulated, finger gap measured); docs/decisions/0031.
RobotCapabilities defaultUrdfCapabilities();

}  // namespace hbf::scene
