#include "collision/RobotGeometry.h"

#include "robot/RobotModel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hbf::collision {

bool RobotGeometry::isFiltered(int a, int b) const {
    if (a > b) std::swap(a, b);
    return std::find(filteredPairs.begin(), filteredPairs.end(), std::make_pair(a, b)) != filteredPairs.end();
}

void RobotGeometry::validate() const {
    const std::string who = "robot '" + name + "': ";
    const int links = linkCount();
    if (!linkPoses) throw std::invalid_argument(who + "no kinematics (linkPoses) given");
    if (lower.size() != upper.size())
        throw std::invalid_argument(who + "lower limits have " + std::to_string(lower.size()) +
                                    " entries, upper limits " + std::to_string(upper.size()));
    for (int i = 0; i < lower.size(); ++i)
        if (!(lower[i] <= upper[i]))
            throw std::invalid_argument(who + "joint " + std::to_string(i) + " has lower limit " +
                                        std::to_string(lower[i]) + " above upper limit " + std::to_string(upper[i]));
    for (const auto& s : shapes)
        if (s.link < 0 || s.link >= links)
            throw std::invalid_argument(who + "a shape names link " + std::to_string(s.link) + " of " +
                                        std::to_string(links));
    for (const auto& [a, b] : filteredPairs)
        if (a < 0 || b < 0 || a >= links || b >= links)
            throw std::invalid_argument(who + "filtered pair (" + std::to_string(a) + ", " + std::to_string(b) +
                                        ") names a link out of range");
    if (toolLink < -1 || toolLink >= links)
        throw std::invalid_argument(who + "tool link " + std::to_string(toolLink) + " out of range");
    for (int h : handLinks)
        if (h < 0 || h >= links) throw std::invalid_argument(who + "hand link " + std::to_string(h) + " out of range");
    for (int h : staticLinks)
        if (h < 0 || h >= links) throw std::invalid_argument(who + "static link " + std::to_string(h) + " out of range");
    if (hasMotionBounds()) {
        if (dof() > 64) throw std::invalid_argument(who + "motion bounds support at most 64 joints");
        if (int(movedBy.size()) != links || int(axisReach.size()) != links || int(prismatic.size()) != dof())
            throw std::invalid_argument(who + "motion bounds do not match the links and joints");
        for (const auto& r : axisReach) {
            if (int(r.size()) != dof()) throw std::invalid_argument(who + "motion bounds do not match the joints");
            for (double v : r)
                if (!(v >= 0.0) || !std::isfinite(v))
                    throw std::invalid_argument(who + "a motion bound is negative or not finite");
        }
    }
}

}  // namespace hbf::collision

namespace hbf::collision {

RobotGeometry RobotGeometry::fromModel(std::shared_ptr<const robot::RobotModel> model, const geometry::Pose& base) {
    if (!model) throw std::invalid_argument("RobotGeometry::fromModel: no robot model");
    RobotGeometry g;
    g.name = model->name();
    const auto& links = model->links();
    for (std::size_t l = 0; l < links.size(); ++l) {
        g.linkNames.push_back(links[l].name);
        for (const auto& c : links[l].collision) g.shapes.push_back({int(l), c.shape, c.origin});
    }
    g.lower = model->lowerLimits();
    g.upper = model->upperLimits();
    g.filteredPairs = model->adjacentLinkPairs();
    g.toolLink = model->toolLink();
    // The hand: the tool frame's parent link and everything below it (palm and fingers); the held
    // object touches these by construction of the grasp.
    const int handRoot = std::max(0, links[std::size_t(g.toolLink)].parent);
    for (std::size_t l = 0; l < links.size(); ++l) {
        int at = int(l);
        while (at >= 0 && at != handRoot) at = links[std::size_t(at)].parent;
        if (at == handRoot) g.handLinks.push_back(int(l));
    }
    const auto& joints = model->joints();
    for (std::size_t l = 0; l < links.size(); ++l) {
        int at = int(l);
        while (at > 0 && joints[std::size_t(links[std::size_t(at)].parentJoint)].type == robot::JointType::Fixed)
            at = links[std::size_t(at)].parent;
        if (at == 0) g.staticLinks.push_back(int(l));
    }
    // Motion bounds: walk each link's chain up to the root. A revolute joint J moves link l's origin
    // on a circle about J's axis, whose radius is at most the summed offsets of the joints below J
    // on the way to l (each joint frame sits at its parent link's frame plus `origin`; a child link
    // frame is on its joint's axis), plus the full travel of the prismatic joints among them.
    const int dof = model->dof();
    if (dof <= 64) {
        g.movedBy.assign(links.size(), 0);
        g.axisReach.assign(links.size(), std::vector<double>(std::size_t(dof), 0.0));
        g.prismatic.assign(std::size_t(dof), 0);
        for (const auto& j : joints)
            if (j.qIndex >= 0) g.prismatic[std::size_t(j.qIndex)] = j.type == robot::JointType::Prismatic;
        for (std::size_t l = 0; l < links.size(); ++l) {
            double below = 0.0;  // offsets from the current joint's frame down to l's origin
            for (int at = int(l); at > 0; at = links[std::size_t(at)].parent) {
                const robot::Joint& j = joints[std::size_t(links[std::size_t(at)].parentJoint)];
                if (j.qIndex >= 0) {
                    g.movedBy[l] |= std::uint64_t(1) << j.qIndex;
                    g.axisReach[l][std::size_t(j.qIndex)] = below;
                    if (j.type == robot::JointType::Prismatic)
                        below += std::max(std::abs(j.lower), std::abs(j.upper));
                }
                below += j.origin.translation().norm();
            }
        }
    }
    g.linkPoses = [model, base](const Eigen::VectorXd& q, std::vector<geometry::Pose>& out) {
        if (out.size() != model->links().size()) out.resize(model->links().size());
        model->linkPoses(q, base, out);
    };
    return g;
}

}  // namespace hbf::collision
