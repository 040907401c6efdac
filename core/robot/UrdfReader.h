#pragma once

// Internal to core/robot: the URDF text read into what RobotModel keeps. Not part of the public
// API.

#include "robot/RobotModel.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace hbf::robot {

class UrdfReader {
  public:
    // The robot's name, and its links and joints in RobotModel's order: depth first from the
    // root, so that a link's parent comes before it. Link meshes are loaded (once per file and
    // scale) and replaced by their convex hull; a cylinder with a sphere on each end is a capsule.
    struct Contents {
        std::string name;
        std::vector<Link> links;
        std::vector<Joint> joints;
    };
    // An SRDF-style <disable_collisions link1=".." link2=".."/> element inside the URDF (urdfdom
    // ignores the element), with the line it is on.
    struct DisabledPair {
        std::string link1, link2;
        int line = 0;
    };

    // Throws the error() of the first problem: malformed XML, an unsupported joint type, a bad
    // limit or size, a mesh that fails to load or is flat.
    static Contents read(const std::string& xml, const std::filesystem::path& baseDirectory,
                         const std::string& sourceName);
    // Every <disable_collisions> element under <robot>, read with tinyxml2; one without both
    // attributes is an error naming its line.
    static std::vector<DisabledPair> disabledCollisionPairs(const std::string& xml,
                                                            const std::string& source);
    // "URDF <source>: <what>", the form of every robot loading error.
    static std::runtime_error error(const std::string& source, const std::string& what);
};

}  // namespace hbf::robot
