trigrasp_add_test(tst_app_headless SOURCES tst_app_headless.cpp LIBS Qt6::Gui trigrasp_test_support LABELS render baseline)
add_dependencies(tst_app_headless trigrasp)
# The classroom window's picture and visible texts (baselines/window-classroom.*).
trigrasp_add_test(tst_window_baseline SOURCES tst_window_baseline.cpp
  LIBS trigrasp_workbench trigrasp_test_support LABELS render baseline)
# The window and projector mode at 1024x768, 1280x720 and 1600x900, in
# English and German (baselines/{window,projector}-{en,de}-WxH.png).
trigrasp_add_test(tst_window_baselines SOURCES tst_window_baselines.cpp
  LIBS Qt6::Gui trigrasp_test_support LABELS render baseline)
add_dependencies(tst_window_baselines trigrasp)
