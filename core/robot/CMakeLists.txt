hbf_core_library(robot SOURCES
  InverseKinematics.cpp
  RobotModel.cpp
  UrdfReader.cpp
  PUBLIC hbf_geometry
  PRIVATE hbf_util hbf_dep_urdfdom tinyxml2::tinyxml2
)
# The shipped robots are read from the source tree; $HBF_RESOURCES_DIR overrides it at run time.
target_compile_definitions(hbf_robot PRIVATE HBF_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
