#pragma once

#include <string>

namespace hbf::planner {

// Opaque data a domain attaches to an action (a trajectory, a grasp transform). The search never
// looks inside; plans carry it to playback. Shared and immutable.
class ActionPayload {
  public:
    virtual ~ActionPayload() = default;
    virtual std::string describe() const { return {}; }
};

}  // namespace hbf::planner
