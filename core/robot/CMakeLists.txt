target_sources(hbf_core PRIVATE
  InverseKinematics.cpp
  RobotModel.cpp
  UrdfReader.cpp
)
target_link_libraries(hbf_core PRIVATE hbf_dep_urdfdom tinyxml2::tinyxml2)
# The shipped robots are read from the source tree; $HBF_RESOURCES_DIR overrides it at run time.
target_compile_definitions(hbf_core PRIVATE HBF_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
