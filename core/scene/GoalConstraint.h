#pragma once

#include <optional>
#include <string>

namespace hbf::scene {

// One goal constraint (docs/algorithm.md: a goal is a set of constraints).
struct GoalConstraint {
    enum class Type { InRegion, On, Holding, HandEmpty, RobotAtHome, Cleaned, Cooked };

    Type type = Type::InRegion;
    std::string object;  // InRegion, On, Holding, Cleaned, Cooked
    std::string region;  // InRegion
    std::string base;    // On: the object or fixture it must rest on

    static GoalConstraint inRegion(std::string object, std::string region);
    static GoalConstraint on(std::string object, std::string base);
    static GoalConstraint holding(std::string object);
    static GoalConstraint handEmpty();
    static GoalConstraint robotAtHome();
    static GoalConstraint cleaned(std::string object);
    static GoalConstraint cooked(std::string object);

    bool operator==(const GoalConstraint&) const = default;
};

// The JSON name ("in_region", "on", ...), and back (nullopt when unknown).
const char* toString(GoalConstraint::Type type);
std::optional<GoalConstraint::Type> goalTypeFromString(const std::string& name);

}  // namespace hbf::scene
