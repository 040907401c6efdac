#include "scene/RobotCapabilities.h"

#include <algorithm>
#include <stdexcept>

namespace hbf::scene {

const char* toString(GraspDirection d) {
    switch (d) {
        case GraspDirection::Top:
            return "top";
        case GraspDirection::Side:
            return "side";
        case GraspDirection::Diagonal:
            return "diagonal";
    }
    return "top";
}

const std::vector<std::string>& graspDirectionNames() {
    static const std::vector<std::string> names = {"top", "side", "diagonal"};
    return names;
}

bool RobotCapabilities::graspsFrom(GraspDirection d) const {
    return grasp &&
           std::find(graspDirections.begin(), graspDirections.end(), d) != graspDirections.end();
}

RobotCapabilities builtInCapabilities(const std::string& model) {
    RobotCapabilities c;
    if (model == "pusher") {
        // A disk moved in the plane: it pushes everything and grasps nothing.
        c.grasp = false;
        c.graspDirections.clear();
        c.articulated = false;
    } else if (model == "gripper") {
        // A floating x-y-z-yaw gripper: it cannot tilt its tool, so top grasps only.
        c.graspDirections = {GraspDirection::Top};
        c.articulated = false;
        c.fingerGap = 0.1;
    } else if (model == "panda") {
        c.fingerGap = 0.08;
    } else {
        throw std::invalid_argument("unknown built-in robot model '" + model + "'");
    }
    return c;
}

RobotCapabilities defaultUrdfCapabilities() {
    return RobotCapabilities{};
}

}  // namespace hbf::scene
