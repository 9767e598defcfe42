# core/scenequality: the grasp-quality measures of a scene's object
# (docs/quality.md), shared by trigrasp-cli quality/synthesize and the
# window's Quality panel, so that both give the same numbers. No widgets.
add_library(trigrasp_scene_quality STATIC SceneQuality.h SceneQuality.cpp)
target_include_directories(trigrasp_scene_quality PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(trigrasp_scene_quality
  PUBLIC trigrasp_scene trigrasp_quality
  PRIVATE trigrasp_options)
