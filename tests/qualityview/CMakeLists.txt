# The window's quality tools (docs/quality.md): the Quality panel against
# trigrasp-cli quality, under xvfb.
trigrasp_add_test(tst_window_quality
  SOURCES tst_window_quality.cpp ../support/WindowFixture.h ../support/CliRun.h
  LIBS trigrasp_workbench
  LABELS gui)
add_dependencies(tst_window_quality trigrasp-cli)
trigrasp_add_test(tst_window_quality_map
  SOURCES tst_window_quality_map.cpp ../support/WindowFixture.h
  LIBS trigrasp_workbench
  LABELS gui)
trigrasp_add_test(tst_window_find_grasps
  SOURCES tst_window_find_grasps.cpp ../support/WindowFixture.h
  LIBS trigrasp_workbench
  LABELS gui)
