#pragma once

// Internal to core/collision: the parts of CollisionWorld that its two source files share
// (CollisionWorld.cpp, CollisionWorldSegments.cpp). Not part of the public API.

#include "collision/CollisionWorld.h"
#include "collision/PairTest.h"

#include <vector>

namespace hbf::collision {

struct CollisionWorld::Fixture {
    Body body;
    PlacedShape placed;
    btVector3 lo, hi;
};

// Per-thread scratch: const queries write only here, so concurrent queries never share state.
struct CollisionWorld::Scratch {
    std::vector<geometry::Pose> linkPoses;
    std::vector<PlacedShape> elements;
    std::vector<btVector3> elementLo, elementHi;
    btVector3 robotLo, robotHi;
    const BulletShape* heldShape = nullptr;
    int heldObject = -1;
    PlacedShape held;
    btVector3 heldLo, heldHi;
};

}  // namespace hbf::collision
