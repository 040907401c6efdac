#include "manipulation/GraspGenerator.h"

#include "manipulation/ManipulationWorld.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hbf::manipulation {

namespace {

using scene::GraspDirection;

// The tool pointing down at yaws a fixed angular step apart over a half turn (a two-finger hand
// is symmetric), fingertips the grasp depth (at most half the height) below the top.
void topGrasps(const ManipulationWorld& world, int object, std::vector<geometry::Pose>& out) {
    const ManipulationParams& pm = world.params();
    const Eigen::AlignedBox3d b = world.objectShape(object).localBounds();
    const double depth = std::min(0.5 * (b.max().z() - b.min().z()), pm.graspDepth);
    const geometry::ShapeKind kind = world.objectShape(object).kind;
    const double step = kind == geometry::ShapeKind::Cylinder || kind == geometry::ShapeKind::Sphere
                            ? pm.roundGraspYawStep
                            : pm.topGraspYawStep;
    const int yaws = std::max(1, static_cast<int>(std::lround(std::numbers::pi / step)));
    for (int k = 0; k < yaws; ++k) {
        const double yaw = k * std::numbers::pi / yaws;
        geometry::Pose g = geometry::Pose::Identity();
        g.linear() = robot::IkTarget::topDownRotation(yaw);
        g.translation() = Eigen::Vector3d(0, 0, b.max().z() - depth);
        if (world.fingersFit(object, g.linear().col(1))) out.push_back(g);
    }
}

// The directions around the object a side or diagonal grasp comes from, a fixed step apart.
std::vector<double> sideAngles(const ManipulationParams& pm) {
    const int n =
        std::max(1, static_cast<int>(std::lround(2 * std::numbers::pi / pm.sideGraspYawStep)));
    std::vector<double> out;
    for (int k = 0; k < n; ++k) out.push_back(k * (2 * std::numbers::pi) / n);
    return out;
}

// The tool's z axis horizontal, pointing into the object from each direction, fingers closing
// horizontally, at the height of the centre, the grasp depth into the object.
void sideGrasps(const ManipulationWorld& world, int object, std::vector<geometry::Pose>& out) {
    const ManipulationParams& pm = world.params();
    const Eigen::AlignedBox3d b = world.objectShape(object).localBounds();
    const double zc = 0.5 * (b.min().z() + b.max().z());
    for (const double a : sideAngles(pm)) {
        const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0.0);  // approach direction
        const double half = std::abs(dir.x()) > 0.5 ? b.max().x() : b.max().y();
        Eigen::Matrix3d r;
        const Eigen::Vector3d zAxis = dir;
        const Eigen::Vector3d xAxis = Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d yAxis = zAxis.cross(xAxis);
        r.col(0) = xAxis;
        r.col(1) = yAxis;
        r.col(2) = zAxis;
        geometry::Pose g = geometry::Pose::Identity();
        g.linear() = r;
        g.translation() = -dir * (half - std::min(half, pm.graspDepth)) + Eigen::Vector3d(0, 0, zc);
        if (world.fingersFit(object, g.linear().col(1))) out.push_back(g);
    }
}

// The tool's z axis tilted down into the object's upper edge from each direction, fingers closing
// horizontally, the fingertips the grasp depth inside both the side and the top.
void diagonalGrasps(const ManipulationWorld& world, int object, std::vector<geometry::Pose>& out) {
    const ManipulationParams& pm = world.params();
    const Eigen::AlignedBox3d b = world.objectShape(object).localBounds();
    const double depth = std::min(0.5 * (b.max().z() - b.min().z()), pm.graspDepth);
    const double tilt = pm.diagonalGraspTilt;
    for (const double a : sideAngles(pm)) {
        const Eigen::Vector3d horizontal(std::cos(a), std::sin(a), 0.0);
        const double half = std::abs(horizontal.x()) > 0.5 ? b.max().x() : b.max().y();
        const Eigen::Vector3d zAxis =
            std::cos(tilt) * horizontal - std::sin(tilt) * Eigen::Vector3d::UnitZ();
        const Eigen::Vector3d yAxis = horizontal.cross(Eigen::Vector3d::UnitZ());
        Eigen::Matrix3d r;
        r.col(0) = yAxis.cross(zAxis);
        r.col(1) = yAxis;
        r.col(2) = zAxis;
        geometry::Pose g = geometry::Pose::Identity();
        g.linear() = r;
        g.translation() = -horizontal * (half - std::min(half, pm.graspDepth)) +
                          Eigen::Vector3d(0, 0, b.max().z() - depth);
        if (world.fingersFit(object, g.linear().col(1))) out.push_back(g);
    }
}

}  // namespace

std::vector<geometry::Pose> candidateGrasps(const ManipulationWorld& world, int object) {
    std::vector<geometry::Pose> out;
    const scene::RobotCapabilities& can = world.capabilities();
    if (can.graspsFrom(GraspDirection::Top)) topGrasps(world, object, out);
    if (can.graspsFrom(GraspDirection::Side)) sideGrasps(world, object, out);
    if (can.graspsFrom(GraspDirection::Diagonal)) diagonalGrasps(world, object, out);
    return out;
}

}  // namespace hbf::manipulation
