# Every third-party dependency is found here, once, from Debian's packages (scripts/packages.txt).
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Bullet REQUIRED)                 # CMake's FindBullet: BULLET_INCLUDE_DIRS / BULLET_LIBRARIES
find_package(ompl REQUIRED)                   # omplConfig.cmake: OMPL_INCLUDE_DIRS / OMPL_LIBRARIES (no pkg-config: it forces -std=c++14)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(assimp REQUIRED)                 # assimp::assimp
find_package(urdfdom REQUIRED)                # urdfdom_INCLUDE_DIRS / urdfdom_LIBRARIES
find_package(tinyxml2 REQUIRED)               # tinyxml2::tinyxml2 (Debian ships its CMake package)

# Interface targets so that consumers link one name, with include dirs as SYSTEM (no warnings from them).
add_library(hbf_dep_bullet INTERFACE)
target_include_directories(hbf_dep_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(hbf_dep_bullet INTERFACE ${BULLET_LIBRARIES})

add_library(hbf_dep_ompl INTERFACE)
target_include_directories(hbf_dep_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(hbf_dep_ompl INTERFACE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)

add_library(hbf_dep_urdfdom INTERFACE)
target_include_directories(hbf_dep_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(hbf_dep_urdfdom INTERFACE ${urdfdom_LIBRARIES})

if(HBF_BUILD_GUI)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent Charts Test)
  find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgViewer osgGA osgDB osgUtil osgText)
  find_package(OpenGL REQUIRED)
  add_library(hbf_dep_osg INTERFACE)
  target_include_directories(hbf_dep_osg SYSTEM INTERFACE ${OPENSCENEGRAPH_INCLUDE_DIRS})
  target_link_libraries(hbf_dep_osg INTERFACE ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL)
else()
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core)
endif()

if(HBF_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(HBF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
