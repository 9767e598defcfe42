# Quality suites: the measures against an independent implementation, the
# holding measures, the robust ones, synthesis against exhaustive search.
add_library(trigrasp_quality_reference STATIC ReferenceHull.h ReferenceHull.cpp QualityTestUtil.h)
target_include_directories(trigrasp_quality_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trigrasp_quality_reference PUBLIC Eigen3::Eigen trigrasp_quality PRIVATE trigrasp_options)

trigrasp_add_test(tst_quality_measures SOURCES tst_quality_measures.cpp
  LIBS trigrasp_quality trigrasp_quality_reference LABELS unit)
trigrasp_add_test(tst_quality_holding SOURCES tst_quality_holding.cpp
  LIBS trigrasp_quality trigrasp_quality_reference LABELS unit)
trigrasp_add_test(tst_quality_synthesis SOURCES tst_quality_synthesis.cpp
  LIBS trigrasp_quality trigrasp_scene_testdata LABELS unit)
trigrasp_add_test(tst_quality_cli SOURCES tst_quality_cli.cpp
  LIBS trigrasp_quality_reference trigrasp_scene_testdata Qt6::Core LABELS cli)
add_dependencies(tst_quality_cli trigrasp-cli)
