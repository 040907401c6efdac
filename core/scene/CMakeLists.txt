hbf_core_library(scene SOURCES
  RobotCapabilities.cpp
  RobotJointCount.cpp
  Scene.cpp
  SceneFieldReader.cpp
  SceneLoader.cpp
  ScenePose.cpp
  SceneWriter.cpp
  PUBLIC hbf_geometry hbf_io
  PRIVATE hbf_robot hbf_util
)
