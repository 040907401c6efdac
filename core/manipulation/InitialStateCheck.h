#pragma once

#include <string>
#include <vector>

namespace hbf::manipulation {

class ManipulationWorld;

// One problem of a scene's initial state, with the bodies it names (scene ids, "robot").
struct SceneFinding {
    // Error: no plan can start from this state (the robot is in collision, two objects
    // interpenetrate). Warning: the state can be meant but is probably a mistake (an object that
    // rests on nothing: floating, or sunk into its support).
    enum class Severity { Warning, Error };
    Severity severity = Severity::Warning;
    std::vector<std::string> bodies;
    std::string message;  // one line, no trailing newline
};

// The initial state's checks, in a fixed order (the robot, then each object by index): the robot
// at its initial configuration against itself, the fixtures and the objects; each object against
// the fixtures and the objects after it; each object resting on a support fixture or on another
// object (ManipulationWorld::supportUnder / restsOnObject), else by how much it floats above or
// sinks into what is under it.
std::vector<SceneFinding> checkInitialState(const ManipulationWorld& world);

const char* toString(SceneFinding::Severity severity);  // "warning" | "error"

}  // namespace hbf::manipulation
