#pragma once

#include "planio/PlanFile.h"

#include <string>
#include <vector>

namespace hbf::manipulation {
class ManipulationWorld;
}

namespace hbf::planio {

// One plan action as a person would say it, and the raw values behind the words.
struct ActionWords {
    // One line: "Push B 18 cm towards +y", "Pick A (top grasp)", "Place A in goal",
    // "Move to grasp A", "Stack a on b".
    std::string text;
    // Several lines: the planner's name of the action, its template and arguments, and what its
    // motion records (object poses before and after, the grasp, the number of waypoints).
    std::string details;
};

// Every action of a plan in words, in plan order. Words come from the plan's own values: a
// push's distance and direction from the object's poses before and after, a grasp's kind from the
// tool's approach axis in the world (top: pointing down; side: horizontal; else diagonal), a move's
// purpose from the action after it (a move to a pick is "Move to grasp A"; one that ends where the
// plan began is "Move back to the start"). A tabletop plan's places are named through `world`
// (the regions and support fixtures of the plan's scene); without it they are coordinates. A
// discrete plan (blocksworld) reads its actions' names ("stack(a, b)" is "Stack a on b"). An
// action the describer does not know keeps its planner name as its text.
std::vector<ActionWords> describePlan(const PlanFile& plan,
                                      const manipulation::ManipulationWorld* world = nullptr);

// Direction words for a displacement in the table's plane: the nearest of the eight directions
// "+x", "+x+y", "+y", "-x+y", "-x", "-x-y", "-y", "+x-y".
std::string planeDirection(double dx, double dy);

// A length for people: "18 cm", "4 mm", "1.25 m".
std::string lengthText(double metres);

}  // namespace hbf::planio
