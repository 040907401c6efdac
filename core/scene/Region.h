#pragma once

#include "scene/Color.h"

#include <Eigen/Core>

#include <string>

namespace hbf::scene {

// Plain regions are goal areas; a sink cleans what is placed in it and a stove cooks what is
// clean (the cooking/cleaning domain of the paper's introduction).
enum class RegionRole { Plain, Sink, Stove };

const char* toString(RegionRole role);

// A coloured axis-aligned area in the world. An "area" region is a rectangle [min, max] in world
// x-y lying on the top surface of `fixture`; a "volume" region is a world box [min, max] in 3D
// (its `fixture`, optional, only says what it belongs to). An object is in a region when its
// footprint lies inside the rectangle (area) or its bounds inside the box (volume).
struct Region {
    enum class Kind { Area, Volume };

    std::string id;
    RegionRole role = RegionRole::Plain;
    Kind kind = Kind::Area;
    std::string fixture;  // required for an area, may be empty for a volume
    Eigen::Vector3d min = Eigen::Vector3d::Zero();  // area: x, y only (z is 0, unused)
    Eigen::Vector3d max = Eigen::Vector3d::Zero();  // area: x, y only (z is 0, unused)
    Color color{0.2, 0.7, 0.2, 0.4};

    bool operator==(const Region&) const = default;
};

}  // namespace hbf::scene
