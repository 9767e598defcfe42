# widgets/viewport: the renderer (OpenGL 3.3 core, usable offscreen), the
# camera, the Viewport widget, the overlay's images and the shared palette.
add_library(trigrasp_viewport STATIC
  Camera.h Camera.cpp
  Primitives.h Primitives.cpp
  MeshClusters.h MeshClusters.cpp
  ViewState.h Palette.h
  Renderer.h Renderer.cpp HandView.h HandRenderer.cpp RendererSetup.cpp RendererMarks.cpp RendererQuality.cpp
  FingerStyle.h FingerStyle.cpp
  OffscreenView.h OffscreenView.cpp
  OverlayPainter.h OverlayPainter.cpp
  Viewport.h Viewport.cpp
)
target_include_directories(trigrasp_viewport PUBLIC ${PROJECT_SOURCE_DIR}/widgets)
target_link_libraries(trigrasp_viewport
  PUBLIC trigrasp_scene Qt6::Gui Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets
  PRIVATE trigrasp_options)
