# Every test runs with the same fonts and an empty home of its own inside the
# build directory, whatever the machine has (tests/render/README.md):
#  * FONTCONFIG_FILE: tests/fonts/fonts.conf.in, which sees only the font files
#    below (Debian packages fonts-dejavu-core and fonts-wqy-microhei, installed
#    by ./dev setup), with its cache in the build directory;
#  * HOME, the XDG directories and TMPDIR: build/test-home/NAME, so that no
#    user setting leaks in and nothing is written outside the build directory
#    (a QTemporaryDir goes to TMPDIR).
set(TRIGRASP_TEST_FONTS
  /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
  /usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf
  /usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf
  /usr/share/fonts/truetype/dejavu/DejaVuSansMono-Bold.ttf
  /usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf
  /usr/share/fonts/truetype/dejavu/DejaVuSerif-Bold.ttf
  /usr/share/fonts/truetype/wqy/wqy-microhei.ttc)
set(TRIGRASP_FONTCONFIG_FILE ${CMAKE_BINARY_DIR}/fontconfig/fonts.conf)
set(TRIGRASP_FONT_CACHE_DIR ${CMAKE_BINARY_DIR}/fontconfig/cache)
set(_font_dirs "")
set(TRIGRASP_FONT_GLOBS_XML "")
foreach(f IN LISTS TRIGRASP_TEST_FONTS)
  if(NOT EXISTS ${f})
    message(WARNING "test font ${f} is missing: run ./dev setup (fonts-dejavu-core, fonts-wqy-microhei); "
                    "the render and GUI tests will fail without it")
  endif()
  get_filename_component(_dir ${f} DIRECTORY)
  list(APPEND _font_dirs ${_dir})
  string(APPEND TRIGRASP_FONT_GLOBS_XML "      <glob>${f}</glob>\n")
endforeach()
list(REMOVE_DUPLICATES _font_dirs)
set(TRIGRASP_FONT_DIRS_XML "")
foreach(d IN LISTS _font_dirs)
  string(APPEND TRIGRASP_FONT_DIRS_XML "  <dir>${d}</dir>\n")
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/tests/fonts/fonts.conf.in ${TRIGRASP_FONTCONFIG_FILE} @ONLY)
# Where tests put what they write besides their home: failed comparisons'
# actual images, temporary settings (tests/support/Baselines.h).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-output)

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
  set(_home ${CMAKE_BINARY_DIR}/test-home/${name})
  file(MAKE_DIRECTORY ${_home} ${_home}/tmp)
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600
    ENVIRONMENT "FONTCONFIG_FILE=${TRIGRASP_FONTCONFIG_FILE};HOME=${_home};XDG_CONFIG_HOME=${_home}/config;XDG_DATA_HOME=${_home}/data;XDG_CACHE_HOME=${_home}/cache;TMPDIR=${_home}/tmp;${T_ENV}")
endfunction()
