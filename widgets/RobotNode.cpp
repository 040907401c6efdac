#include "RobotNode.h"

#include "SceneGraph.h"

namespace hbf::gui {

RobotNode::RobotNode(const robot::RobotModel& model, const osg::Vec4& colour) : model_(model) {
    root_ = new osg::Group;
    root_->setName(model.name());
    const auto& links = model.links();
    links_.reserve(links.size());
    for (const robot::Link& link : links) {
        osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform;
        transform->setName(link.name);
        for (const robot::CollisionShape& c : link.collision) {
            transform->addChild(makePlacedShape(c.shape, c.origin, colour));
        }
        root_->addChild(transform);
        links_.push_back(transform);
    }
    poses_.resize(links.size());
}

void RobotNode::setConfiguration(const Eigen::VectorXd& q, const geometry::Pose& base) {
    model_.linkPoses(q, base, poses_);
    for (std::size_t i = 0; i < links_.size(); ++i) links_[i]->setMatrix(toOsg(poses_[i]));
}

}  // namespace hbf::gui
