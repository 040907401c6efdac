#include "scene/Scene.h"

#include "scene/SceneKind.h"

#include <algorithm>

namespace hbf::scene {

namespace {

template <typename T>
const T* findById(const std::vector<T>& items, const std::string& id) {
    const auto it =
        std::find_if(items.begin(), items.end(), [&](const T& x) { return x.id == id; });
    return it == items.end() ? nullptr : &*it;
}

}  // namespace

bool ShapeSpec::operator==(const ShapeSpec& other) const {
    const geometry::Shape& a = shape;
    const geometry::Shape& b = other.shape;
    return a.kind == b.kind && a.size == b.size && a.radius == b.radius && a.length == b.length &&
           a.meshPath == b.meshPath && meshScale == other.meshScale;
}

bool RobotSpec::operator==(const RobotSpec& other) const {
    return model == other.model && urdf == other.urdf && base == other.base &&
           initial == other.initial && home == other.home && capabilities == other.capabilities;
}

RobotCapabilities RobotSpec::effectiveCapabilities() const {
    if (capabilities) return *capabilities;
    return model.empty() ? defaultUrdfCapabilities() : builtInCapabilities(model);
}

const std::vector<std::string>& builtInRobotModels() {
    static const std::vector<std::string> names = {"pusher", "gripper", "panda"};
    return names;
}

const char* toString(FixtureRole role) {
    switch (role) {
        case FixtureRole::Table:
            return "table";
        case FixtureRole::Wall:
            return "wall";
        case FixtureRole::Shelf:
            return "shelf";
        case FixtureRole::Obstacle:
            return "obstacle";
    }
    return "?";
}

const char* toString(RegionRole role) {
    switch (role) {
        case RegionRole::Plain:
            return "plain";
        case RegionRole::Sink:
            return "sink";
        case RegionRole::Stove:
            return "stove";
    }
    return "?";
}

GoalConstraint GoalConstraint::inRegion(std::string object, std::string region) {
    GoalConstraint g;
    g.type = Type::InRegion;
    g.object = std::move(object);
    g.region = std::move(region);
    return g;
}

GoalConstraint GoalConstraint::on(std::string object, std::string base) {
    GoalConstraint g;
    g.type = Type::On;
    g.object = std::move(object);
    g.base = std::move(base);
    return g;
}

GoalConstraint GoalConstraint::holding(std::string object) {
    GoalConstraint g;
    g.type = Type::Holding;
    g.object = std::move(object);
    return g;
}

GoalConstraint GoalConstraint::handEmpty() {
    GoalConstraint g;
    g.type = Type::HandEmpty;
    return g;
}

GoalConstraint GoalConstraint::robotAtHome() {
    GoalConstraint g;
    g.type = Type::RobotAtHome;
    return g;
}

GoalConstraint GoalConstraint::cleaned(std::string object) {
    GoalConstraint g;
    g.type = Type::Cleaned;
    g.object = std::move(object);
    return g;
}

GoalConstraint GoalConstraint::cooked(std::string object) {
    GoalConstraint g;
    g.type = Type::Cooked;
    g.object = std::move(object);
    return g;
}

const char* toString(GoalConstraint::Type type) {
    using T = GoalConstraint::Type;
    switch (type) {
        case T::InRegion:
            return "in_region";
        case T::On:
            return "on";
        case T::Holding:
            return "holding";
        case T::HandEmpty:
            return "hand_empty";
        case T::RobotAtHome:
            return "robot_at_home";
        case T::Cleaned:
            return "cleaned";
        case T::Cooked:
            return "cooked";
    }
    return "?";
}

std::optional<GoalConstraint::Type> goalTypeFromString(const std::string& name) {
    using T = GoalConstraint::Type;
    for (T t :
         {T::InRegion, T::On, T::Holding, T::HandEmpty, T::RobotAtHome, T::Cleaned, T::Cooked}) {
        if (name == toString(t)) return t;
    }
    return std::nullopt;
}

bool PlannerSettings::empty() const {
    return !search && !heuristic && !seed && !timeoutS && !maxIterations && params.empty();
}

const SceneParam* PlannerSettings::findParam(const std::string& name) const {
    for (const SceneParam& p : params)
        if (p.name == name) return &p;
    return nullptr;
}

void PlannerSettings::setParam(const std::string& name, double value, bool boolean) {
    for (SceneParam& p : params) {
        if (p.name == name) {
            p.value = value;
            p.boolean = boolean;
            return;
        }
    }
    params.push_back({name, value, boolean});
}

const char* toString(SceneKind kind) {
    return kind == SceneKind::Blocksworld ? "blocksworld" : "tabletop";
}

std::optional<SceneKind> sceneKindFromString(const std::string& name) {
    if (name == "tabletop") return SceneKind::Tabletop;
    if (name == "blocksworld") return SceneKind::Blocksworld;
    return std::nullopt;
}

const Fixture* Scene::findFixture(const std::string& id) const {
    return findById(fixtures, id);
}
const Region* Scene::findRegion(const std::string& id) const {
    return findById(regions, id);
}
const MovableObject* Scene::findObject(const std::string& id) const {
    return findById(objects, id);
}

double Scene::fixtureTop(const Fixture& fixture) const {
    return fixture.shape.shape.worldBounds(fixture.pose.isometry()).max().z();
}

Eigen::AlignedBox3d Scene::regionBox(const Region& region) const {
    if (region.kind == Region::Kind::Volume) return {region.min, region.max};
    const Fixture* f = findFixture(region.fixture);
    const double top = f ? fixtureTop(*f) : 0.0;
    return {Eigen::Vector3d(region.min.x(), region.min.y(), top),
            Eigen::Vector3d(region.max.x(), region.max.y(), top + kAreaHeight)};
}

bool Scene::operator==(const Scene& other) const {
    return name == other.name && description == other.description && robot == other.robot &&
           fixtures == other.fixtures && regions == other.regions && objects == other.objects &&
           goal == other.goal && planner == other.planner;
}

}  // namespace hbf::scene
