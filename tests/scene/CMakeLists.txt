# Scene suites: meshes, mass properties, picking, collisions, scene files.
add_library(trigrasp_scene_testdata STATIC TestMeshes.h TestMeshes.cpp)
target_include_directories(trigrasp_scene_testdata PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trigrasp_scene_testdata PUBLIC Eigen3::Eigen PRIVATE trigrasp_options)

foreach(suite mass_properties mesh_import bad_files picking smooth_normals decimate collision link_collision scene_io scene_json scene_checks scene_legacy)
  trigrasp_add_test(tst_scene_${suite} SOURCES tst_${suite}.cpp
    LIBS trigrasp_scene trigrasp_scene_testdata trigrasp_grasp LABELS unit)
endforeach()
trigrasp_add_test(tst_scene_cli SOURCES tst_scene_cli.cpp LIBS trigrasp_scene_testdata Qt6::Core LABELS cli)
add_dependencies(tst_scene_cli trigrasp-cli)
