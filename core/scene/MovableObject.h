#pragma once

#include "scene/Color.h"
#include "scene/ScenePose.h"
#include "scene/ShapeSpec.h"

#include <optional>
#include <string>

namespace hbf::scene {

// A body the robot may pick, place or push. Its initial pose is the pose of its shape's frame
// (a box's centre). The discrete attributes are those of the cook/clean domain; unset means false.
struct MovableObject {
    std::string id;
    ShapeSpec shape;
    ScenePose pose;
    Color color;
    std::optional<bool> cleaned;
    std::optional<bool> cooked;

    bool operator==(const MovableObject&) const = default;
};

}  // namespace hbf::scene
