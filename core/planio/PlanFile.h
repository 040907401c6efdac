#pragma once

#include "io/JsonValue.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hbf::planio {

// A plan file, version 1 (docs/plan-format.md): plain data, exactly what the file says. Numbers are
// kept as the doubles written, so writePlan(parsePlan(writePlan(p))) is byte for byte the same
// text. Object, region and variable references are names (ids in the scene), never indices, so a
// plan reads the same to a person as to the program.

// A rigid pose: position (metres) and unit quaternion (w, x, y, z), as in the scene format.
struct PlanPose {
    std::array<double, 3> xyz{0.0, 0.0, 0.0};
    std::array<double, 4> quat{1.0, 0.0, 0.0, 0.0};
    bool operator==(const PlanPose&) const = default;
};

// The object in the hand and where the hand holds it (object frame in the tool frame).
struct PlanGrasp {
    std::string object;
    PlanPose grasp;
    bool operator==(const PlanGrasp&) const = default;
};

// What a tabletop action does in the world (manipulation::ManipulationPayload, with names for
// indices): everything playback and the independent validator need.
struct PlanMotion {
    std::string kind;                        // move, move_holding, pick, place, push, stack, ...
    std::vector<std::vector<double>> path;   // robot configurations, joined by straight segments
    std::optional<PlanGrasp> held;           // move_holding: carried; pick/place/stack: the grasp
    std::string object;                      // pick, place, stack, push, clean, cook
    std::optional<PlanPose> objectBefore;    // with `object`
    std::optional<PlanPose> objectAfter;     // with `object`
    std::vector<PlanPose> objectPath;        // push: the pushed object at each waypoint of `path`
    std::string base;                        // stack: the object below
    std::string region;                      // clean, cook: the sink or stove
    bool operator==(const PlanMotion&) const = default;
};

// One assignment `variable := value`, by name and label (discrete plans).
struct PlanEffect {
    std::string variable;
    std::string value;
    bool operator==(const PlanEffect&) const = default;
};

struct PlanAction {
    std::string name;
    std::string actionTemplate;
    std::vector<std::int64_t> args;
    double cost = 1.0;
    std::vector<PlanEffect> effects;   // discrete plans (blocksworld)
    std::optional<PlanMotion> motion;  // tabletop plans
    // Where the action was in the file (0:0 when built in memory), for the messages of a plan that
    // does not fit its scene. Not part of the plan's value.
    io::SourcePos pos;
    bool operator==(const PlanAction& o) const {
        return name == o.name && actionTemplate == o.actionTemplate && args == o.args &&
               cost == o.cost && effects == o.effects && motion == o.motion;
    }
};

// The planner settings the plan was found with: enough to run the same search again.
struct PlanSettings {
    std::string heuristic = "ff";
    std::string search = "gbfs";
    std::uint64_t seed = 1;
    std::optional<double> timeoutS;
    std::optional<std::int64_t> maxIterations;
    std::optional<bool> greedyGrowth;  // absent: the domain's default (docs/algorithm.md)
    // Every declared parameter (hbf plan --list-params) whose value in the run differed from its
    // default, in declaration order; a boolean is 0 or 1.
    std::vector<std::pair<std::string, double>> params;
    bool operator==(const PlanSettings&) const = default;
};

struct PlanFile {
    static constexpr const char* kFormat = "hbf-plan";
    static constexpr int kVersion = 1;

    // The scene the plan belongs to: its path as given to the planner, its kind, the name it gives
    // itself, and the FNV-1a 64 hash of its bytes (sceneHash(), 16 hex digits).
    std::string scenePath;
    std::string sceneKind;  // tabletop or blocksworld
    std::string sceneName;
    std::string sceneHash;

    PlanSettings settings;

    // The run's outcome (planner::PlanStatus as text) and counters, in a fixed order; no wall-clock
    // time, so that one seed gives byte-identical files.
    std::string status;
    double cost = 0.0;
    std::vector<std::pair<std::string, double>> statistics;  // counters and seconds

    std::vector<PlanAction> actions;

    bool operator==(const PlanFile&) const = default;
};

}  // namespace hbf::planio
