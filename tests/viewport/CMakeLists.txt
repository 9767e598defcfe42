trigrasp_add_test(tst_viewport SOURCES tst_viewport.cpp LIBS trigrasp_document Qt6::Widgets LABELS gui)
trigrasp_add_test(tst_mesh_clusters SOURCES tst_mesh_clusters.cpp LIBS trigrasp_viewport LABELS unit)
trigrasp_add_test(tst_view_state SOURCES tst_view_state.cpp LIBS trigrasp_document LABELS unit)
trigrasp_add_test(tst_drag_detail SOURCES tst_drag_detail.cpp LIBS trigrasp_document trigrasp_viewport Qt6::Widgets LABELS gui)
