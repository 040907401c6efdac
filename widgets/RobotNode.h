#pragma once

#include "geometry/Pose.h"
#include "robot/RobotModel.h"

#include <Eigen/Core>

#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <vector>

namespace hbf::gui {

// A robot in the 3D view: one transform per link holding the link's collision geometry (the
// geometry the planner checks, so what you see is what collides), posed by forward kinematics.
// setConfiguration() only moves the link transforms, so playing a plan back rebuilds nothing.
class RobotNode {
public:
    RobotNode(const robot::RobotModel& model, const osg::Vec4& colour);

    osg::Group* node() const { return root_.get(); }
    // Poses every link for joint values q (model.dof() entries) with the base at `base`.
    void setConfiguration(const Eigen::VectorXd& q, const geometry::Pose& base);

private:
    const robot::RobotModel& model_;
    osg::ref_ptr<osg::Group> root_;
    std::vector<osg::ref_ptr<osg::MatrixTransform>> links_;
    std::vector<geometry::Pose> poses_;
};

}  // namespace hbf::gui
