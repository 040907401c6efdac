target_sources(hbf_core PRIVATE
  RobotJointCount.cpp
  Scene.cpp
  SceneLoader.cpp
  ScenePose.cpp
  SceneWriter.cpp
)
