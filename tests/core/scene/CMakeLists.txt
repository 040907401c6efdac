hbf_add_core_test(scene_tests
  JsonReaderTest.cpp
  SceneLoaderTest.cpp
  SceneWriterTest.cpp
  SceneFilesTest.cpp
)
