#include "manipulation/GraspGenerator.h"

#include "manipulation/ManipulationWorld.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hbf::manipulation {

std::vector<geometry::Pose> candidateGrasps(const ManipulationWorld& world, int object) {
    std::vector<geometry::Pose> out;
    if (world.isPusher()) return out;
    const Eigen::AlignedBox3d b = world.objectShape(object).localBounds();
    const double top = b.max().z();
    const double height = b.max().z() - b.min().z();
    const ManipulationParams& pm = world.params();
    // Fingertips reach at most the grasp depth (or half the height) below the top: clear of the
    // support.
    const double depth = std::min(0.5 * height, pm.graspDepth);
    const geometry::ShapeKind kind = world.objectShape(object).kind;
    const double step = kind == geometry::ShapeKind::Cylinder || kind == geometry::ShapeKind::Sphere
                            ? pm.roundGraspYawStep
                            : pm.topGraspYawStep;
    const int yaws = std::max(1, static_cast<int>(std::lround(std::numbers::pi / step)));
    for (int k = 0; k < yaws; ++k) {
        const double yaw = k * std::numbers::pi / yaws;
        geometry::Pose g = geometry::Pose::Identity();
        g.linear() = robot::IkTarget::topDownRotation(yaw);
        g.translation() = Eigen::Vector3d(0, 0, top - depth);
        if (world.fingersFit(object, g.linear().col(1))) out.push_back(g);
    }
    if (world.topGraspsOnly()) return out;
    // Side grasps: the tool's z axis horizontal, pointing into the object from each of its four
    // sides, fingers closing horizontally, at the height of the centre.
    const double zc = 0.5 * (b.min().z() + b.max().z());
    const int sides =
        std::max(1, static_cast<int>(std::lround(2 * std::numbers::pi / pm.sideGraspYawStep)));
    for (int k = 0; k < sides; ++k) {
        const double a = k * (2 * std::numbers::pi) / sides;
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
    return out;
}

}  // namespace hbf::manipulation
