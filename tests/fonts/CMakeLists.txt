# The test fonts (fonts.conf.in, configured by cmake/TriGraspTest.cmake): only
# the chosen ones are seen, and they cover the interface in every language.
trigrasp_add_test(tst_fonts SOURCES tst_fonts.cpp
  LIBS trigrasp_workbench trigrasp_test_support LABELS unit ENV QT_QPA_PLATFORM=offscreen)
