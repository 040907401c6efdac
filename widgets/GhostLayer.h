#pragma once

#include "planner/model/ActionPayload.h"
#include "robot/RobotModel.h"
#include "scene/Scene.h"

#include <osg/Group>
#include <osg/ref_ptr>

#include <memory>
#include <string>
#include <vector>

namespace hbf::gui {

// "Ghosts" in the 3D view: the sampled values behind a selected search node, drawn
// translucent over the scene — robot configurations posed by forward kinematics (as RobotNode
// does), the grasped object at the hand, and object poses. It draws the scene of the run (the
// snapshot the planner got), not the open document, so a scene edited or replaced mid-run never
// mixes with the run's values. The layer is not pickable: SceneView keeps it outside the content.
class GhostLayer {
public:
    GhostLayer();
    ~GhostLayer();

    osg::Group* node() const { return root_.get(); }

    // The run's scene (null: nothing can be drawn, e.g. a blocksworld run). Clears the ghosts.
    void setScene(std::shared_ptr<const scene::Scene> scene);
    const scene::Scene* scene() const { return scene_.get(); }
    void clear();

    // One action's sampled values: its motion's end configuration (and its start, fainter), the
    // grasp as the object in the hand, and the object poses it picks, places or pushes. False
    // when the payload is not a tabletop action (nothing drawn).
    bool showAction(const planner::ActionPayload* payload);
    // Several actions at once (the achievers of a selected constraint); how many were drawn.
    int showActions(const std::vector<const planner::ActionPayload*>& payloads);
    // A whole forward state: the scene's initial state with the actions from the root applied in
    // order (the robot, every object, the held one in the hand).
    bool showState(const std::vector<const planner::ActionPayload*>& actionsFromRoot);

    // Robot and object ghosts drawn now (tests).
    int robotGhosts() const { return robotGhosts_; }
    int objectGhosts() const { return objectGhosts_; }

private:
    bool addAction(const planner::ActionPayload* payload);
    void addRobot(const Eigen::VectorXd& q, float alpha);
    void addObject(int object, const geometry::Pose& pose, float alpha);
    Eigen::VectorXd initialConfiguration() const;

    osg::ref_ptr<osg::Group> root_;
    std::shared_ptr<const scene::Scene> scene_;
    std::string robotKey_;
    std::unique_ptr<robot::RobotModel> robot_;
    int robotGhosts_ = 0;
    int objectGhosts_ = 0;
};

}  // namespace hbf::gui
