#pragma once

#include "collision/CollisionWorld.h"
#include "geometry/Pose.h"
#include "planner/model/ActionPayload.h"
#include "robot/RobotModel.h"
#include "scene/Scene.h"

#include <Eigen/Core>

#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hbf::gui {

class RobotNode;

// What the 3D view shows at one instant of a plan's playback: the robot's joint values, every
// movable object's pose (the held one at the hand), and which action is playing.
struct PlanFrame {
    int action = -1;  // -1 before the first action (an empty plan)
    double time = 0;
    Eigen::VectorXd q;
    std::vector<geometry::Pose> objects;  // scene object order
    int held = -1;                        // the object in the hand, -1 for none
};

// The timeline of a tabletop plan: each action gets a
// duration — a motion (move, move holding, push) its joint-space path length at kJointSpeed, a
// grasp change (pick, place, stack, clean, cook) kGraspSeconds — and frameAt(t) replays the
// manipulation payloads from the scene's initial state: the robot follows the straight segments of
// its path, a held object follows the hand (tool pose * grasp), a pushed object slides along the
// action's object path, a placed object stays where it was put. Pure computation: no OSG, no Qt.
class PlanAnimation {
  public:
    static constexpr double kJointSpeed = 0.6;    // joint units (rad or m) per second of playback
    static constexpr double kGraspSeconds = 0.5;  // a pick, place, stack, clean or cook
    static constexpr double kMinMotionSeconds = 0.3;

    // `actions` are the plan's payloads in order (ManipulationPayload); `names` label them. Throws
    // std::invalid_argument when an action is not a tabletop action or the robot cannot be loaded.
    PlanAnimation(std::shared_ptr<const scene::Scene> scene,
                  std::vector<std::shared_ptr<const planner::ActionPayload>> actions,
                  std::vector<std::string> names);
    ~PlanAnimation();

    const scene::Scene& scene() const { return *scene_; }
    std::shared_ptr<const scene::Scene> scenePtr() const { return scene_; }
    const robot::RobotModel& robot() const { return *robot_; }
    int actionCount() const;
    const std::string& actionName(int i) const { return names_.at(static_cast<std::size_t>(i)); }
    double duration() const;
    double actionStart(int i) const;
    double actionDuration(int i) const;
    // The action playing at time t (the last one at or after the end; -1 for an empty plan).
    int actionAt(double t) const;
    PlanFrame frameAt(double t) const;

  private:
    struct Step;
    std::shared_ptr<const scene::Scene> scene_;
    std::unique_ptr<robot::RobotModel> robot_;
    std::vector<Step> steps_;
    std::vector<std::string> names_;
    Eigen::VectorXd initialQ_;
};

// The playback's drawing: one robot and one transform per movable object, moved by apply() (no
// rebuild per frame). SceneView hides the static robot and objects while it is shown.
class PlaybackLayer {
  public:
    explicit PlaybackLayer(const PlanAnimation& animation);
    ~PlaybackLayer();
    osg::Group* node() const { return root_.get(); }
    void apply(const PlanFrame& frame);

  private:
    const PlanAnimation& animation_;
    osg::ref_ptr<osg::Group> root_;
    std::unique_ptr<RobotNode> robot_;
    std::vector<osg::ref_ptr<osg::MatrixTransform>> objects_;
};

// A plan file (docs/plan-format.md) made into an animation of `scene`: read strictly
// (planio::loadPlan), checked against the scene file's hash when the plan names one (`sceneFile`
// "" skips that), and replayed (planio::replayTabletop) into the payloads the animation plays.
// Throws std::exception whose message names the plan file and what does not fit.
std::unique_ptr<PlanAnimation> loadPlanAnimation(std::shared_ptr<const scene::Scene> scene,
                                                 const std::string& sceneFile,
                                                 const std::string& planFile);

// The robot model a scene names (built-in or URDF). Throws what the loader throws.
std::unique_ptr<robot::RobotModel> loadSceneRobot(const scene::RobotSpec& spec);

}  // namespace hbf::gui
