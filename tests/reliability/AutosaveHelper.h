#pragma once
// Shared by hbf_autosave_helper and ReliabilityGuiTest: where generation j of the looping helper
// puts object A, so the test can rebuild the exact edit of any generation it recovers.
#include <Eigen/Core>

#include <cmath>

namespace hbf::test {

inline Eigen::Vector3d generationPosition(int generation) {
    return Eigen::Vector3d(0.1 + 1e-5 * generation, -0.0625, 0.8);
}

// The generation whose position has this x (inverse of generationPosition).
inline int generationOf(double x) {
    return static_cast<int>(std::lround((x - 0.1) / 1e-5));
}

}  // namespace hbf::test
