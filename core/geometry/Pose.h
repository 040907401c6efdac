#pragma once

#include <Eigen/Geometry>

namespace hbf::geometry {

// A rigid transform in SE(3): metres and radians, z up. World poses map body to world coordinates.
using Pose = Eigen::Isometry3d;

// x, y, z and a rotation of yaw radians about z: the pose of a thing resting on a horizontal surface.
Pose makePose(double x, double y, double z, double yaw = 0.0);

// out = a * b for rigid poses, inlined: rotation times rotation and one rotated translation
// (Eigen's Isometry3d product is an out-of-line general routine; forward kinematics and collision
// placement compose millions of poses per plan). `out` may not alias `a` or `b`.
inline void compose(const Pose& a, const Pose& b, Pose& out) {
    out.linear().noalias() = a.linear() * b.linear();
    out.translation().noalias() = a.linear() * b.translation();
    out.translation() += a.translation();
    out.makeAffine();
}
// Position and unit quaternion (w, x, y, z); the quaternion is normalised here.
Pose makePose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation);
// The rotation about z of a pose (meaningful when its z axis is vertical).
double yawOf(const Pose& pose);
// True when a and b differ by at most the given translation and rotation-angle tolerances.
bool approxEqual(const Pose& a, const Pose& b, double translationTol = 1e-9, double angleTol = 1e-9);

}  // namespace hbf::geometry
