# i18n: the .ts files are complete and current, the window speaks German and
# Chinese, and scene files do not depend on the GUI locale.
get_property(_i18n_includes GLOBAL PROPERTY TRIGRASP_I18N_INCLUDES)
list(JOIN _i18n_includes "|" _i18n_includes_joined)
get_property(_lupdate_options GLOBAL PROPERTY TRIGRASP_LUPDATE_OPTIONS)
list(JOIN _lupdate_options "|" _lupdate_options_joined)
trigrasp_add_test(tst_i18n_ts
  SOURCES tst_i18n_ts.cpp
  LIBS Qt6::Core
  LABELS unit)
target_compile_definitions(tst_i18n_ts PRIVATE
  TRIGRASP_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
  TRIGRASP_I18N_INCLUDES="${_i18n_includes_joined}"
  TRIGRASP_LUPDATE_OPTIONS="${_lupdate_options_joined}")
trigrasp_add_test(tst_i18n_scene_locale
  SOURCES tst_i18n_scene_locale.cpp
  LIBS trigrasp_scene Qt6::Core
  LABELS unit)
trigrasp_add_test(tst_i18n_window
  SOURCES tst_i18n_window.cpp
  LIBS trigrasp_workbench
  LABELS gui)
