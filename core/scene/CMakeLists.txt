target_sources(hbf_core PRIVATE
  RobotCapabilities.cpp
  RobotJointCount.cpp
  Scene.cpp
  SceneLoader.cpp
  ScenePose.cpp
  SceneWriter.cpp
)
