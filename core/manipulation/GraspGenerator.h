#pragma once

#include "geometry/Pose.h"

#include <vector>

namespace hbf::manipulation {

class ManipulationWorld;

// The grasp generator: the grasps the domain offers for an object, as tool frames in the object's
// frame (docs/manipulation.md, "Samplers"), for each grasp direction the robot declares
// (scene::RobotCapabilities): top grasps (the tool pointing down, at yaws a fixed angular step
// apart), side grasps (the tool horizontal, into the object from directions a fixed step apart)
// and diagonal grasps (the tool tilted down into the upper edge). A grasp whose closing width does
// not fit between the fingers is left out; a robot that cannot grasp gets none.
std::vector<geometry::Pose> candidateGrasps(const ManipulationWorld& world, int object);

}  // namespace hbf::manipulation
