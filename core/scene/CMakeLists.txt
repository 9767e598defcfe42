add_library(trigrasp_scene STATIC
  Mesh.h MeshLoader.h MeshLoader.cpp
  Scene.h SceneIO.h SceneIO.cpp
)
target_include_directories(trigrasp_scene PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_include_directories(trigrasp_scene SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_link_libraries(trigrasp_scene
  PUBLIC trigrasp_grasp Qt6::Core Eigen3::Eigen
  PRIVATE trigrasp_options assimp::assimp ${BULLET_LIBRARIES})
