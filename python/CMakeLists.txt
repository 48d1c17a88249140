# python/: the Python module `lineseg` (pybind11; built when pybind11 is found, Debian's
# pybind11-dev). Built into build/.../python/ (PYTHONPATH for the tests), installed into
# LINESEG_PYTHON_INSTALL_DIR. API: python/README.md.
pybind11_add_module(lineseg_python lineseg_module.cc)
set_target_properties(lineseg_python PROPERTIES OUTPUT_NAME lineseg
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(lineseg_python PRIVATE lineseg_api)

# Relative to the prefix; Debian's python3 reads PREFIX/lib/python3.X/dist-packages for
# PREFIX=/usr/local (others: set PYTHONPATH to this folder).
set(LINESEG_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE STRING
    "Where the Python module is installed, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS lineseg_python LIBRARY DESTINATION ${LINESEG_PYTHON_INSTALL_DIR})

if(LINESEG_BUILD_TESTS)
  set(_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "MPLCONFIGDIR=${PROJECT_BINARY_DIR}/test_tmp/mplconfig")
  # One ctest per unittest TestCase, named like the C++ tests: python/lineseg_test.<TestCase>.
  foreach(test_case IN ITEMS SegmentTest ImageTest OptionsTest)
    add_test(NAME python/lineseg_test.${test_case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lineseg_test.py ${test_case})
    set_tests_properties(python/lineseg_test.${test_case} PROPERTIES LABELS unit TIMEOUT 120
      ENVIRONMENT "${_env}")
  endforeach()
  # The example script on a rendered corridor frame of reports/testdata: it writes the
  # picture and prints what it found (examples/segment_photo.py).
  set(_out ${PROJECT_BINARY_DIR}/test_tmp/segment_photo/plain_corridor.png)
  add_test(NAME examples/segment_photo_py
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/segment_photo.py
                   ${PROJECT_SOURCE_DIR}/reports/testdata/frames/plain_corridor/image.png ${_out})
  set_tests_properties(examples/segment_photo_py PROPERTIES LABELS unit TIMEOUT 120
    ENVIRONMENT "${_env}"
    PASS_REGULAR_EXPRESSION "384x288: [1-9][0-9]* lines, [1-9][0-9]* regions[^\n]*\nwrote [^\n]*plain_corridor.png")
endif()
if(LINESEG_BUILD_TESTS)
  add_test(NAME examples/readme_python
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/readme_test.py
                   ${PROJECT_SOURCE_DIR}/README.md
                   ${PROJECT_SOURCE_DIR}/reports/testdata/frames/plain_corridor/image.png)
  set_tests_properties(examples/readme_python PROPERTIES LABELS unit TIMEOUT 120
    ENVIRONMENT "${_env}" PASS_REGULAR_EXPRESSION "README snippet: [1-9][0-9]* regions, [1-9][0-9]* lines on a 384x288 image")
endif()
