# widgets/document: the open grasp (GraspDocument), the view state and the
# overlay's text built from it, the view's wiring (ViewportBinding, EditSink)
# and the one way from the core's Text to a QString (CoreText.h).
add_library(trigrasp_document STATIC
  CoreText.h
  ViewStateBuilder.h ViewStateBuilder.cpp
  OverlayText.h OverlayText.cpp
  GraspDocument.h GraspDocument.cpp GraspDocumentHand.cpp
  HandTrack.h HandTrack.cpp
  EditSink.h ViewportBinding.h ViewportBinding.cpp
)
target_include_directories(trigrasp_document PUBLIC ${PROJECT_SOURCE_DIR}/widgets)
target_link_libraries(trigrasp_document
  PUBLIC trigrasp_viewport trigrasp_scene trigrasp_hand_file trigrasp_grasp Qt6::Widgets
  PRIVATE trigrasp_options)
