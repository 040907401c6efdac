#pragma once

#include "collision/CollisionWorld.h"
#include "geometry/Pose.h"
#include "geometry/Shape.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace hbf::collision {

// The volume a motion sweeps: every robot link shape and the held object, placed at each
// configuration of a densely sampled trajectory (sampled at the resolution the motion was
// certified at, motion::MotionPlanner::certifiedResolution(), so the swept volume holds exactly
// the samples the plan validator checks). Testing whether an
// object at a pose collides with it is the paper's CollisionFree(o, τ) constraint: motions are
// planned against the fixtures only, movable objects are checked against their swept volume.
// Immutable and self-contained (it shares the world's shapes), so it may outlive the world's
// queries and be read from several threads.
class SweptVolume {
public:
    SweptVolume() = default;
    // `configurations` are the samples (motion::Trajectory::densify); `held` the object carried.
    SweptVolume(const CollisionWorld& world, std::span<const Eigen::VectorXd> configurations,
                const std::optional<Attachment>& held = {});

    // True when movable object `object` at `pose` interpenetrates the sweep. The held object
    // itself never collides with its own sweep.
    bool collides(int object, const geometry::Pose& pose) const;
    // Index of the first sample the object collides with, or nothing.
    std::optional<int> firstCollision(int object, const geometry::Pose& pose) const;
    // Any convex shape (meshes as their hull) at a pose.
    bool collides(const geometry::Shape& shape, const geometry::Pose& pose) const;

    int sampleCount() const { return samples_; }
    bool empty() const { return samples_ == 0; }
    // Bounds of the whole sweep, world frame.
    Eigen::AlignedBox3d bounds() const;
    const std::optional<Attachment>& held() const { return held_; }

private:
    struct Data;
    std::optional<int> firstHit(const BulletShape& shape, const geometry::Pose& pose) const;

    int samples_ = 0;
    std::optional<Attachment> held_;
    std::shared_ptr<const Data> data_;
};

}  // namespace hbf::collision
