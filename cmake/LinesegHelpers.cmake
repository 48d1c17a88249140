# lineseg_add_library(<name> SOURCES ... [DEPS ...])
#   A static library target `lineseg_<name>`; include paths start at the repo root.
function(lineseg_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(lineseg_${name} STATIC ${ARG_SOURCES})
  target_include_directories(lineseg_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(lineseg_${name} PUBLIC ${ARG_DEPS})
endfunction()

# lineseg_add_test(<folder> SOURCES ... [DEPS ...] [LABELS ...] [TIMEOUT s] [SUFFIX name])
#   The GoogleTest executable of one folder, `test_<folder>` (slashes as underscores, plus
#   `_<suffix>` for a second executable of the folder with another label, e.g. the York
#   accuracy tests). Its tests register as `<folder>/<Suite>.<Test>`, so
#   `ctest -R segmenter/arrangement/` runs that folder's tests and `ctest -L unit` one label.
function(lineseg_add_test folder)
  if(NOT LINESEG_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "TIMEOUT;SUFFIX" "SOURCES;DEPS;LABELS" ${ARGN})
  string(REPLACE "/" "_" target "test_${folder}")
  if(ARG_SUFFIX)
    set(target ${target}_${ARG_SUFFIX})
  endif()
  add_executable(${target} ${ARG_SOURCES})
  # Every test may use all of core/ (polygon booleans, image files), also where its library
  # links only lineseg_core_base (the segmenter's).
  target_link_libraries(${target} PRIVATE ${ARG_DEPS} lineseg_core GTest::gmock GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    LINESEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LINESEG_YORK_DIR="${LINESEG_YORK_DIR}"
    LINESEG_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  gtest_discover_tests(${target}
    TEST_PREFIX "${folder}/"
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()
