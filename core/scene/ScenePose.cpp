#include "scene/ScenePose.h"

#include <Eigen/Geometry>

namespace hbf::scene {

ScenePose ScenePose::fromRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
    ScenePose p;
    p.form_ = Form::Rpy;
    p.xyz_ = xyz;
    p.rpy_ = rpy;
    return p;
}

ScenePose ScenePose::fromQuaternion(const Eigen::Vector3d& xyz, const Eigen::Vector4d& wxyz) {
    ScenePose p;
    p.form_ = Form::Quaternion;
    p.xyz_ = xyz;
    p.wxyz_ = wxyz;
    return p;
}

ScenePose ScenePose::fromIsometry(const geometry::Pose& pose) {
    Eigen::Quaterniond q(pose.linear());
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    return fromQuaternion(pose.translation(), Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
}

bool ScenePose::isIdentityRotation() const {
    if (form_ == Form::Rpy) return rpy_.isZero(0.0);
    return wxyz_(0) > 0 && wxyz_.tail<3>().isZero(0.0);
}

geometry::Pose ScenePose::isometry() const {
    geometry::Pose pose = geometry::Pose::Identity();
    pose.translation() = xyz_;
    if (form_ == Form::Rpy) {
        pose.linear() = (Eigen::AngleAxisd(rpy_.z(), Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(rpy_.y(), Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(rpy_.x(), Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
    } else {
        pose.linear() = Eigen::Quaterniond(wxyz_(0), wxyz_(1), wxyz_(2), wxyz_(3))
                            .normalized()
                            .toRotationMatrix();
    }
    return pose;
}

bool ScenePose::operator==(const ScenePose& other) const {
    if (form_ != other.form_ || xyz_ != other.xyz_) return false;
    return form_ == Form::Rpy ? rpy_ == other.rpy_ : wxyz_ == other.wxyz_;
}

}  // namespace hbf::scene
