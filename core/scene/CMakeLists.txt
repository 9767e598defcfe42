# core/scene: meshes (assimp), mass properties, picking and collisions (Bullet),
# the scene document (QtCore JSON). No widgets here.
add_library(trigrasp_scene STATIC
  Mesh.h Mesh.cpp Units.h Units.cpp UnitChange.h UnitChange.cpp
  MeshCleanup.h MeshCleanup.cpp AssimpScene.h AssimpScene.cpp MeshLoader.h MeshLoader.cpp
  MassProperties.h MassProperties.cpp
  Distance.h MeshTree.h MeshTree.cpp BulletMesh.h BulletMesh.cpp SmoothNormals.h SmoothNormals.cpp RayPicker.h RayPicker.cpp AutoPlacement.h AutoPlacement.cpp Decimate.h Decimate.cpp CollisionWorld.h CollisionWorld.cpp
  LinkCollision.h LinkCollision.cpp BulletConvert.h BulletBodies.h BulletBodies.cpp
  Scene.h SceneIO.h SceneIO.cpp SceneGrasp.h SceneGrasp.cpp SceneChecks.h SceneChecks.cpp
)
target_include_directories(trigrasp_scene PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_include_directories(trigrasp_scene SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_link_libraries(trigrasp_scene
  PUBLIC trigrasp_grasp trigrasp_json Qt6::Core Eigen3::Eigen
  PRIVATE trigrasp_options assimp::assimp ${BULLET_LIBRARIES})
