#include "planio/ProblemFile.h"

#include "blocksworld/BlocksWorldDomain.h"
#include "blocksworld/BlocksWorldLoader.h"
#include "io/FileIo.h"
#include "manipulation/ManipulationParams.h"
#include "manipulation/TabletopProblem.h"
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

// The scene's planner block sets two of the domain's parameters itself (ManipulationWorld applies
// it); a caller's explicit value for one of those is written into that block, so that the caller
// wins over the scene.
manipulation::TabletopProblem tabletopProblem(scene::Scene scene, const ParamSet& params) {
    if (params.empty()) return manipulation::buildTabletopProblem(scene);
    for (const auto& [name, value] : params.changed()) {
        if (name == "manip.motion.resolution") scene.planner.motionResolution = value;
        if (name == "manip.samples.per_batch")
            scene.planner.samplesPerBatch = static_cast<std::uint64_t>(value);
    }
    return manipulation::buildTabletopProblem(scene, manipulation::manipulationParamsFrom(params));
}

LoadedProblem loadProblemFile(const std::string& path, const ParamSet& params) {
    LoadedProblem out;
    out.path = path;
    try {
        const scene::SceneKind kind = scene::detectSceneKind(path);
        out.kind = scene::toString(kind);
        out.hash = sceneFileHash(path);
        if (kind == scene::SceneKind::Blocksworld) {
            out.problem =
                blocksworld::BlocksWorldDomain(blocksworld::BlocksWorldLoader::loadFile(path))
                    .makeProblem();
        } else {
            manipulation::TabletopProblem t =
                tabletopProblem(scene::loadScene(path, scene::fullLoadOptions()), params);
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
