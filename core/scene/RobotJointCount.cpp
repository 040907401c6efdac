#include "scene/RobotJointCount.h"

#include "geometry/MeshLoader.h"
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
    options.meshImporter = [](const std::filesystem::path& file) {
        return geometry::MeshLoader::loadShared(file);
    };
    return options;
}

}  // namespace hbf::scene
