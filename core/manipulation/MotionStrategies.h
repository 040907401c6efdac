#pragma once

#include "collision/CollisionWorld.h"

#include <Eigen/Core>

#include <optional>
#include <string>

namespace hbf::planner {
struct SamplerContext;
}

namespace hbf::manipulation {

class ManipulationDomain;

// Finds a motion from `from` to `to` in a hand context and records it with its swept volumes
// (ManipulationDomain::addMotion): the motion strategies of MotionStrategies.cpp's table, tried in
// their declared order until one finds a path. The first ones avoid the movable objects where they
// stand in the state too (so the motion's CollisionFree preconditions hold there), the last ones
// plan against the fixtures only, as the paper does. Returns the motion's id, or -1 with `why`
// set. Counted and timed for the domain statistics.
int findMotion(ManipulationDomain& d, planner::SamplerContext& ctx, const Eigen::VectorXd& from,
               const Eigen::VectorXd& to, const std::optional<collision::Attachment>& held,
               std::string& why);

}  // namespace hbf::manipulation
