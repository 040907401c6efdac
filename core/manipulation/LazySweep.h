#pragma once

#include "collision/CollisionWorld.h"

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <vector>

namespace hbf::manipulation {

class ManipulationWorld;

// The volume one phase of a motion sweeps, as CollisionFree(o, τ) tests it: the robot (and held
// object) at every sample of the motion. Most objects are far from most motions, so a conservative
// test against bounding balls of the robot's shapes at the samples answers first, and only the
// samples an object comes close to get the exact robot-versus-object test. (Building a
// collision::SweptVolume for every motion dominated planning time: 45-70 %, measured with perf.)
class LazySweep {
  public:
    LazySweep(std::shared_ptr<const ManipulationWorld> world, std::vector<Eigen::VectorXd> samples,
              std::optional<collision::Attachment> held);

    bool collides(int object, const geometry::Pose& pose) const;
    int sampleCount() const { return static_cast<int>(samples_.size()); }

  private:
    struct Sphere {
        Eigen::Vector3d centre;
        double radius;
    };
    std::shared_ptr<const ManipulationWorld> world_;
    std::vector<Eigen::VectorXd> samples_;
    std::optional<collision::Attachment> held_;
    std::vector<Sphere> spheres_;
    std::vector<Eigen::AlignedBox3d> sampleBounds_;  // of each sample's balls
    Eigen::AlignedBox3d bounds_;
};

}  // namespace hbf::manipulation
