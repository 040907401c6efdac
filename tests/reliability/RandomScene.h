#pragma once
// A seeded generator of random tabletop scenes (issue 7's "generated random scenes",
// docs/reliability.md): a random table, 2 to 8 movable boxes and cylinders of random sizes placed
// without overlap, sometimes an obstacle post, one or two goal areas, and one to three random
// goals (in_region, on another object or the table, holding, hand_empty) for one of the three
// built-in robots. The same seed gives the same scene, on every platform (no std distributions).
#include "scene/Scene.h"

#include <cstdint>
#include <string>

namespace hbf::test {

struct RandomSceneOptions {
    int minObjects = 2;
    int maxObjects = 8;
    // "" picks one of pusher, gripper and panda at random; else that model.
    std::string robot;
};

// The scene for `seed`. It satisfies every loader rule: generateRandomScene's callers check that
// by serializing it and reading it back with the full loader.
scene::Scene generateRandomScene(std::uint64_t seed, const RandomSceneOptions& options = {});

}  // namespace hbf::test
