#pragma once

#include "collision/CollisionWorld.h"

#include <Eigen/Geometry>

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace hbf::manipulation {

class ManipulationWorld;

// The volume one phase of a motion sweeps, as CollisionFree(o, τ) tests it: the robot (and held
// object) at every sample of the motion. Most objects are far from most motions, so a conservative
// test against bounding balls of the robot's shapes at the samples answers first, and only the
// samples an object comes close to get the exact robot-versus-object test. (Building a
// collision::SweptVolume for every motion dominated planning time: 45-70 %, measured with perf.
// One ball per collision shape made an arm's sweeps large and their construction costly, mostly
// page faults: one ball per link.)
//
// A sweep keeps its path and the sampling step, not the samples (a motion has hundreds), and
// computes its balls on the first test: many motions are never tested against any pose but the
// ones their search already checked (ManipulationDomain::addMotion's clearIn).
class LazySweep {
  public:
    // The given configurations are the samples.
    LazySweep(std::shared_ptr<const ManipulationWorld> world, std::vector<Eigen::VectorXd> samples,
              std::optional<collision::Attachment> held);
    // The samples of Trajectory(path).densify(resolution), in that order.
    LazySweep(std::shared_ptr<const ManipulationWorld> world, std::vector<Eigen::VectorXd> path,
              double resolution, std::optional<collision::Attachment> held);

    bool collides(int object, const geometry::Pose& pose) const;
    int sampleCount() const { return sampleCount_; }
    // Sample k (0 <= k < sampleCount()), exactly as densify computes it.
    void sample(int k, Eigen::VectorXd& q) const;

  private:
    void build() const;

    std::shared_ptr<const ManipulationWorld> world_;
    std::vector<Eigen::VectorXd> path_;
    std::vector<int> offsets_;  // sample index of each waypoint; steps of segment i = offsets_[i+1] - offsets_[i]
    double resolution_ = 0.0;   // 0: the samples were given
    int sampleCount_ = 0;
    std::optional<collision::Attachment> held_;
    // One ball per link (containing all of its collision shapes) and one for the held object, per
    // group of up to kGroup consecutive samples of one segment: placed at the group's middle
    // sample, and grown by how far the robot's motion bounds let any point of the ball move to the
    // group's other samples, so each contains its shapes at every sample of the group (floats: a
    // motion has hundreds of samples). Built on the first collides().
    static constexpr int kGroup = 8;
    struct Group {
        int segment = -1;         // the path segment of its samples (-1: a one-configuration sweep)
        int first = 0, last = 0;  // samples
        Eigen::AlignedBox3d bounds;
    };
    mutable std::once_flag built_;
    mutable std::vector<int> ballLinks_;  // the link of each ball; the held object's is -1
    mutable std::vector<Group> groups_;
    mutable std::vector<Eigen::Vector3f> centres_;  // per group, per ball
    mutable std::vector<float> radii_;              // per group, per ball
    mutable Eigen::AlignedBox3d bounds_;
};

}  // namespace hbf::manipulation
