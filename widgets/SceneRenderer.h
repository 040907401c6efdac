#pragma once

#include "RobotNode.h"
#include "robot/RobotModel.h"
#include "scene/Scene.h"

#include <osg/Group>
#include <osg/ref_ptr>

#include <memory>
#include <string>

namespace hbf::gui {

// Turns a scene model into the 3D view's content: fixtures, objects, translucent regions, goal
// markers and the robot posed at its initial configuration, every part tagged with its EntityId
// so that clicks select it. The robot model is loaded once and kept while the scene names the
// same robot.
class SceneRenderer {
public:
    SceneRenderer();
    ~SceneRenderer();

    osg::ref_ptr<osg::Group> build(const scene::Scene& scene);
    // Why the robot could not be drawn in the last build ("" when it was).
    const std::string& robotError() const { return robotError_; }
    const robot::RobotModel* robotModel() const { return robot_.get(); }

private:
    void loadRobot(const scene::RobotSpec& spec);

    std::string robotKey_;
    std::unique_ptr<robot::RobotModel> robot_;
    std::string robotError_;
};

}  // namespace hbf::gui
