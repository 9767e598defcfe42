# The panels library lives in widgets/panels; widgets/CMakeLists.txt adds it
# with add_subdirectory(panels). Until it does, pull it in from here.
if(NOT TARGET trigrasp_panels)
  add_subdirectory(${PROJECT_SOURCE_DIR}/widgets/panels ${CMAKE_BINARY_DIR}/widgets/panels)
endif()

add_executable(trigrasp
  main.cpp
  Headless.h Headless.cpp
  MainWindow.h MainWindow.cpp
)
target_link_libraries(trigrasp PRIVATE trigrasp_options trigrasp_viewport trigrasp_scene Qt6::Widgets)
