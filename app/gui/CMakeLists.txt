add_executable(trigrasp
  main.cpp
  Headless.h Headless.cpp
  MainWindow.h MainWindow.cpp
)
target_link_libraries(trigrasp PRIVATE trigrasp_options trigrasp_viewport trigrasp_scene Qt6::Widgets)
