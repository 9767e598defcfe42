# Workbench tests: panels without a GL window (offscreen), the main window under xvfb.
foreach(suite panels parameters)
  trigrasp_add_test(tst_workbench_${suite}
    SOURCES tst_workbench_${suite}.cpp ../support/PanelsFixture.h
    LIBS trigrasp_panels
    LABELS unit
    ENV QT_QPA_PLATFORM=offscreen)
endforeach()
# The main window by topic, on the shared fixture (tests/support/WindowFixture.h).
foreach(topic undo files units classroom hand)
  trigrasp_add_test(tst_window_${topic}
    SOURCES tst_window_${topic}.cpp ../support/WindowFixture.h
    LIBS trigrasp_workbench
    LABELS gui)
endforeach()
target_compile_definitions(tst_window_files PRIVATE TRIGRASP_TEST_VERSION="${PROJECT_VERSION}")
trigrasp_add_test(tst_step_vs_cli
  SOURCES tst_step_vs_cli.cpp
  LIBS trigrasp_panels
  LABELS cli
  ENV QT_QPA_PLATFORM=offscreen)
add_dependencies(tst_step_vs_cli trigrasp-cli)
trigrasp_add_test(tst_auto_placement
  SOURCES tst_auto_placement.cpp
  LIBS trigrasp_panels
  LABELS unit
  ENV QT_QPA_PLATFORM=offscreen)
trigrasp_add_test(tst_window_layout
  SOURCES tst_window_layout.cpp
  LIBS trigrasp_workbench
  LABELS gui)
