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
    : world_(std::move(world)), path_(std::move(path)), held_(held) {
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
    for (const Ball& b : balls) radii_.push_back(static_cast<float>(b.radius));
    for (size_t i = 0; i < balls.size(); ++i)
        ballLinks_.push_back(held_ && i + 1 == balls.size() ? -1 : balls[i].link);
    std::vector<geometry::Pose> poses(links.size());
    bounds_.setEmpty();
    centres_.reserve(balls.size() * static_cast<size_t>(sampleCount_));
    sampleBounds_.reserve(static_cast<size_t>(sampleCount_));
    Eigen::VectorXd q;
    for (int k = 0; k < sampleCount_; ++k) {
        sample(k, q);
        robot.linkPoses(q, world_->base(), poses);
        Eigen::AlignedBox3d box;
        box.setEmpty();
        for (const Ball& b : balls) {
            const Eigen::Vector3d c = poses[static_cast<size_t>(b.link)] * b.centre;
            centres_.push_back(c.cast<float>());
            box.extend(c - Eigen::Vector3d::Constant(b.radius));
            box.extend(c + Eigen::Vector3d::Constant(b.radius));
        }
        sampleBounds_.push_back(box);
        bounds_.extend(box);
    }
}

bool LazySweep::collides(int object, const geometry::Pose& pose) const {
    if (held_ && held_->object == object) return false;
    std::call_once(built_, [this] { build(); });
    const Eigen::AlignedBox3d local = world_->objectShape(object).localBounds();
    const Eigen::Vector3d centre = pose * local.center();
    const double radius = 0.5 * local.diagonal().norm();
    // Conservative: the balls contain every shape at every sample, so an object that meets none of
    // them cannot touch the sweep; only the samples whose balls it meets get the exact test.
    if (bounds_.isEmpty() || bounds_.exteriorDistance(centre) > radius) return false;
    const size_t perSample = radii_.size();
    const collision::ObjectPlacement placed{object, pose};
    const Eigen::Vector3f c = centre.cast<float>();
    const float r = static_cast<float>(radius) + 1e-4f;  // float round-off
    Eigen::VectorXd q;
    for (size_t k = 0; k < static_cast<size_t>(sampleCount_); ++k) {
        if (sampleBounds_[k].exteriorDistance(centre) > radius) continue;
        // Only the links (and the held object) whose ball the object meets can touch it.
        std::uint64_t links = 0;
        bool heldNear = false, near = false;
        for (size_t i = 0; i < perSample; ++i) {
            if ((centres_[k * perSample + i] - c).norm() > radii_[i] + r) continue;
            near = true;
            const int link = ballLinks_[i];
            if (link < 0) heldNear = true;
            else if (link < 64) links |= std::uint64_t(1) << link;
            else links = ~std::uint64_t(0);
        }
        if (!near) continue;
        sample(static_cast<int>(k), q);
        if (world_->collision().robotPartCollidesWithObject(q, held_, placed, links, heldNear)) return true;
    }
    return false;
}

}  // namespace hbf::manipulation
