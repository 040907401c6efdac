#pragma once

#include "planner/model/PlannerOptions.h"
#include "planner/model/Problem.h"
#include "scene/PlannerSettings.h"
#include "scene/Scene.h"
#include "scene/SceneKind.h"
#include "scene/SceneLoader.h"
#include "util/Params.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hbf::manipulation {
class ManipulationDomain;
class ManipulationWorld;
struct TabletopProblem;  // manipulation/TabletopProblem.h
}  // namespace hbf::manipulation

namespace hbf::planio {

// A problem file loaded for planning or for re-validating a plan: the planner's problem, and for
// a tabletop scene the domain behind it (the world the independent validator re-simulates in).
struct LoadedProblem {
    std::string path;
    std::string kind;  // "tabletop" or "blocksworld" (scene::detectSceneKind)
    std::string hash;  // sceneFileHash() of the file's bytes
    std::unique_ptr<planner::Problem> problem;
    std::shared_ptr<manipulation::ManipulationDomain> domain;  // tabletop only
    const manipulation::ManipulationWorld* world() const;      // nullptr for blocksworld
    scene::PlannerSettings planner;  // the scene's planner block (empty for blocksworld)
    // Every declared parameter's value for this problem (runParams): what a plan file and a
    // benchmark row record (ParamSet::changed()) so that the run can be made again.
    ParamSet params;
};

// A caller's explicit settings of declared parameters, in the order they were made (--set).
using ParamSettings = std::vector<std::pair<std::string, double>>;

// The options a problem file is loaded with: scene::fullLoadOptions(), with planner.params checked
// against allParams() (a bad name or value is an error at its line).
scene::SceneLoadOptions problemLoadOptions();

// The declared parameters of a run, in four layers, each over the one before: the declared
// defaults (allParams()), the option preset of the scene's kind (presetFor()), the scene's
// planner.params, then the caller's settings. Throws std::invalid_argument with the declaration's
// message when a value does not fit (the loader has checked a scene's already).
ParamSet runParams(scene::SceneKind kind, const scene::PlannerSettings& scene,
                   const ParamSettings& caller = {});

// Which typed settings the caller chose itself (a command-line flag, a field the user set); the
// others come from the scene's planner block when it has them.
struct GivenSettings {
    bool heuristic = false;
    bool search = false;
    bool seed = false;
};

// The planner options of a run under the same layering as runParams(): `caller`'s heuristic,
// search and seed where `given` says so, else the scene's, else `caller`'s defaults; then the
// scene's search.* parameters, then `caller`'s own settings (PlannerOptions applies settings in
// order over the domain's preset, so the caller's win). Throws std::invalid_argument when a scene
// value does not fit the declaration.
planner::PlannerOptions layeredOptions(const scene::PlannerSettings& scene,
                                       const planner::PlannerOptions& caller,
                                       const GivenSettings& given);

// The planner's problem of a tabletop scene already in memory (the window's document), built as
// loadProblemFile() builds a file's: with runParams(tabletop, scene.planner, settings).
std::unique_ptr<planner::Problem> tabletopProblem(const scene::Scene& scene,
                                                  const ParamSettings& settings = {});

// Loads a problem file of either kind with every check the planner relies on (the scene's
// fullLoadOptions(), the blocksworld loader). Every problem is one blocksworld::ProblemFileError
// whose what() names the file, and where the loader knows them, line, column and field.
// `settings` are the caller's explicit parameter values; the problem is built with
// runParams(kind, the scene's planner block, settings).
LoadedProblem loadProblemFile(const std::string& path, const ParamSettings& settings = {});

}  // namespace hbf::planio
