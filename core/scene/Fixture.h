#pragma once

#include "scene/Color.h"
#include "scene/ScenePose.h"
#include "scene/ShapeSpec.h"

#include <string>

namespace hbf::scene {

// What a fixture is for; all are static obstacles to the motion planner, the role only informs
// viewers and the region checks (a region lies on a fixture's top surface).
enum class FixtureRole { Table, Wall, Shelf, Obstacle };

const char* toString(FixtureRole role);

// A static body: table, cabinet wall, shelf, ... Never moved by the robot.
struct Fixture {
    std::string id;
    FixtureRole role = FixtureRole::Obstacle;
    ShapeSpec shape;
    ScenePose pose;
    Color color{0.6, 0.6, 0.6, 1.0};

    bool operator==(const Fixture&) const = default;
};

}  // namespace hbf::scene
