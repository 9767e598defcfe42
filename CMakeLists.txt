cmake_minimum_required(VERSION 3.25)
project(TriGrasp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_AUTOMOC ON)

option(TRIGRASP_WERROR "Treat warnings as errors" OFF)
option(TRIGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRIGRASP_BENCH "Build the Google Benchmark executable" OFF)
option(TRIGRASP_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(cmake/TriGraspOptions.cmake)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test SerialPort Charts LinguistTools)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED PATHS /usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx)
find_package(assimp REQUIRED)
find_package(Bullet REQUIRED)
find_package(Qhull 8.0 REQUIRED CONFIG)
find_package(Threads REQUIRED)

enable_testing()
include(cmake/TriGraspTest.cmake)

add_subdirectory(core)
add_subdirectory(widgets)
add_subdirectory(hw)
add_subdirectory(app)
# The Python module: not in sanitizer builds, whose instrumented module the
# uninstrumented interpreter could not load. Found here, where every folder
# sees them (the benchmarks embed the interpreter). The system interpreter,
# whatever python3 comes first on PATH: its numpy and pytest are the Debian
# packages ./dev installs.
if(NOT TRIGRASP_SANITIZE)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the trigrasp module is built for")
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 REQUIRED CONFIG)
  add_subdirectory(python)
endif()
add_subdirectory(translations)
add_subdirectory(tests)
