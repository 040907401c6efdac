#pragma once

#include <Eigen/Geometry>

namespace hbf::geometry {

// A rigid transform in SE(3): metres and radians, z up. World poses map body to world coordinates.
using Pose = Eigen::Isometry3d;

// x, y, z and a rotation of yaw radians about z: the pose of a thing resting on a horizontal surface.
Pose makePose(double x, double y, double z, double yaw = 0.0);
// Position and unit quaternion (w, x, y, z); the quaternion is normalised here.
Pose makePose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation);
// The rotation about z of a pose (meaningful when its z axis is vertical).
double yawOf(const Pose& pose);
// True when a and b differ by at most the given translation and rotation-angle tolerances.
bool approxEqual(const Pose& a, const Pose& b, double translationTol = 1e-9, double angleTol = 1e-9);

}  // namespace hbf::geometry
