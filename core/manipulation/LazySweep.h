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
// collision::SweptVolume for every motion dominated planning time: 45-70 %, measured with perf.
// One ball per shape, 45 for the Panda, made a motion's sweep ~0.9 MB and its construction a
// quarter of p3's run time, mostly page faults: one ball per link now.)
class LazySweep {
  public:
    LazySweep(std::shared_ptr<const ManipulationWorld> world, std::vector<Eigen::VectorXd> samples,
              std::optional<collision::Attachment> held);

    bool collides(int object, const geometry::Pose& pose) const;
    int sampleCount() const { return static_cast<int>(samples_.size()); }

  private:
    std::shared_ptr<const ManipulationWorld> world_;
    std::vector<Eigen::VectorXd> samples_;
    std::optional<collision::Attachment> held_;
    // One ball per link (containing all of its collision shapes) and one for the held object: a
    // radius each, and their centres at every sample (floats: a motion keeps thousands).
    std::vector<float> radii_;
    std::vector<Eigen::Vector3f> centres_;
    std::vector<Eigen::AlignedBox3d> sampleBounds_;  // of each sample's balls
    Eigen::AlignedBox3d bounds_;
};

}  // namespace hbf::manipulation
