#include "scene/RobotJointCount.h"

#include "geometry/IsolatedMeshImporter.h"
#include "robot/RobotModel.h"

namespace hbf::scene {

std::optional<std::size_t> robotJointCount(const RobotSpec& robot) {
    const robot::RobotModel model = robot.model.empty()
                                        ? robot::RobotModel::fromUrdfFile(robot.urdfFile)
                                        : robot::RobotModel::builtin(robot.model);
    return static_cast<std::size_t>(model.dof());
}

SceneLoadOptions fullLoadOptions() {
    SceneLoadOptions options;
    options.robotJointCount = &robotJointCount;
    // In a child process: a mesh that crashes assimp must not take the window down with it.
    options.meshImporter = [](const std::filesystem::path& file) {
        return geometry::IsolatedMeshImporter::loadShared(file);
    };
    return options;
}

}  // namespace hbf::scene
