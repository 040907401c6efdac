#include "GhostLayer.h"

#include "RobotNode.h"
#include "SceneGraph.h"
#include "manipulation/ManipulationPayload.h"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/LineWidth>

namespace hbf::gui {

namespace {
using manipulation::ManipulationActionKind;
using manipulation::ManipulationPayload;

const osg::Vec4 kRobotGhost(0.35f, 0.85f, 1.0f, 1.f);

// The tool's path through a motion, as a line: where the ghosts' hand went.
osg::ref_ptr<osg::Node> makePath(const std::vector<osg::Vec3>& points) {
    osg::ref_ptr<osg::Vec3Array> v = new osg::Vec3Array(points.begin(), points.end());
    osg::ref_ptr<osg::Geometry> g = new osg::Geometry;
    g->setVertexArray(v);
    osg::ref_ptr<osg::Vec4Array> c = new osg::Vec4Array;
    c->push_back(osg::Vec4(0.35f, 0.85f, 1.0f, 0.9f));
    g->setColorArray(c, osg::Array::BIND_OVERALL);
    g->addPrimitiveSet(new osg::DrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(v->size())));
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    geode->addDrawable(g);
    auto* state = geode->getOrCreateStateSet();
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    state->setAttributeAndModes(new osg::LineWidth(2.f));
    return geode;
}
}  // namespace

GhostLayer::GhostLayer() {
    root_ = new osg::Group;
    root_->setName("ghosts");
}

GhostLayer::~GhostLayer() = default;

void GhostLayer::setScene(std::shared_ptr<const scene::Scene> scene) {
    clear();
    scene_ = std::move(scene);
    if (!scene_) return;
    const scene::RobotSpec& spec = scene_->robot;
    const std::string key = spec.model.empty() ? "urdf:" + spec.urdfFile.string() : spec.model;
    if (key == robotKey_ && robot_) return;
    robotKey_ = key;
    robot_.reset();
    try {
        robot_ = std::make_unique<robot::RobotModel>(
            spec.model.empty() ? robot::RobotModel::fromUrdfFile(spec.urdfFile)
                               : robot::RobotModel::builtin(spec.model));
    } catch (const std::exception&) {
        // The renderer reports an undrawable robot already; the ghosts then show objects only.
        robotKey_.clear();
    }
}

void GhostLayer::clear() {
    root_->removeChildren(0, root_->getNumChildren());
    robotGhosts_ = objectGhosts_ = 0;
}

Eigen::VectorXd GhostLayer::initialConfiguration() const {
    if (static_cast<int>(scene_->robot.initial.size()) == robot_->dof())
        return Eigen::Map<const Eigen::VectorXd>(scene_->robot.initial.data(), robot_->dof());
    return robot_->middleConfiguration();
}

void GhostLayer::addRobot(const Eigen::VectorXd& q, float alpha) {
    if (!robot_ || q.size() != robot_->dof()) return;
    osg::Vec4 colour = kRobotGhost;
    colour.a() = alpha;
    RobotNode ghost(*robot_, colour);
    ghost.setConfiguration(q, scene_->robot.base.isometry());
    root_->addChild(ghost.node());
    ++robotGhosts_;
}

void GhostLayer::addObject(int object, const geometry::Pose& pose, float alpha) {
    if (object < 0 || static_cast<std::size_t>(object) >= scene_->objects.size()) return;
    const scene::MovableObject& o = scene_->objects[static_cast<std::size_t>(object)];
    const osg::Vec4 colour(float(o.color.r), float(o.color.g), float(o.color.b), alpha);
    root_->addChild(makePlacedShape(o.shape.shape, pose, colour));
    ++objectGhosts_;
}

bool GhostLayer::showAction(const planner::ActionPayload* payload) {
    clear();
    return addAction(payload);
}

int GhostLayer::showActions(const std::vector<const planner::ActionPayload*>& payloads) {
    clear();
    int n = 0;
    for (const planner::ActionPayload* p : payloads) n += addAction(p) ? 1 : 0;
    return n;
}

bool GhostLayer::addAction(const planner::ActionPayload* payload) {
    const auto* p = dynamic_cast<const ManipulationPayload*>(payload);
    if (!p || !scene_) return false;
    const geometry::Pose base = scene_->robot.base.isometry();
    const bool moving = p->kind == ManipulationActionKind::Move ||
                        p->kind == ManipulationActionKind::MoveHolding ||
                        p->kind == ManipulationActionKind::Push;
    if (!p->path.empty()) {
        if (moving && p->path.size() > 1) addRobot(p->path.front(), 0.15f);
        addRobot(p->path.back(), 0.4f);
        if (robot_ && p->path.size() > 1 && p->path.front().size() == robot_->dof()) {
            std::vector<osg::Vec3> points;
            for (const Eigen::VectorXd& q : p->path) {
                const Eigen::Vector3d t = robot_->toolPose(q, base).translation();
                points.emplace_back(float(t.x()), float(t.y()), float(t.z()));
            }
            root_->addChild(makePath(points));
        }
    }
    // The grasp: the object where the hand holds it at the action's (last) configuration.
    if (p->held && robot_ && !p->path.empty() && p->path.back().size() == robot_->dof()) {
        addObject(p->held->object, robot_->toolPose(p->path.back(), base) * p->held->grasp, 0.45f);
    }
    switch (p->kind) {
        case ManipulationActionKind::Place:
        case ManipulationActionKind::Stack:
            if (!p->held) addObject(p->object, p->objectAfter, 0.45f);
            break;
        case ManipulationActionKind::Push:
            addObject(p->object, p->objectBefore, 0.2f);
            addObject(p->object, p->objectAfter, 0.5f);
            break;
        case ManipulationActionKind::Pick:
            if (!p->held) addObject(p->object, p->objectBefore, 0.45f);
            break;
        case ManipulationActionKind::Clean:
        case ManipulationActionKind::Cook:
            addObject(p->object, p->objectBefore, 0.45f);
            break;
        default: break;
    }
    return true;
}

bool GhostLayer::showState(const std::vector<const planner::ActionPayload*>& actionsFromRoot) {
    clear();
    if (!scene_) return false;
    const geometry::Pose base = scene_->robot.base.isometry();
    Eigen::VectorXd q = robot_ ? initialConfiguration() : Eigen::VectorXd();
    std::vector<geometry::Pose> poses;
    for (const scene::MovableObject& o : scene_->objects) poses.push_back(o.pose.isometry());
    std::optional<collision::Attachment> held;
    // The effects of each tabletop action (docs/manipulation.md), replayed from the initial state.
    for (const planner::ActionPayload* payload : actionsFromRoot) {
        const auto* p = dynamic_cast<const ManipulationPayload*>(payload);
        if (!p) return false;
        if (!p->path.empty()) q = p->path.back();
        const auto valid = [&](int o) { return o >= 0 && static_cast<std::size_t>(o) < poses.size(); };
        switch (p->kind) {
            case ManipulationActionKind::Pick:
                held = p->held;
                break;
            case ManipulationActionKind::Place:
            case ManipulationActionKind::Stack:
                if (valid(p->object)) poses[static_cast<std::size_t>(p->object)] = p->objectAfter;
                held.reset();
                break;
            case ManipulationActionKind::Push:
                if (valid(p->object)) poses[static_cast<std::size_t>(p->object)] = p->objectAfter;
                break;
            default: break;
        }
    }
    if (robot_) addRobot(q, 0.4f);
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const int o = static_cast<int>(i);
        if (held && held->object == o) {
            if (robot_ && q.size() == robot_->dof()) addObject(o, robot_->toolPose(q, base) * held->grasp, 0.5f);
            continue;
        }
        addObject(o, poses[i], 0.45f);
    }
    return true;
}

}  // namespace hbf::gui
