#pragma once

// Internal to core/collision: the narrow phase. Stateless, so any number of threads may call it on
// shared shapes.

#include "collision/BulletShape.h"
#include "collision/Tuning.h"

#include <Eigen/Geometry>

namespace hbf::collision {

// A shape at a pose, in double precision (for the exact cores) and as Bullet's float transform.
struct PlacedShape {
    const BulletShape* shape = nullptr;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    btTransform transform;

    PlacedShape() = default;
    PlacedShape(const BulletShape& s, const Eigen::Isometry3d& p) : shape(&s), pose(p), transform(toBullet(p)) {}
};

struct PairTestOptions {
    // Bodies collide when they interpenetrate by more than this (metres). Touching — an object
    // resting on the table — is not a collision.
    double tolerance = tuning::kPenetrationTolerance;
    // Route box–box pairs through the rounded cores instead of Bullet's exact box clipper (tests).
    bool forceCores = false;
};

// True when a and b interpenetrate by more than options.tolerance. At most one of the two may be
// concave (a fixture's triangle mesh).
bool shapesPenetrate(const PlacedShape& a, const PlacedShape& b, const PairTestOptions& options);

}  // namespace hbf::collision
