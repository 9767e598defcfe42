# What the render and window tests share: image and text baselines
# (./dev baselines), and the visible texts of a widget tree.
add_library(trigrasp_test_support STATIC
  Baselines.h Baselines.cpp
  ImageCompare.h ImageCompare.cpp
  WidgetTexts.h WidgetTexts.cpp
  ChildEnvironment.h CliRun.h SendMouse.h LanguageRows.h ShowAt.h)
target_link_libraries(trigrasp_test_support PUBLIC Qt6::Widgets PRIVATE trigrasp_options)
target_compile_definitions(trigrasp_test_support PRIVATE
  TRIGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRIGRASP_BINARY_DIR="${CMAKE_BINARY_DIR}")
