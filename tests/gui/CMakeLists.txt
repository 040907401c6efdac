set(CMAKE_AUTOMOC ON)
hbf_add_gui_test(gui_main_window MainWindowTest.cpp)
hbf_add_gui_test(gui_scene_view SceneViewTest.cpp)
hbf_add_gui_test(gui_scene_document SceneDocumentTest.cpp)
