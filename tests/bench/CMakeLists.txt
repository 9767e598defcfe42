# trigrasp-bench: one Google Benchmark executable; each area adds bench_*.cpp.
if(TRIGRASP_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB TRIGRASP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
  # The Python module's benchmarks need the module (not in sanitizer builds).
  if(NOT TARGET trigrasp_python)
    list(FILTER TRIGRASP_BENCH_SOURCES EXCLUDE REGEX "bench_python\\.cpp$")
  endif()
  add_executable(trigrasp-bench ${TRIGRASP_BENCH_SOURCES})
  set_target_properties(trigrasp-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  target_link_libraries(trigrasp-bench PRIVATE benchmark::benchmark_main trigrasp_options trigrasp_grasp trigrasp_quality trigrasp_scene
    trigrasp_hand_file trigrasp_hw trigrasp_dxl_link trigrasp_dxlsim_model trigrasp_scene_testdata)
  target_compile_definitions(trigrasp-bench PRIVATE TRIGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET trigrasp_python)
    target_link_libraries(trigrasp-bench PRIVATE pybind11::embed)
    target_compile_definitions(trigrasp-bench PRIVATE TRIGRASP_PYTHON_DIR="${CMAKE_BINARY_DIR}/python")
    add_dependencies(trigrasp-bench trigrasp_python)
  endif()
endif()
