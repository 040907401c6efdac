target_sources(hbf_core PRIVATE
  RobotJointCount.cpp
  Scene.cpp
  SceneError.cpp
  SceneLoader.cpp
  ScenePose.cpp
  SceneWriter.cpp
  Suggest.cpp
)
