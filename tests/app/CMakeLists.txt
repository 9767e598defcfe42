trigrasp_add_test(tst_app_headless SOURCES tst_app_headless.cpp LIBS Qt6::Gui trigrasp_test_support LABELS render baseline)
add_dependencies(tst_app_headless trigrasp)
# The classroom window's picture and visible texts (baselines/window-classroom.*).
trigrasp_add_test(tst_window_baseline SOURCES tst_window_baseline.cpp
  LIBS trigrasp_workbench trigrasp_test_support LABELS render baseline)
