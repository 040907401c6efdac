#include "PlanAnimation.h"

#include "RobotNode.h"
#include "SceneGraph.h"
#include "manipulation/ManipulationPayload.h"
#include "manipulation/TabletopProblem.h"
#include "planio/PlanReader.h"
#include "planio/PlanReplay.h"
#include "planio/SceneHash.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>

namespace hbf::gui {

namespace {
using manipulation::ManipulationActionKind;
using manipulation::ManipulationPayload;

bool isMotion(ManipulationActionKind k) {
    return k == ManipulationActionKind::Move || k == ManipulationActionKind::MoveHolding ||
           k == ManipulationActionKind::Push;
}

geometry::Pose interpolate(const geometry::Pose& a, const geometry::Pose& b, double f) {
    const Eigen::Quaterniond qa(a.rotation()), qb(b.rotation());
    geometry::Pose p = geometry::Pose::Identity();
    p.linear() = qa.slerp(f, qb).toRotationMatrix();
    p.translation() = (1 - f) * a.translation() + f * b.translation();
    return p;
}
}  // namespace

struct PlanAnimation::Step {
    std::shared_ptr<const ManipulationPayload> payload;
    double start = 0, duration = 0;
    std::vector<double> cumulative;  // arc length at each waypoint
    // The world when the action begins.
    Eigen::VectorXd q;
    std::vector<geometry::Pose> poses;
    std::optional<collision::Attachment> held;
};

std::unique_ptr<robot::RobotModel> loadSceneRobot(const scene::RobotSpec& spec) {
    return std::make_unique<robot::RobotModel>(spec.model.empty()
                                                   ? robot::RobotModel::fromUrdfFile(spec.urdfFile)
                                                   : robot::RobotModel::builtin(spec.model));
}

std::unique_ptr<PlanAnimation> loadPlanAnimation(std::shared_ptr<const scene::Scene> scene,
                                                 const std::string& sceneFile,
                                                 const std::string& planFile) {
    const planio::PlanFile plan = planio::loadPlan(planFile);
    if (plan.sceneKind != "tabletop")
        throw std::invalid_argument(planFile + ": a " + plan.sceneKind +
                                    " plan has no motion to animate (only tabletop plans do)");
    if (!sceneFile.empty() && !plan.sceneHash.empty()) {
        const std::string hash = planio::sceneFileHash(sceneFile);
        if (hash != plan.sceneHash)
            throw std::invalid_argument(
                planFile + ": scene_hash: the plan was made for another scene (" + plan.sceneHash +
                "), not for " + sceneFile + " (" + hash + ")");
    }
    const manipulation::TabletopProblem tp = manipulation::buildTabletopProblem(*scene);
    const std::vector<planner::Action> actions =
        planio::replayTabletop(plan, tp.domain->world(), planFile);
    std::vector<std::shared_ptr<const planner::ActionPayload>> payloads;
    std::vector<std::string> names;
    for (const planner::Action& a : actions) {
        payloads.push_back(a.payload);
        names.push_back(a.name);
    }
    return std::make_unique<PlanAnimation>(std::move(scene), std::move(payloads), std::move(names));
}

PlanAnimation::PlanAnimation(std::shared_ptr<const scene::Scene> scene,
                             std::vector<std::shared_ptr<const planner::ActionPayload>> actions,
                             std::vector<std::string> names)
    : scene_(std::move(scene)), names_(std::move(names)) {
    if (!scene_) throw std::invalid_argument("a plan animation needs the plan's scene");
    robot_ = loadSceneRobot(scene_->robot);
    const int dof = robot_->dof();
    initialQ_ =
        static_cast<int>(scene_->robot.initial.size()) == dof
            ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(scene_->robot.initial.data(), dof))
            : robot_->middleConfiguration();
    names_.resize(actions.size());
    Eigen::VectorXd q = initialQ_;
    std::vector<geometry::Pose> poses;
    for (const scene::MovableObject& o : scene_->objects) poses.push_back(o.pose.isometry());
    std::optional<collision::Attachment> held;
    double t = 0;
    const auto validObject = [&](int o) {
        return o >= 0 && static_cast<std::size_t>(o) < poses.size();
    };
    for (std::size_t i = 0; i < actions.size(); ++i) {
        auto p = std::dynamic_pointer_cast<const ManipulationPayload>(actions[i]);
        if (!p)
            throw std::invalid_argument("action " + std::to_string(i + 1) + " (" + names_[i] +
                                        ") is not a tabletop action: it cannot be animated");
        for (const Eigen::VectorXd& w : p->path) {
            if (w.size() != dof)
                throw std::invalid_argument("action " + std::to_string(i + 1) + " (" + names_[i] +
                                            ") has a configuration of " + std::to_string(w.size()) +
                                            " joints; the robot has " + std::to_string(dof));
        }
        Step s;
        s.payload = p;
        s.start = t;
        s.q = q;
        s.poses = poses;
        s.held = held;
        s.cumulative.push_back(0);
        for (std::size_t k = 1; k < p->path.size(); ++k)
            s.cumulative.push_back(s.cumulative.back() + (p->path[k] - p->path[k - 1]).norm());
        s.duration = isMotion(p->kind) && p->path.size() > 1
                         ? std::max(kMinMotionSeconds, s.cumulative.back() / kJointSpeed)
                         : kGraspSeconds;
        t += s.duration;
        // The action's effects (docs/manipulation.md), as GhostLayer::showState applies them.
        if (!p->path.empty()) q = p->path.back();
        switch (p->kind) {
            case ManipulationActionKind::Pick:
                held = p->held;
                break;
            case ManipulationActionKind::MoveHolding:
                if (p->held) held = p->held;
                break;
            case ManipulationActionKind::Place:
            case ManipulationActionKind::Stack:
                if (validObject(p->object))
                    poses[static_cast<std::size_t>(p->object)] = p->objectAfter;
                held.reset();
                break;
            case ManipulationActionKind::Push:
                if (validObject(p->object))
                    poses[static_cast<std::size_t>(p->object)] = p->objectAfter;
                break;
            default:
                break;
        }
        steps_.push_back(std::move(s));
    }
    // The end state, as a zero-length sentinel the last frame reads.
    Step end;
    end.start = t;
    end.q = q;
    end.poses = poses;
    end.held = held;
    steps_.push_back(std::move(end));
}

PlanAnimation::~PlanAnimation() = default;

// steps_ ends with the end state, which is no action.
int PlanAnimation::actionCount() const {
    return static_cast<int>(steps_.size()) - 1;
}

double PlanAnimation::duration() const {
    return steps_.back().start;
}
double PlanAnimation::actionStart(int i) const {
    return steps_.at(static_cast<std::size_t>(i)).start;
}
double PlanAnimation::actionDuration(int i) const {
    return steps_.at(static_cast<std::size_t>(i)).duration;
}

int PlanAnimation::actionAt(double t) const {
    const int n = actionCount();
    if (n <= 0) return n == 0 ? -1 : 0;
    for (int i = n - 1; i >= 0; --i) {
        if (t >= steps_[static_cast<std::size_t>(i)].start) return i;
    }
    return 0;
}

PlanFrame PlanAnimation::frameAt(double t) const {
    PlanFrame f;
    t = std::clamp(t, 0.0, duration());
    f.time = t;
    const int n = actionCount();
    const geometry::Pose base = scene_->robot.base.isometry();
    const Step* s = &steps_.back();
    double local = 0;
    if (n > 0) {
        f.action = actionAt(t);
        s = &steps_[static_cast<std::size_t>(f.action)];
        local = s->duration > 0 ? std::clamp((t - s->start) / s->duration, 0.0, 1.0) : 1.0;
        if (t >= duration()) {
            // The very end: the world after the last action.
            s = &steps_.back();
            local = 1.0;
        }
    }
    f.q = s->q;
    f.objects = s->poses;
    std::optional<collision::Attachment> held = s->held;
    if (const ManipulationPayload* p = s->payload.get()) {
        const std::size_t m = p->path.size();
        std::size_t seg = 0;
        double frac = 1.0;
        if (m == 1) {
            f.q = p->path.front();
        } else if (m > 1) {
            // Position along the path in proportion to arc length.
            const double total = s->cumulative.back();
            const double at = local * total;
            seg = m - 2;
            for (std::size_t k = 0; k + 1 < m; ++k) {
                if (at <= s->cumulative[k + 1]) {
                    seg = k;
                    break;
                }
            }
            const double len = s->cumulative[seg + 1] - s->cumulative[seg];
            frac = len > 0 ? std::clamp((at - s->cumulative[seg]) / len, 0.0, 1.0) : 1.0;
            if (total <= 0) frac = local;
            f.q = (1 - frac) * p->path[seg] + frac * p->path[seg + 1];
        }
        const auto valid = [&](int o) {
            return o >= 0 && static_cast<std::size_t>(o) < f.objects.size();
        };
        switch (p->kind) {
            case ManipulationActionKind::MoveHolding:
                if (p->held) held = p->held;
                break;
            case ManipulationActionKind::Pick:
                // The gripper closes half way through: before that the object is still on the
                // table.
                if (local >= 0.5) held = p->held;
                break;
            case ManipulationActionKind::Place:
            case ManipulationActionKind::Stack:
                if (local >= 0.5) {
                    held.reset();
                    if (valid(p->object))
                        f.objects[static_cast<std::size_t>(p->object)] = p->objectAfter;
                } else if (p->held) {
                    held = p->held;
                }
                break;
            case ManipulationActionKind::Push:
                if (valid(p->object)) {
                    geometry::Pose& pose = f.objects[static_cast<std::size_t>(p->object)];
                    if (p->objectPath.size() == m && m > 1) {
                        pose = interpolate(p->objectPath[seg], p->objectPath[seg + 1], frac);
                    } else {
                        pose = interpolate(p->objectBefore, p->objectAfter, local);
                    }
                }
                break;
            default:
                break;
        }
    }
    if (held && held->object >= 0 && static_cast<std::size_t>(held->object) < f.objects.size()) {
        f.held = held->object;
        f.objects[static_cast<std::size_t>(held->object)] =
            robot_->toolPose(f.q, base) * held->grasp;
    }
    return f;
}

PlaybackLayer::PlaybackLayer(const PlanAnimation& animation) : animation_(animation) {
    root_ = new osg::Group;
    root_->setName("playback");
    robot_ = std::make_unique<RobotNode>(animation.robot(), osg::Vec4(0.78f, 0.80f, 0.84f, 1.f));
    root_->addChild(robot_->node());
    for (const scene::MovableObject& o : animation.scene().objects) {
        const osg::Vec4 colour(float(o.color.r), float(o.color.g), float(o.color.b),
                               float(o.color.a));
        osg::ref_ptr<osg::MatrixTransform> node =
            makePlacedShape(o.shape.shape, o.pose.isometry(), colour);
        root_->addChild(node);
        objects_.push_back(node);
    }
    apply(animation.frameAt(0));
}

PlaybackLayer::~PlaybackLayer() = default;

void PlaybackLayer::apply(const PlanFrame& frame) {
    robot_->setConfiguration(frame.q, animation_.scene().robot.base.isometry());
    for (std::size_t i = 0; i < objects_.size() && i < frame.objects.size(); ++i)
        objects_[i]->setMatrix(toOsg(frame.objects[i]));
}

}  // namespace hbf::gui
