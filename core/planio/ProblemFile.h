#pragma once

#include "planner/model/Problem.h"
#include "scene/Scene.h"
#include "util/Params.h"

#include <memory>
#include <string>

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
};

// Loads a problem file of either kind with every check the planner relies on (the scene's
// fullLoadOptions(), the blocksworld loader). Every problem is one blocksworld::ProblemFileError
// whose what() names the file, and where the loader knows them, line, column and field.
// `params` (allParams(), with the caller's settings) sets the domain's declared parameters; empty:
// their defaults. A manip.* value set there overrides the scene's own planner block.
LoadedProblem loadProblemFile(const std::string& path, const ParamSet& params = {});

// The tabletop problem of a loaded scene with the domain's (manip.*) parameters of `params`
// (allParams(), with the caller's settings; empty: their defaults), as loadProblemFile builds it:
// the GUI plans its open scene through this, so that the same settings give the same plan.
manipulation::TabletopProblem tabletopProblem(scene::Scene scene, const ParamSet& params);

}  // namespace hbf::planio
