# The workbench around the viewport, shared by trigrasp and the workbench tests.
add_library(trigrasp_workbench STATIC
  MainWindow.h MainWindow.cpp MainMenus.cpp WidgetLooks.h WidgetLooks.cpp
  Language.h Language.cpp
  UndoCommands.h UndoCommands.cpp
  EditController.h EditController.cpp
  FileController.h FileController.cpp
  MeshLoadJob.h MeshLoadJob.cpp
  RecentFiles.h RecentFiles.cpp
  Autosave.h Autosave.cpp
  AssetsDir.h AssetsDir.cpp
  HandLink.h HandLink.cpp
  QualityTools.h QualityTools.cpp
)
target_include_directories(trigrasp_workbench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(trigrasp_workbench PRIVATE TRIGRASP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
                                                     TRIGRASP_VERSION="${PROJECT_VERSION}")
target_link_libraries(trigrasp_workbench
  PUBLIC trigrasp_panels trigrasp_handpanel trigrasp_qualitywin trigrasp_document trigrasp_viewport trigrasp_scene trigrasp_translations Qt6::Widgets
  PRIVATE trigrasp_options)

add_executable(trigrasp
  main.cpp
  Headless.h Headless.cpp
  FrameBench.h FrameBench.cpp
  QualityMapBench.h QualityMapBench.cpp
)
target_link_libraries(trigrasp PRIVATE trigrasp_options trigrasp_workbench trigrasp_document trigrasp_viewport trigrasp_scene Qt6::Widgets)
