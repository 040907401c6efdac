#include "manipulation/LazySweep.h"

#include "manipulation/ManipulationWorld.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hbf::manipulation {
namespace {

// A ball about the centre of a set of boxes (in one frame) that contains them, plus 1 mm for the
// collision margin and round-off (and the float storage of the centres).
struct Ball {
    int link;
    Eigen::Vector3d centre;
    double radius;
};

Ball ballAround(int link, const std::vector<Eigen::Vector3d>& corners) {
    Eigen::AlignedBox3d box;
    box.setEmpty();
    for (const Eigen::Vector3d& c : corners) box.extend(c);
    const Eigen::Vector3d centre = box.center();
    double r = 0.0;
    for (const Eigen::Vector3d& c : corners) r = std::max(r, (c - centre).norm());
    return {link, centre, r + 1e-3};
}

void addCorners(const geometry::Shape& shape, const geometry::Pose& origin,
                std::vector<Eigen::Vector3d>& out) {
    const Eigen::AlignedBox3d b = shape.localBounds();
    for (int k = 0; k < 8; ++k)
        out.push_back(origin * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
}

}  // namespace

LazySweep::LazySweep(std::shared_ptr<const ManipulationWorld> world,
                     std::vector<Eigen::VectorXd> samples,
                     std::optional<collision::Attachment> held)
    : world_(std::move(world)), path_(std::move(samples)), held_(held) {
    for (int i = 0; i < static_cast<int>(path_.size()); ++i) offsets_.push_back(i);
    sampleCount_ = static_cast<int>(path_.size());
}

LazySweep::LazySweep(std::shared_ptr<const ManipulationWorld> world,
                     std::vector<Eigen::VectorXd> path, double resolution,
                     std::optional<collision::Attachment> held)
    : world_(std::move(world)), path_(std::move(path)), resolution_(resolution), held_(held) {
    if (!(resolution > 0.0))
        throw std::invalid_argument("LazySweep: resolution must be positive");
    if (path_.empty()) return;
    offsets_.push_back(0);
    for (size_t i = 1; i < path_.size(); ++i) {
        const int steps =
            std::max(1, static_cast<int>(std::ceil((path_[i] - path_[i - 1]).norm() / resolution)));
        offsets_.push_back(offsets_.back() + steps);
    }
    sampleCount_ = offsets_.back() + 1;
}

void LazySweep::sample(int k, Eigen::VectorXd& q) const {
    // The waypoint at or before k.
    const auto it = std::upper_bound(offsets_.begin(), offsets_.end(), k) - 1;
    const auto i = static_cast<size_t>(it - offsets_.begin());
    if (*it == k || i + 1 == path_.size()) {
        q = path_[i];
        return;
    }
    const int steps = offsets_[i + 1] - offsets_[i];
    q = path_[i] + (path_[i + 1] - path_[i]) * (double(k - offsets_[i]) / steps);
}

void LazySweep::build() const {
    const robot::RobotModel& robot = world_->robot();
    const collision::RobotGeometry& geometry = world_->collision().robot();
    const auto& links = robot.links();
    std::vector<Ball> balls;
    for (size_t l = 0; l < links.size(); ++l) {
        std::vector<Eigen::Vector3d> corners;
        for (const robot::CollisionShape& c : links[l].collision)
            addCorners(c.shape, c.origin, corners);
        if (!corners.empty()) balls.push_back(ballAround(static_cast<int>(l), corners));
    }
    if (held_) {
        std::vector<Eigen::Vector3d> corners;
        addCorners(world_->objectShape(held_->object), held_->grasp, corners);
        balls.push_back(ballAround(robot.toolLink(), corners));
    }
    for (size_t i = 0; i < balls.size(); ++i)
        ballLinks_.push_back(held_ && i + 1 == balls.size() ? -1 : balls[i].link);
    const size_t perGroup = balls.size();
    const bool bounded = geometry.hasMotionBounds();
    const int dof = robot.dof();
    // Per ball: how fast its points can move per unit of each joint (RobotGeometry's bounds).
    std::vector<double> rates(perGroup * static_cast<size_t>(dof), 0.0);
    if (bounded) {
        for (size_t b = 0; b < perGroup; ++b) {
            const double extent = balls[b].centre.norm() + balls[b].radius;
            for (int j = 0; j < dof; ++j)
                rates[b * static_cast<size_t>(dof) + static_cast<size_t>(j)] =
                    geometry.pointRate(balls[b].link, j, extent);
        }
    }
    std::vector<geometry::Pose> poses(links.size());
    bounds_.setEmpty();
    Eigen::VectorXd q;
    std::vector<double> perStep(perGroup, 0.0);
    // Samples first..last of one segment whose step (joint change per sample) is `step`.
    auto addRange = [&](int segment, int first, int last, const Eigen::VectorXd& step) {
        for (size_t b = 0; b < perGroup; ++b) {
            double v = 0.0;
            for (int j = 0; j < dof; ++j) v += rates[b * static_cast<size_t>(dof) + static_cast<size_t>(j)] * std::abs(step[j]);
            perStep[b] = v;
        }
        const int size = bounded ? kGroup : 1;
        for (int g0 = first; g0 <= last; g0 += size) {
            Group g;
            g.segment = segment;
            g.first = g0;
            g.last = std::min(last, g0 + size - 1);
            const int mid = (g.first + g.last) / 2;
            const int reach = std::max(mid - g.first, g.last - mid);
            sample(mid, q);
            robot.linkPoses(q, world_->base(), poses);
            g.bounds.setEmpty();
            for (size_t b = 0; b < perGroup; ++b) {
                const Eigen::Vector3d c = poses[static_cast<size_t>(balls[b].link)] * balls[b].centre;
                const double r = balls[b].radius + perStep[b] * reach + (reach > 0 ? 1e-6 : 0.0);
                centres_.push_back(c.cast<float>());
                radii_.push_back(static_cast<float>(r));
                g.bounds.extend(c - Eigen::Vector3d::Constant(r));
                g.bounds.extend(c + Eigen::Vector3d::Constant(r));
            }
            groups_.push_back(g);
            bounds_.extend(g.bounds);
        }
    };
    if (path_.size() == 1 || offsets_.size() < 2) {
        if (sampleCount_ > 0) addRange(-1, 0, sampleCount_ - 1, Eigen::VectorXd::Zero(dof));
        return;
    }
    for (size_t i = 0; i + 1 < path_.size(); ++i) {
        const int steps = offsets_[i + 1] - offsets_[i];
        const Eigen::VectorXd step = (path_[i + 1] - path_[i]) / steps;
        // Segment i owns its samples after its first waypoint (the first segment also owns sample 0).
        addRange(resolution_ > 0.0 ? static_cast<int>(i) : -1, i == 0 ? 0 : offsets_[i] + 1, offsets_[i + 1], step);
    }
}

bool LazySweep::collides(int object, const geometry::Pose& pose) const {
    if (held_ && held_->object == object) return false;
    std::call_once(built_, [this] { build(); });
    const Eigen::AlignedBox3d local = world_->objectShape(object).localBounds();
    const Eigen::Vector3d centre = pose * local.center();
    const double radius = 0.5 * local.diagonal().norm();
    // Conservative: the balls contain every shape at every sample of their group, so an object
    // that meets none of them cannot touch the sweep there; only the groups whose balls it meets
    // get the exact test, of the links whose balls it meets.
    if (bounds_.isEmpty() || bounds_.exteriorDistance(centre) > radius) return false;
    const size_t perGroup = ballLinks_.size();
    const collision::ObjectPlacement placed{object, pose};
    const Eigen::Vector3f c = centre.cast<float>();
    const float r = static_cast<float>(radius) + 1e-4f;  // float round-off
    Eigen::VectorXd q;
    for (size_t g = 0; g < groups_.size(); ++g) {
        if (groups_[g].bounds.exteriorDistance(centre) > radius) continue;
        const Group& grp = groups_[g];
        // The balls the object meets; a segment's stretch only needs to know there is one, the
        // one-configuration sweep tests the links (and the held object) they belong to.
        const bool byLink = grp.segment < 0;
        std::uint64_t links = 0;
        bool heldNear = false, near = false;
        for (size_t i = 0; i < perGroup && (byLink || !near); ++i) {
            if ((centres_[g * perGroup + i] - c).norm() > radii_[g * perGroup + i] + r) continue;
            near = true;
            const int link = ballLinks_[i];
            if (link < 0) heldNear = true;
            else if (link < 64) links |= std::uint64_t(1) << link;
            else links = ~std::uint64_t(0);
        }
        if (!near) continue;
        if (!byLink) {
            // The group's samples, and those of the next groups of the segment the object also
            // comes near, with the segment check's clearance bound (it skips samples the object
            // cannot reach).
            size_t end = g;
            while (end + 1 < groups_.size() && groups_[end + 1].segment == grp.segment &&
                   groups_[end + 1].bounds.exteriorDistance(centre) <= radius)
                ++end;
            const auto seg = static_cast<size_t>(grp.segment);
            const int base = offsets_[seg];
            const collision::SegmentCheck r = world_->collision().checkSegmentSamples(
                path_[seg], path_[seg + 1], held_, std::span(&placed, 1), resolution_, false,
                grp.first - base, groups_[end].last - base);
            if (!r.free) return true;
            g = end;
            continue;
        }
        for (int k = grp.first; k <= grp.last; ++k) {
            sample(k, q);
            if (world_->collision().robotPartCollidesWithObject(q, held_, placed, links, heldNear))
                return true;
        }
    }
    return false;
}

}  // namespace hbf::manipulation
