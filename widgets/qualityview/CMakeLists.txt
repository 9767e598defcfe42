# widgets/qualityview: the window's grasp-quality tools (docs/quality.md): the
# Quality panel, its worker thread, the quality map and Find Grasps.
add_library(trigrasp_qualitywin STATIC
  LatestRunner.h LatestRunner.cpp
  MeasureText.h MeasureText.cpp
  DocumentQuality.h DocumentQuality.cpp
  QualityPanel.h QualityPanel.cpp
  QualityMap.h QualityMap.cpp QualityMapController.h QualityMapController.cpp
  QualityMapBar.h QualityMapBar.cpp
  FindGraspsDialog.h FindGraspsDialog.cpp
)
target_include_directories(trigrasp_qualitywin PUBLIC ${PROJECT_SOURCE_DIR}/widgets)
target_link_libraries(trigrasp_qualitywin
  PUBLIC trigrasp_document trigrasp_panels trigrasp_scene_quality Qt6::Widgets
  PRIVATE trigrasp_options)
