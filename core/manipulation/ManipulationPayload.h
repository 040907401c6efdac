#pragma once

#include "collision/CollisionWorld.h"
#include "geometry/Pose.h"
#include "planner/model/ActionPayload.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace hbf::manipulation {

enum class ManipulationActionKind { Move, MoveHolding, Pick, Place, Push, Stack, Clean, Cook };

const char* toString(ManipulationActionKind kind);

// What playback and the independent validator need from one tabletop action: the robot's
// configurations over time, the object in the hand, and the poses of a picked, placed or pushed
// object. Immutable once the sampler has built it.
class ManipulationPayload final : public planner::ActionPayload {
  public:
    ManipulationActionKind kind = ManipulationActionKind::Move;
    // Joint-space waypoints joined by straight segments; Pick/Place/Stack: the one configuration.
    std::vector<Eigen::VectorXd> path;
    // MoveHolding: the object carried (pose = tool pose * grasp). Pick/Place/Stack: the grasp.
    std::optional<collision::Attachment> held;
    int object = -1;  // Pick, Place, Stack, Push, Clean, Cook
    geometry::Pose objectBefore = geometry::Pose::Identity();
    geometry::Pose objectAfter = geometry::Pose::Identity();
    // Push: the pushed object's pose at each waypoint of `path` (it moves rigidly with the pusher
    // between consecutive waypoints whose poses differ).
    std::vector<geometry::Pose> objectPath;
    int base = -1;    // Stack: the object below
    int region = -1;  // Clean, Cook: the sink or stove region

    std::string describe() const override;
};

}  // namespace hbf::manipulation
