#pragma once

#include "geometry/Pose.h"

#include <vector>

namespace hbf::manipulation {

class ManipulationWorld;

// The grasp generator: the grasps the domain offers for an object, as tool frames in the object's
// frame (docs/manipulation.md, "Samplers"). Top grasps (the tool pointing down, at yaws a fixed
// angular step apart) for every robot that grasps, side grasps (the tool horizontal, into each of
// the object's four sides) for those that can hold the tool sideways; a grasp whose closing width
// does not fit between the fingers is left out.
std::vector<geometry::Pose> candidateGrasps(const ManipulationWorld& world, int object);

}  // namespace hbf::manipulation
