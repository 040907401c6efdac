#include "planio/ProblemFile.h"

#include "blocksworld/BlocksWorldDomain.h"
#include "blocksworld/BlocksWorldLoader.h"
#include "io/FileIo.h"
#include "manipulation/TabletopProblem.h"
#include "planio/SceneHash.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

#include <stdexcept>

namespace hbf::planio {

using blocksworld::ProblemFileError;

const manipulation::ManipulationWorld* LoadedProblem::world() const {
    return domain ? &domain->world() : nullptr;
}

LoadedProblem loadProblemFile(const std::string& path) {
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
            manipulation::TabletopProblem t = manipulation::buildTabletopProblem(
                scene::loadScene(path, scene::fullLoadOptions()));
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
