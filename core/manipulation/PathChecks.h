#pragma once

#include "collision/CollisionWorld.h"
#include "manipulation/LazySweep.h"
#include "planner/model/State.h"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hbf::manipulation {

class ManipulationDomain;
class ManipulationWorld;

// Collision questions the stages share: every accepted motion and sweep is checked at the motion
// planner's certified resolution (4x its search resolution), the density the independent validator
// re-checks at.
double checkResolution(const ManipulationWorld& w);

// The movable objects at their poses in a state (the held one and `exclude` left out).
std::vector<collision::ObjectPlacement> objectsIn(const ManipulationDomain& d,
                                                  const planner::State& s, int exclude = -1);

// The name of what the robot hits at q ("table", "B"), or "itself".
std::string blockerAt(const ManipulationWorld& w, const Eigen::VectorXd& q,
                      const std::optional<collision::Attachment>& held,
                      std::span<const collision::ObjectPlacement> objects);

// Whether the straight segment a-b is free of fixtures, self-collision and the given objects, at
// the certified (validator's) resolution: every sample of Trajectory::densify, tested or proven
// free by CollisionWorld::checkSegment's clearance bound. Within the joint limits when both ends
// are (the limits are a box). `blocker` names what is hit when it is not free.
bool segmentFree(const ManipulationWorld& w, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                 const std::optional<collision::Attachment>& held,
                 std::span<const collision::ObjectPlacement> objects,
                 std::string* blocker = nullptr);

// segmentFree for every segment of a path.
bool pathFree(const ManipulationWorld& w, const std::vector<Eigen::VectorXd>& path,
              const std::optional<collision::Attachment>& held,
              std::span<const collision::ObjectPlacement> objects);

// The volume a path sweeps, sampled at the certified resolution.
std::shared_ptr<const LazySweep> sweepOf(const ManipulationDomain& d,
                                         const std::vector<Eigen::VectorXd>& path,
                                         const std::optional<collision::Attachment>& held);

// "f(a, b, c)": an action's display name.
std::string callName(const char* f, std::initializer_list<std::string> args);

}  // namespace hbf::manipulation
