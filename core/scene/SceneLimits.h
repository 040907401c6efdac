#pragma once

#include <cstddef>
#include <cstdint>

namespace hbf::scene {

// The bounds a scene file must respect (docs/scene-format.md explains each choice).
struct SceneLimits {
    static constexpr std::uintmax_t kMaxFileBytes = 16u << 20;     // a scene is text, not geometry
    static constexpr std::uintmax_t kMaxMeshBytes = 64u << 20;     // issue 7's mesh bound
    static constexpr std::size_t kMaxDepth = 64;                   // JSON nesting
    static constexpr double kMaxExtent = 1000.0;                   // |coordinate| and size, metres
    static constexpr double kMinSize = 1e-4;                       // 0.1 mm: smaller is a typo
    static constexpr double kMaxJointValue = 1000.0;               // metres or radians
    static constexpr double kMaxAngle = 6.283185307179586 + 1e-9;  // |roll|, |pitch|, |yaw|
    static constexpr double kMinQuaternionNorm = 1e-6;
    static constexpr double kMinMeshScale = 1e-6;
    static constexpr double kMaxMeshScale = 1e6;
    static constexpr std::size_t kMaxIdLength = 64;
    static constexpr std::size_t kMaxJoints = 64;
    static constexpr double kMaxTimeoutS = 1e6;
};

}  // namespace hbf::scene
