#pragma once

// Small robots built directly from shapes, shared by the collision and motion tests.

#include "collision/RobotGeometry.h"
#include "geometry/Pose.h"
#include "geometry/Shape.h"

#include <cmath>
#include <string>
#include <vector>

namespace hbf::testsupport {

// A planar arm in the z = height plane: `n` revolute joints about z, each link a box of the given
// length (and 4 cm square section) reaching along its x axis. Link 0 is the fixed base at the
// origin (no shape); link i + 1 follows joint i. The last link is also the tool link.
inline collision::RobotGeometry planarArm(int n, double linkLength, double height = 0.1, double limit = M_PI) {
    collision::RobotGeometry g;
    g.name = "planar" + std::to_string(n);
    g.linkNames.push_back("base");
    for (int i = 0; i < n; ++i) {
        g.linkNames.push_back("link" + std::to_string(i + 1));
        g.shapes.push_back({i + 1, geometry::Shape::box(linkLength, 0.04, 0.04),
                            geometry::makePose(linkLength / 2, 0, 0)});
        g.filteredPairs.emplace_back(i, i + 1);
    }
    g.lower = Eigen::VectorXd::Constant(n, -limit);
    g.upper = Eigen::VectorXd::Constant(n, limit);
    g.toolLink = n;
    g.handLinks = {n};
    g.linkPoses = [n, linkLength, height](const Eigen::VectorXd& q, std::vector<geometry::Pose>& out) {
        out.resize(std::size_t(n + 1));
        out[0] = geometry::makePose(0, 0, height);
        for (int i = 0; i < n; ++i) {
            const double reach = i == 0 ? 0.0 : linkLength;
            out[std::size_t(i + 1)] =
                out[std::size_t(i)] * geometry::makePose(reach, 0, 0) * geometry::makePose(0, 0, 0, q[i]);
        }
    };
    return g;
}

// A disk of radius r moving in the plane: joints x, y (prismatic). Link 0 base, link 1 the disk.
inline collision::RobotGeometry planarDisk(double radius, double extent, double height = 0.05) {
    collision::RobotGeometry g;
    g.name = "disk";
    g.linkNames = {"base", "disk"};
    g.shapes.push_back({1, geometry::Shape::cylinder(radius, 0.05), geometry::Pose::Identity()});
    g.filteredPairs = {{0, 1}};
    g.lower = Eigen::VectorXd::Constant(2, -extent);
    g.upper = Eigen::VectorXd::Constant(2, extent);
    g.toolLink = 1;
    g.handLinks = {1};
    g.linkPoses = [height](const Eigen::VectorXd& q, std::vector<geometry::Pose>& out) {
        out.resize(2);
        out[0] = geometry::Pose::Identity();
        out[1] = geometry::makePose(q[0], q[1], height);
    };
    return g;
}

}  // namespace hbf::testsupport
