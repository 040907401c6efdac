#pragma once
// Changes to a scene that cannot matter to its solvability (issue 7's invariances), shared by
// InvarianceTest (the shipped scenes) and RandomSceneTest (generated ones).
#include "scene/Scene.h"

#include <Eigen/Core>

#include <string>

namespace hbf::test {

inline scene::ScenePose moved(const scene::ScenePose& pose, const Eigen::Vector3d& by) {
    geometry::Pose t = pose.isometry();
    t.translation() += by;
    return scene::ScenePose::fromIsometry(t);
}

// The whole world moved rigidly: robot base, fixtures, objects and regions.
inline scene::Scene translated(scene::Scene scene, const Eigen::Vector3d& by) {
    scene.robot.base = moved(scene.robot.base, by);
    for (auto& f : scene.fixtures) f.pose = moved(f.pose, by);
    for (auto& o : scene.objects) o.pose = moved(o.pose, by);
    for (auto& r : scene.regions) {
        // Areas are x-y rectangles on their fixture's top (which moves with the fixture).
        const Eigen::Vector3d shift =
            r.kind == scene::Region::Kind::Area ? Eigen::Vector3d(by.x(), by.y(), 0.0) : by;
        r.min += shift;
        r.max += shift;
    }
    return scene;
}

// Every object renamed, the goal following.
inline scene::Scene renamed(scene::Scene scene) {
    auto rename = [](std::string& id) {
        if (!id.empty()) id = "renamed_" + id;
    };
    auto isObject = [&](const std::string& id) { return scene.findObject(id) != nullptr; };
    for (auto& g : scene.goal) {
        if (isObject(g.object)) rename(g.object);
        if (isObject(g.base)) rename(g.base);
    }
    for (auto& o : scene.objects) rename(o.id);
    return scene;
}

// A 0.3 m box far behind the robot's base, out of every reach over the table.
inline scene::Scene withFarObstacle(scene::Scene scene) {
    scene::Fixture far;
    far.id = "far_obstacle";
    far.role = scene::FixtureRole::Obstacle;
    far.shape.shape = geometry::Shape::box(0.3, 0.3, 0.3);
    const Eigen::Vector3d base = scene.robot.base.isometry().translation();
    far.pose = scene::ScenePose::fromRpy(base + Eigen::Vector3d(-3.0, -3.0, 0.15));
    scene.fixtures.push_back(far);
    return scene;
}

}  // namespace hbf::test
