#include "planio/ProblemFile.h"

#include "blocksworld/BlocksWorldDomain.h"
#include "blocksworld/BlocksWorldLoader.h"
#include "io/FileIo.h"
#include "manipulation/ManipulationParams.h"
#include "manipulation/TabletopProblem.h"
#include "planio/ParamCatalogue.h"
#include "planio/SceneHash.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

#include <cstdint>
#include <stdexcept>

namespace hbf::planio {

using blocksworld::ProblemFileError;

const manipulation::ManipulationWorld* LoadedProblem::world() const {
    return domain ? &domain->world() : nullptr;
}

scene::SceneLoadOptions problemLoadOptions() {
    scene::SceneLoadOptions options = scene::fullLoadOptions();
    options.declaredParams = &declaredParams();
    return options;
}

ParamSet runParams(scene::SceneKind kind, const scene::PlannerSettings& scene,
                   const ParamSettings& caller) {
    ParamSet params = allParams();
    if (const auto error = planner::applyPresetValues(params, presetFor(kind)))
        throw std::invalid_argument(*error);
    for (const scene::SceneParam& p : scene.params) {
        if (const auto error = params.set(p.name, p.value))
            throw std::invalid_argument("planner.params: " + *error);
    }
    for (const auto& [name, value] : caller) {
        if (const auto error = params.set(name, value)) throw std::invalid_argument(*error);
    }
    return params;
}

planner::PlannerOptions layeredOptions(const scene::PlannerSettings& scene,
                                       const planner::PlannerOptions& caller,
                                       const GivenSettings& given) {
    planner::PlannerOptions options;
    options.heuristic = caller.heuristic;
    options.search = caller.search;
    options.seed = caller.seed;
    if (!given.heuristic && scene.heuristic) {
        if (const auto h = planner::parseHeuristic(*scene.heuristic)) options.heuristic = *h;
    }
    if (!given.search && scene.search) {
        if (const auto s = planner::parseSearch(*scene.search)) options.search = *s;
    }
    if (!given.seed && scene.seed) options.seed = *scene.seed;
    for (const scene::SceneParam& p : scene.params) {
        if (p.name.rfind("search.", 0) != 0) continue;
        if (const auto error = options.set(p.name, p.value))
            throw std::invalid_argument("planner.params: " + *error);
    }
    for (const auto& [name, value] : caller.settings()) (void)options.set(name, value);
    return options;
}

std::unique_ptr<planner::Problem> tabletopProblem(const scene::Scene& scene,
                                                  const ParamSettings& settings) {
    const ParamSet params = runParams(scene::SceneKind::Tabletop, scene.planner, settings);
    return manipulation::buildProblem(scene, manipulation::manipulationParamsFrom(params));
}

LoadedProblem loadProblemFile(const std::string& path, const ParamSettings& settings) {
    LoadedProblem out;
    out.path = path;
    try {
        const scene::SceneKind kind = scene::detectSceneKind(path);
        out.kind = scene::toString(kind);
        out.hash = sceneFileHash(path);
        if (kind == scene::SceneKind::Blocksworld) {
            out.params = runParams(kind, {}, settings);
            out.problem =
                blocksworld::BlocksWorldDomain(blocksworld::BlocksWorldLoader::loadFile(path))
                    .makeProblem();
        } else {
            const scene::Scene scene = scene::loadScene(path, problemLoadOptions());
            out.planner = scene.planner;
            out.params = runParams(kind, scene.planner, settings);
            manipulation::TabletopProblem t = manipulation::buildTabletopProblem(
                scene, manipulation::manipulationParamsFrom(out.params));
            out.problem = std::move(t.problem);
            out.domain = std::move(t.domain);
        }
    } catch (const scene::SceneError& e) {
        throw ProblemFileError(e.what(), path, static_cast<int>(e.line()),
                               static_cast<int>(e.column()));
    } catch (const io::FileError& e) {
        throw ProblemFileError(e.what(), path);  // names the file already
    } catch (const ProblemFileError&) {
        throw;
    } catch (const std::invalid_argument& e) {
        throw ProblemFileError(path + ": " + e.what(), path);
    }
    return out;
}

}  // namespace hbf::planio
