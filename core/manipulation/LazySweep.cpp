#include "manipulation/LazySweep.h"

#include "manipulation/ManipulationWorld.h"

namespace hbf::manipulation {
namespace {

// A ball about a shape's bounding-box centre (in its link's frame) that contains it, plus 1 mm for
// the collision margin and round-off.
struct Ball {
    int link;
    Eigen::Vector3d centre;
    double radius;
};

Ball ballOf(int link, const geometry::Shape& shape, const geometry::Pose& origin) {
    const Eigen::AlignedBox3d b = shape.localBounds();
    return {link, origin * b.center(), 0.5 * b.diagonal().norm() + 1e-3};
}

}  // namespace

LazySweep::LazySweep(std::shared_ptr<const ManipulationWorld> world,
                     std::vector<Eigen::VectorXd> samples,
                     std::optional<collision::Attachment> held)
    : world_(std::move(world)), samples_(std::move(samples)), held_(held) {
    const robot::RobotModel& robot = world_->robot();
    const auto& links = robot.links();
    std::vector<Ball> balls;
    for (size_t l = 0; l < links.size(); ++l) {
        for (const robot::CollisionShape& c : links[l].collision)
            balls.push_back(ballOf(static_cast<int>(l), c.shape, c.origin));
    }
    if (held_)
        balls.push_back(ballOf(robot.toolLink(), world_->objectShape(held_->object), held_->grasp));
    std::vector<geometry::Pose> poses(links.size());
    bounds_.setEmpty();
    spheres_.reserve(balls.size() * samples_.size());
    sampleBounds_.reserve(samples_.size());
    for (const Eigen::VectorXd& q : samples_) {
        robot.linkPoses(q, world_->base(), poses);
        Eigen::AlignedBox3d box;
        box.setEmpty();
        for (const Ball& b : balls) {
            const Eigen::Vector3d c = poses[static_cast<size_t>(b.link)] * b.centre;
            spheres_.push_back({c, b.radius});
            box.extend(c - Eigen::Vector3d::Constant(b.radius));
            box.extend(c + Eigen::Vector3d::Constant(b.radius));
        }
        sampleBounds_.push_back(box);
        bounds_.extend(box);
    }
}

bool LazySweep::collides(int object, const geometry::Pose& pose) const {
    if (held_ && held_->object == object) return false;
    const Eigen::AlignedBox3d local = world_->objectShape(object).localBounds();
    const Eigen::Vector3d centre = pose * local.center();
    const double radius = 0.5 * local.diagonal().norm();
    // Conservative: the balls contain every shape at every sample, so an object that meets none of
    // them cannot touch the sweep; only the samples whose balls it meets get the exact test.
    if (bounds_.isEmpty() || bounds_.exteriorDistance(centre) > radius) return false;
    const size_t perSample = samples_.empty() ? 0 : spheres_.size() / samples_.size();
    const collision::ObjectPlacement placed{object, pose};
    for (size_t k = 0; k < samples_.size(); ++k) {
        if (sampleBounds_[k].exteriorDistance(centre) > radius) continue;
        bool near = false;
        for (size_t i = k * perSample; i < (k + 1) * perSample && !near; ++i) {
            near = (spheres_[i].centre - centre).norm() <= spheres_[i].radius + radius;
        }
        if (near &&
            world_->collision().robotCollidesWithObjects(samples_[k], held_, std::span(&placed, 1)))
            return true;
    }
    return false;
}

}  // namespace hbf::manipulation
