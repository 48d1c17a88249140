cmake_minimum_required(VERSION 3.25)
project(lineseg VERSION 0.1.0 LANGUAGES CXX C)

# ccache as the compiler launcher when it is installed (ci/install-deps installs it): a
# rebuild after a branch switch or in a second worktree then costs seconds, not minutes.
find_program(LINESEG_CCACHE ccache)
if(LINESEG_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${LINESEG_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER "${LINESEG_CCACHE}")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# What to build. The segmenter library (core + segmenter/) needs OpenCV, Eigen and the
# header-only nlohmann-json alone: with -DLINESEG_BUILD_SCENEGEN=OFF -DLINESEG_BUILD_TESTS=OFF
# nothing else is looked for. Everything above it needs the renderer (scenegen/).
include(CMakeDependentOption)
option(LINESEG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LINESEG_BUILD_SCENEGEN "Build the OSMesa corridor renderer (needs OSMesa, GLM, OpenImageIO)" ON)
cmake_dependent_option(LINESEG_BUILD_EVAL
  "Build baselines/, eval/ and the lineseg CLI (needs the renderer, CLI11, Clipper)" ON
  "LINESEG_BUILD_SCENEGEN" OFF)
cmake_dependent_option(LINESEG_BUILD_REPORTS "Build and test reports/ (needs Python 3 with matplotlib)"
  ON "LINESEG_BUILD_EVAL" OFF)
option(LINESEG_BUILD_TESTS "Build the GoogleTest suites" ON)
cmake_dependent_option(LINESEG_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON
  "LINESEG_BUILD_EVAL" OFF)
option(LINESEG_BUILD_PYTHON "Build the Python module (import lineseg) when pybind11 is found" ON)
option(LINESEG_FUZZ "Build the libFuzzer targets of fuzz/ (clang only)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# No checkout or build path in the binaries (__FILE__ in assertions, debug info): an
# installed tree is relocatable wherever the source was cloned (examples/InstalledTreeTest).
add_compile_options("-ffile-prefix-map=${PROJECT_SOURCE_DIR}/=" "-ffile-prefix-map=${PROJECT_BINARY_DIR}/=")
if(LINESEG_SANITIZE)
  # -fno-sanitize-recover: the first undefined behaviour aborts, so that a test fails on it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  # One suppressions file (ci/sanitizers.supp, each entry with its library and reason),
  # compiled into every executable: ctest, the CLI and the fuzzers all apply it.
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/ci/sanitizers.supp" LINESEG_SANITIZER_SUPPRESSIONS)
  configure_file(cmake/SanitizerDefaults.cc.in sanitizer_defaults.cc @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ci/sanitizers.supp)
  add_library(lineseg_sanitizer_defaults OBJECT ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_defaults.cc)
  link_libraries(lineseg_sanitizer_defaults)
endif()
if(LINESEG_FUZZ)
  # Coverage instrumentation of every library, so that libFuzzer sees into the code it tests
  # (the fuzz targets alone link libFuzzer; the sanitizer runtime serves the others).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# --- Dependencies: Debian packages only, found the standard way (ci/install-deps). ---
# The segmenter's: OpenCV (core, imgproc), Eigen, nlohmann-json (header-only).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# Image files (core/image_io) and polygon booleans (core/polygon_ops): the harness and the
# tests need them, the segmenter does not.
set(LINESEG_BUILD_HARNESS_CORE OFF)
if(LINESEG_BUILD_SCENEGEN OR LINESEG_BUILD_TESTS)
  set(LINESEG_BUILD_HARNESS_CORE ON)
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ximgproc)
  find_package(OpenImageIO CONFIG REQUIRED)
  find_path(POLYCLIPPING_INCLUDE_DIR polyclipping/clipper.hpp REQUIRED)
  find_library(POLYCLIPPING_LIBRARY polyclipping REQUIRED)
  add_library(polyclipping::polyclipping UNKNOWN IMPORTED)
  set_target_properties(polyclipping::polyclipping PROPERTIES
    IMPORTED_LOCATION "${POLYCLIPPING_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${POLYCLIPPING_INCLUDE_DIR}")
endif()
if(LINESEG_BUILD_SCENEGEN)
  find_package(glm CONFIG REQUIRED)
  find_package(PkgConfig REQUIRED)
  # OSMesa alone: libGL must never be linked into the renderer (with libGL first, OSMesa
  # context creation yields no GL version and shader compilation fails).
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()
if(LINESEG_BUILD_EVAL)
  find_package(CLI11 CONFIG REQUIRED)
endif()
if(LINESEG_BUILD_EVAL OR LINESEG_BUILD_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()
if(LINESEG_BUILD_PYTHON)
  # The module is built for Python3_EXECUTABLE (/usr/bin/python3 in the presets); pybind11
  # uses the Python3 found here (with its Development.Module component).
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_Development.Module_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(NOT pybind11_FOUND)
    message(STATUS "pybind11 or the Python headers not found (Debian: pybind11-dev, "
                   "python3-dev): the Python module is not built")
  endif()
endif()

if(LINESEG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(LINESEG_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

include(GNUInstallDirs)
include(cmake/LinesegHelpers.cmake)

# Data paths handed to tests and tools (never relative to the working directory).
set(LINESEG_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
get_filename_component(LINESEG_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" ABSOLUTE)
set(LINESEG_YORK_DIR "${LINESEG_SHARED_DIR}/data/yorkurban-train" CACHE PATH
    "York Urban training split (NAME.jpg + NAME.lines); tests that need it skip when absent")

# Bottom to top; see ARCHITECTURE.md. Nothing includes upward.
add_subdirectory(core)
if(LINESEG_BUILD_SCENEGEN)
  add_subdirectory(scenegen)
endif()
add_subdirectory(segmenter)
add_subdirectory(lineseg api)  # binary dir api/: build/release/lineseg is the CLI
if(LINESEG_BUILD_EVAL)
  add_subdirectory(baselines)
  add_subdirectory(eval)
  add_subdirectory(cli)
endif()
if(LINESEG_BUILD_REPORTS)
  add_subdirectory(reports)
endif()
if(LINESEG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
# Not in a sanitizer build: an instrumented module cannot be loaded by the uninstrumented
# Python interpreter (the ASan runtime must come first), and its libraries are built without
# -fPIC there (the install rules, which set it, are left out below).
if(LINESEG_BUILD_PYTHON AND pybind11_FOUND AND NOT LINESEG_SANITIZE)
  add_subdirectory(python)
endif()
if(LINESEG_FUZZ)
  add_subdirectory(fuzz)
endif()

# install(): the segmenter library, its public headers, CMake package and pkg-config file.
# Not in a sanitizer build (the asan and fuzz presets): it is for tests only, and every one
# of its targets links the sanitizer runtime and the suppressions object
# (lineseg_sanitizer_defaults), which no installed package may require (CMake refuses to
# export a target that links it).
if(NOT LINESEG_SANITIZE)
  include(cmake/LinesegInstall.cmake)
endif()
if(LINESEG_BUILD_TESTS)
  add_subdirectory(examples)
endif()
