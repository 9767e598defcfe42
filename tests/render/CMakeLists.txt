trigrasp_add_test(tst_render
  SOURCES tst_render.cpp
  LIBS trigrasp_document trigrasp_test_support
  LABELS render baseline)
