#pragma once

#include "scene/Fixture.h"
#include "scene/GoalConstraint.h"
#include "scene/MovableObject.h"
#include "scene/PlannerSettings.h"
#include "scene/Region.h"
#include "scene/RobotSpec.h"

#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <vector>

namespace hbf::scene {

// A tabletop planning problem: robot, fixtures, regions, movable objects, goal and optional
// planner settings, in metres and radians (docs/scene-format.md). Plain data; the loader checks
// every invariant (unique ids, references resolve, finite sizes), so code given a loaded Scene
// may rely on them.
struct Scene {
    static constexpr int kFormatVersion = 1;

    std::string name;
    std::string description;
    RobotSpec robot;
    std::vector<Fixture> fixtures;
    std::vector<Region> regions;
    std::vector<MovableObject> objects;
    std::vector<GoalConstraint> goal;
    PlannerSettings planner;

    // The folder relative paths (meshes, URDF) resolve against; not part of equality.
    std::filesystem::path baseDir;

    const Fixture* findFixture(const std::string& id) const;
    const Region* findRegion(const std::string& id) const;
    const MovableObject* findObject(const std::string& id) const;

    // The world box of a region: an area spans [top, top + kAreaHeight] above its fixture's top.
    Eigen::AlignedBox3d regionBox(const Region& region) const;
    // World z of the top face of a fixture (its world bounds' max z).
    double fixtureTop(const Fixture& fixture) const;

    static constexpr double kAreaHeight = 0.3;

    bool operator==(const Scene& other) const;
};

}  // namespace hbf::scene
