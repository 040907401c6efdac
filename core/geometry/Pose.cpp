#include "geometry/Pose.h"

#include <cmath>

namespace hbf::geometry {

Pose makePose(double x, double y, double z, double yaw) {
    Pose pose = Pose::Identity();
    pose.translation() = Eigen::Vector3d(x, y, z);
    pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return pose;
}

Pose makePose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
    Pose pose = Pose::Identity();
    pose.translation() = position;
    pose.linear() = orientation.normalized().toRotationMatrix();
    return pose;
}

double yawOf(const Pose& pose) {
    const Eigen::Matrix3d& r = pose.linear();
    return std::atan2(r(1, 0), r(0, 0));
}

bool approxEqual(const Pose& a, const Pose& b, double translationTol, double angleTol) {
    if ((a.translation() - b.translation()).norm() > translationTol) return false;
    const Eigen::AngleAxisd delta(a.linear().transpose() * b.linear());
    return std::abs(delta.angle()) <= angleTol;
}

}  // namespace hbf::geometry
