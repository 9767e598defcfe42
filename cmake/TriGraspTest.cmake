# trigrasp_add_test(NAME SOURCES a.cpp b.cpp LIBS lib... LABELS unit|render|cli|hw [ENV K=V ...])
# One QtTest executable registered with CTest under the given labels.
function(trigrasp_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;ENV" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(${name} PRIVATE Qt6::Test trigrasp_options ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    TRIGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TRIGRASP_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600)
  if(T_ENV)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${T_ENV}")
  endif()
endfunction()
