#include "manipulation/ManipulationWorld.h"

#include "collision/RobotGeometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hbf::manipulation {
namespace {

// How far an object's bottom may sit from its support's top and still rest on it: the collision
// world's penetration tolerance (touching is free, CollisionOptions::tolerance).
constexpr double kRestTolerance = 1e-4;
// A hand shape counts as a finger when it reaches within this of the tool frame's depth (the
// fingertips are at the tool frame), m: a measurement of the hand's geometry.
constexpr double kFingerReach = 0.01;

Eigen::VectorXd toVector(const std::vector<double>& v) {
    Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) out[static_cast<Eigen::Index>(i)] = v[i];
    return out;
}

}  // namespace

std::shared_ptr<const ManipulationWorld> ManipulationWorld::create(const scene::Scene& scene,
                                                                   ManipulationParams params) {
    std::shared_ptr<ManipulationWorld> w(new ManipulationWorld());
    w->scene_ = scene;
    w->params_ = params;
    const scene::RobotSpec& spec = scene.robot;
    if (!spec.model.empty()) {
        w->robot_ =
            std::make_shared<const robot::RobotModel>(robot::RobotModel::builtin(spec.model));
    } else {
        w->robot_ = std::make_shared<const robot::RobotModel>(
            robot::RobotModel::fromUrdfFile(spec.urdfFile));
    }
    const robot::RobotModel& model = *w->robot_;
    w->base_ = spec.base.isometry();
    if (static_cast<int>(spec.initial.size()) != model.dof()) {
        throw std::invalid_argument(
            "scene '" + scene.name + "': robot.initial has " + std::to_string(spec.initial.size()) +
            " values, robot '" + model.name() + "' has " + std::to_string(model.dof()) + " joints");
    }
    w->initial_ = toVector(spec.initial);
    w->home_ = spec.home ? toVector(*spec.home) : w->initial_;
    if (w->home_.size() != w->initial_.size()) {
        throw std::invalid_argument("scene '" + scene.name +
                                    "': robot.home has the wrong number of values");
    }
    w->capabilities_ = spec.effectiveCapabilities();

    for (const scene::Fixture& f : scene.fixtures)
        w->collision_.addFixture(f.id, f.shape.shape, f.pose.isometry());
    for (const scene::MovableObject& o : scene.objects) {
        if (o.shape.shape.kind == geometry::ShapeKind::Mesh && !o.shape.shape.mesh) {
            throw std::invalid_argument(
                "object '" + o.id +
                "': its mesh was not loaded (load the scene with a mesh importer)");
        }
        w->shapes_.push_back(o.shape.shape);
        w->collision_.addObject(o.id, o.shape.shape);
    }
    w->collision_.setRobot(collision::RobotGeometry::fromModel(w->robot_, w->base_));
    motion::MotionOptions mo;
    mo.resolution = w->params_.motionResolution;
    mo.checkBudget = w->params_.rrtCheckBudget;
    w->motion_ = std::make_unique<motion::MotionPlanner>(w->collision_, mo);
    // Tight tolerances: an object placed at Pose(q, o, g) must land on the sampled stable pose to
    // well under the collision tolerance (0.1 mm), or it would sink into its support.
    robot::IkOptions io;
    io.positionTolerance = w->params_.ikTolerance;
    io.orientationTolerance = w->params_.ikTolerance;
    io.maxIterations = w->params_.ikIterations;
    io.maxAttempts = w->canGrasp() ? w->params_.ikRestarts : w->params_.ikPositionOnlyRestarts;
    w->ik_ = std::make_unique<robot::InverseKinematics>(*w->robot_, io);
    // The hand in the tool frame, from the robot's geometry at home (the hand is rigid).
    {
        const collision::RobotGeometry& g = w->collision_.robot();
        std::vector<geometry::Pose> links;
        g.linkPoses(w->home_, links);
        const geometry::Pose toolInv = w->toolPose(w->home_).inverse();
        double left = 1e9, right = 1e9;  // nearest finger faces on +y and -y
        for (const auto& s : g.shapes) {
            if (std::find(g.handLinks.begin(), g.handLinks.end(), s.link) == g.handLinks.end())
                continue;
            const Eigen::AlignedBox3d box =
                s.shape.worldBounds(toolInv * links[static_cast<size_t>(s.link)] * s.origin);
            w->handBoxes_.push_back(box);
            // Fingers are the shapes on one side of the closing axis that reach the tool's depth.
            if (box.min().y() > 0.0 && box.max().z() > -kFingerReach)
                left = std::min(left, box.min().y());
            if (box.max().y() < 0.0 && box.max().z() > -kFingerReach)
                right = std::min(right, -box.max().y());
        }
        if (left < 1e9 && right < 1e9) w->handOpening_ = left + right;
        if (w->capabilities_.fingerGap) w->handOpening_ = *w->capabilities_.fingerGap;
    }
    for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
        w->pushOnly_.push_back(w->canGrasp() && w->handOpening_ > 0.0 &&
                               !w->fingersFit(o, Eigen::Vector3d::UnitX()) &&
                               !w->fingersFit(o, Eigen::Vector3d::UnitY()));
    }
    for (size_t i = 0; i < scene.fixtures.size(); ++i) {
        const auto role = scene.fixtures[i].role;
        if (role == scene::FixtureRole::Table || role == scene::FixtureRole::Shelf)
            w->supports_.push_back(static_cast<int>(i));
    }
    return w;
}

int ManipulationWorld::objectIndex(const std::string& id) const {
    for (size_t i = 0; i < scene_.objects.size(); ++i) {
        if (scene_.objects[i].id == id) return static_cast<int>(i);
    }
    return -1;
}

int ManipulationWorld::regionIndex(const std::string& id) const {
    for (size_t i = 0; i < scene_.regions.size(); ++i) {
        if (scene_.regions[i].id == id) return static_cast<int>(i);
    }
    return -1;
}

int ManipulationWorld::fixtureIndex(const std::string& id) const {
    for (size_t i = 0; i < scene_.fixtures.size(); ++i) {
        if (scene_.fixtures[i].id == id) return static_cast<int>(i);
    }
    return -1;
}

bool ManipulationWorld::fingersFit(int i, const Eigen::Vector3d& axis) const {
    if (handOpening_ <= 0.0) return true;  // no fingers measured: nothing to refuse
    const geometry::Shape& s = objectShape(i);
    double width = 0.0;
    if (s.kind == geometry::ShapeKind::Cylinder || s.kind == geometry::ShapeKind::Sphere ||
        s.kind == geometry::ShapeKind::Capsule) {
        width = 2.0 * s.radius;
    } else {
        const Eigen::Vector3d size = s.localBounds().sizes();
        width = std::abs(axis.x()) * size.x() + std::abs(axis.y()) * size.y() +
                std::abs(axis.z()) * size.z();
    }
    return width + params_.fingerClearance <= handOpening_;
}

double ManipulationWorld::footprintRadius(int i) const {
    const Eigen::AlignedBox3d b = objectShape(i).localBounds();
    const double hx = std::max(std::abs(b.min().x()), std::abs(b.max().x()));
    const double hy = std::max(std::abs(b.min().y()), std::abs(b.max().y()));
    return std::sqrt(hx * hx + hy * hy);
}

double ManipulationWorld::topOf(int i, const geometry::Pose& pose) const {
    return objectShape(i).worldBounds(pose).max().z();
}

bool ManipulationWorld::inRegion(int object, const geometry::Pose& pose, int region) const {
    const Eigen::AlignedBox3d box = scene_.regionBox(this->region(region));
    const Eigen::AlignedBox3d b = objectShape(object).worldBounds(pose);
    const Eigen::Vector3d slack(1e-9, 1e-9, kRestTolerance);
    return (b.min().array() >= (box.min() - slack).array()).all() &&
           (b.max().array() <= (box.max() + slack).array()).all();
}

Eigen::AlignedBox3d ManipulationWorld::fixtureTopBox(int fixture) const {
    const scene::Fixture& f = scene_.fixtures.at(static_cast<size_t>(fixture));
    const Eigen::AlignedBox3d b = f.shape.shape.worldBounds(f.pose.isometry());
    return {Eigen::Vector3d(b.min().x(), b.min().y(), b.max().z()), b.max()};
}

int ManipulationWorld::supportUnder(int object, const geometry::Pose& pose) const {
    const double bottom = objectShape(object).worldBounds(pose).min().z();
    for (int f : supports_) {
        const Eigen::AlignedBox3d top = fixtureTopBox(f);
        if (std::abs(bottom - top.max().z()) > kRestTolerance) continue;
        const Eigen::Vector3d c = pose.translation();
        if (c.x() >= top.min().x() && c.x() <= top.max().x() && c.y() >= top.min().y() &&
            c.y() <= top.max().y())
            return f;
    }
    return -1;
}

bool ManipulationWorld::restsOnObject(int a, const geometry::Pose& pa, int b,
                                      const geometry::Pose& pb) const {
    const Eigen::AlignedBox3d ba = objectShape(a).worldBounds(pa);
    const Eigen::AlignedBox3d bb = objectShape(b).worldBounds(pb);
    if (std::abs(ba.min().z() - bb.max().z()) > kRestTolerance) return false;
    const Eigen::Vector3d c = pa.translation();
    return c.x() >= bb.min().x() && c.x() <= bb.max().x() && c.y() >= bb.min().y() &&
           c.y() <= bb.max().y();
}

}  // namespace hbf::manipulation
