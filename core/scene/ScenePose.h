#pragma once

#include "geometry/Pose.h"

#include <Eigen/Core>

namespace hbf::scene {

// A pose as a scene file states it: a position and a rotation written either as roll-pitch-yaw
// (radians, R = Rz(yaw) Ry(pitch) Rx(roll), rotations about the fixed x, y, z axes) or as a
// quaternion [w, x, y, z]. The written form and numbers are kept as they are, so saving writes
// back what was read, bit for bit; isometry() is the rigid transform they denote.
class ScenePose {
  public:
    enum class Form { Rpy, Quaternion };

    ScenePose() = default;
    static ScenePose fromRpy(const Eigen::Vector3d& xyz,
                             const Eigen::Vector3d& rpy = Eigen::Vector3d::Zero());
    // `wxyz` must be non-zero; it is normalised by isometry().
    static ScenePose fromQuaternion(const Eigen::Vector3d& xyz, const Eigen::Vector4d& wxyz);
    // From a transform (an edit in the GUI): quaternion form, w >= 0.
    static ScenePose fromIsometry(const geometry::Pose& pose);

    Form form() const { return form_; }
    const Eigen::Vector3d& xyz() const { return xyz_; }
    const Eigen::Vector3d& rpy() const { return rpy_; }    // Rpy form
    const Eigen::Vector4d& wxyz() const { return wxyz_; }  // Quaternion form
    bool isIdentityRotation() const;

    geometry::Pose isometry() const;

    bool operator==(const ScenePose& other) const;

  private:
    Form form_ = Form::Rpy;
    Eigen::Vector3d xyz_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d rpy_ = Eigen::Vector3d::Zero();
    Eigen::Vector4d wxyz_ = Eigen::Vector4d(1, 0, 0, 0);
};

}  // namespace hbf::scene
