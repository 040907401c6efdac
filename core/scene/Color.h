#pragma once

namespace hbf::scene {

// Linear RGBA, each component in [0, 1]; alpha 1 is opaque.
struct Color {
    double r = 0.8;
    double g = 0.8;
    double b = 0.8;
    double a = 1.0;

    bool operator==(const Color&) const = default;
};

}  // namespace hbf::scene
