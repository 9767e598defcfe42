# fuzz: libFuzzer targets (the wire decoder, the DYNAMIXEL decoder, the problem reader, the URDF and hand file readers), built only with -DTRIGRASP_FUZZ=ON and clang (see run.sh).
if(TRIGRASP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TRIGRASP_FUZZ needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # A fuzzer NAME built from SOURCE into build/fuzz, linked to the libraries that follow.
  function(trigrasp_add_fuzzer name source)
    add_executable(${name} ${source})
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    target_link_libraries(${name} PRIVATE ${ARGN} trigrasp_options)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endfunction()

  trigrasp_add_fuzzer(fuzz_hw_decoder fuzz_decoder.cpp trigrasp_hw_codec)
  trigrasp_add_fuzzer(fuzz_dxl_decoder fuzz_dxl_decoder.cpp trigrasp_dxl_codec)
  trigrasp_add_fuzzer(fuzz_problem fuzz_problem.cpp trigrasp_problem trigrasp_grasp Qt6::Core)
  trigrasp_add_fuzzer(fuzz_hand fuzz_hand.cpp trigrasp_hand_file)
  target_compile_definitions(fuzz_hand PRIVATE TRIGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  # The code under test instrumented for coverage and sanitizers too: the
  # codecs, the readers, the grasp model and the hand.
  foreach(lib trigrasp_hw_codec trigrasp_dxl_codec trigrasp_json trigrasp_grasp trigrasp_problem
              trigrasp_hand trigrasp_hand_file)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  endforeach()
endif()
