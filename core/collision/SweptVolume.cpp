#include "collision/SweptVolume.h"

#include "collision/BulletShape.h"
#include "collision/PairTest.h"

#include <LinearMath/btAabbUtil2.h>

#include <stdexcept>

namespace hbf::collision {

struct SweptVolume::Data {
    std::vector<std::shared_ptr<const BulletShape>> elements;  // robot shapes, then the held object
    std::vector<std::shared_ptr<const BulletShape>> objects;   // every movable object of the world
    std::vector<PlacedShape> placed;                           // sample-major: [sample][element]
    std::vector<btVector3> lo, hi;                             // per (sample, element)
    std::vector<btVector3> sampleLo, sampleHi;                 // per sample
    btVector3 allLo{0, 0, 0}, allHi{0, 0, 0};
    double tolerance = 0;
    double margin = 0;
};

SweptVolume::SweptVolume(const CollisionWorld& world, std::span<const Eigen::VectorXd> configurations,
                         const std::optional<Attachment>& held)
    : samples_(static_cast<int>(configurations.size())), held_(held) {
    if (!world.hasRobot()) throw std::logic_error("SweptVolume: the collision world has no robot");
    auto d = std::make_shared<Data>();
    d->tolerance = world.options().tolerance;
    d->margin = world.options().margin;
    for (const auto& e : world.robotElements()) d->elements.push_back(e.shape);
    for (int o = 0; o < world.objectCount(); ++o) d->objects.push_back(world.objectBody(o).shape);
    if (held) d->elements.push_back(world.objectBody(held->object).shape);
    const RobotGeometry& robot = world.robot();
    if (held && robot.toolLink < 0)
        throw std::invalid_argument("SweptVolume: robot '" + robot.name + "' has no tool link to hold an object");

    const std::size_t n = d->elements.size();
    const auto& robotElements = world.robotElements();
    d->placed.resize(n * configurations.size());
    d->lo.resize(d->placed.size());
    d->hi.resize(d->placed.size());
    d->sampleLo.resize(configurations.size());
    d->sampleHi.resize(configurations.size());
    d->allLo.setValue(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
    d->allHi.setValue(-BT_LARGE_FLOAT, -BT_LARGE_FLOAT, -BT_LARGE_FLOAT);
    std::vector<geometry::Pose> poses;
    for (std::size_t k = 0; k < configurations.size(); ++k) {
        if (configurations[k].size() != robot.dof())
            throw std::invalid_argument("SweptVolume: configuration " + std::to_string(k) + " has " +
                                        std::to_string(configurations[k].size()) + " entries, robot has " +
                                        std::to_string(robot.dof()));
        robot.linkPoses(configurations[k], poses);
        btVector3& slo = d->sampleLo[k];
        btVector3& shi = d->sampleHi[k];
        slo.setValue(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT);
        shi.setValue(-BT_LARGE_FLOAT, -BT_LARGE_FLOAT, -BT_LARGE_FLOAT);
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t at = k * n + i;
            if (i < robotElements.size())
                d->placed[at] = PlacedShape(*d->elements[i], poses[std::size_t(robotElements[i].link)] * robotElements[i].origin);
            else
                d->placed[at] = PlacedShape(*d->elements[i], poses[std::size_t(robot.toolLink)] * held->grasp);
            d->elements[i]->aabb(d->placed[at].transform, d->lo[at], d->hi[at]);
            slo.setMin(d->lo[at]);
            shi.setMax(d->hi[at]);
        }
        d->allLo.setMin(slo);
        d->allHi.setMax(shi);
    }
    data_ = std::move(d);
}

std::optional<int> SweptVolume::firstHit(const BulletShape& shape, const geometry::Pose& pose) const {
    if (samples_ == 0) return std::nullopt;
    const Data& d = *data_;
    const PlacedShape object(shape, pose);
    btVector3 lo, hi;
    shape.aabb(object.transform, lo, hi);
    if (!TestAabbAgainstAabb2(lo, hi, d.allLo, d.allHi)) return std::nullopt;
    PairTestOptions opt;
    opt.tolerance = d.tolerance;
    const std::size_t n = d.elements.size();
    for (int k = 0; k < samples_; ++k) {
        const auto ks = std::size_t(k);
        if (!TestAabbAgainstAabb2(lo, hi, d.sampleLo[ks], d.sampleHi[ks])) continue;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t at = ks * n + i;
            if (TestAabbAgainstAabb2(lo, hi, d.lo[at], d.hi[at]) &&
                shapesPenetrate(d.placed[at], object, opt))
                return k;
        }
    }
    return std::nullopt;
}

std::optional<int> SweptVolume::firstCollision(int object, const geometry::Pose& pose) const {
    if (!data_) return std::nullopt;
    if (object < 0 || object >= int(data_->objects.size()))
        throw std::out_of_range("SweptVolume: no object with index " + std::to_string(object));
    if (held_ && held_->object == object) return std::nullopt;
    return firstHit(*data_->objects[std::size_t(object)], pose);
}

bool SweptVolume::collides(int object, const geometry::Pose& pose) const {
    return firstCollision(object, pose).has_value();
}

bool SweptVolume::collides(const geometry::Shape& shape, const geometry::Pose& pose) const {
    if (!data_) return false;
    const BulletShape bullet(shape, data_->margin, true);
    return firstHit(bullet, pose).has_value();
}

Eigen::AlignedBox3d SweptVolume::bounds() const {
    if (!data_ || samples_ == 0) return {};
    const Data& d = *data_;
    return {Eigen::Vector3d(d.allLo.x(), d.allLo.y(), d.allLo.z()), Eigen::Vector3d(d.allHi.x(), d.allHi.y(), d.allHi.z())};
}

}  // namespace hbf::collision
