# hbf_widgets: the workbench's Qt models, views and the OpenSceneGraph 3D view. Uses core, Qt and OSG.
set(CMAKE_AUTOMOC ON)

add_library(hbf_widgets STATIC
  ApproximatePlanModel.cpp
  ApproximatePlanModel.h
  Autosave.cpp
  Autosave.h
  BackwardSearchModel.cpp
  BackwardSearchModel.h
  BackwardSearchPanel.cpp
  BackwardSearchPanel.h
  BenchmarkCharts.cpp
  BenchmarkCharts.h
  BenchmarkPanel.cpp
  BenchmarkPanel.h
  BenchmarkWorker.cpp
  BenchmarkWorker.h
  EmptyState.cpp
  EmptyState.h
  EntityId.h
  ForwardSearchModel.cpp
  ForwardSearchModel.h
  GhostController.cpp
  GhostController.h
  GhostLayer.cpp
  GhostLayer.h
  GoalsPanel.cpp
  GoalsPanel.h
  LogPanel.cpp
  LogPanel.h
  MainWindow.cpp
  MainWindow.h
  MainWindowActions.cpp
  MainWindowDocks.cpp
  MainWindowFiles.cpp
  MainWindowCheck.cpp
  MainWindowRun.cpp
  PlanAnimation.cpp
  PlanAnimation.h
  ParamEditor.cpp
  ParamEditor.h
  PlanPanel.cpp
  PlanPanel.h
  PlannerPanel.cpp
  PlannerPanel.h
  PlannerRunner.cpp
  PlannerRunner.h
  PropertiesPanel.cpp
  PropertiesPanel.h
  RecentFiles.cpp
  RecentFiles.h
  RobotNode.cpp
  RobotNode.h
  SceneDocument.cpp
  SceneDocument.h
  SceneEditCommand.cpp
  SceneEditCommand.h
  SceneGraph.cpp
  SceneGraph.h
  SceneRenderer.cpp
  SceneRenderer.h
  SceneTreeModel.cpp
  SceneTreeModel.h
  SceneView.cpp
  SceneView.h
  SearchHistory.cpp
  SearchHistory.h
  Settings.cpp
  Settings.h
  SurfaceFormat.cpp
  SurfaceFormat.h
)
add_library(hbf::widgets ALIAS hbf_widgets)
target_include_directories(hbf_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hbf_widgets
  PUBLIC hbf_core Qt6::Widgets Qt6::OpenGLWidgets Qt6::Concurrent Qt6::Charts hbf_dep_osg)
hbf_set_warnings(hbf_widgets)
# The Help menu's user guide (resources/help), compiled in as qrc:/help/.
qt_add_resources(hbf_widgets "hbf_help" PREFIX "/help" BASE ${PROJECT_SOURCE_DIR}/resources/help
                 FILES ${PROJECT_SOURCE_DIR}/resources/help/guide.html)
