#pragma once

#include "planner/model/Ids.h"

namespace hbf::manipulation {

// Where a relocation (Place, Push, Stack) must put its object: in a region, on a fixture's top, at
// exactly one pose value, out of a motion's swept volume, anywhere near the hand (put down), or on
// another object.
struct RelocationTarget {
    enum class Kind { Region, FixtureTop, ExactPose, OutOfSweep, PutDown, OnObject };
    Kind kind = Kind::Region;
    int region = -1;
    int fixture = -1;
    planner::ValueId pose = planner::kNoId;
    int motion = -1;  // OutOfSweep: clear of this motion's sweeps
    int base = -1;    // OnObject: the object below
};

}  // namespace hbf::manipulation
