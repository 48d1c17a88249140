# examples/: programs as a user writes them, each run by a test.
#   consumer_eval/ a C++ project using the scenegen and eval components (find_package with
#                  COMPONENTS), scoring a rendered frame against its ground truth
#   consumer/      a C++ project built against the installed package with find_package, and
#                  README's C++ program with pkg-config, each after `cmake --install` of this
#                  build tree into a scratch prefix (examples/consumer/ConsumerTest.cmake)
#   readme_test.py README's Python snippet, run as written on a frame of reports/testdata
#   segment_photo.py  the Python module on a photograph, drawn with matplotlib
#                  (python/CMakeLists.txt adds its test)
# The tests that install this build tree need its install rules, which a sanitizer build has
# not (CMakeLists.txt): they are left out there.
# A rendered corridor frame kept in the repository (CI has no photographs).
set(_image ${PROJECT_SOURCE_DIR}/reports/testdata/frames/plain_corridor/image.png)
set(_regex_cmake "image.png: 384x288, [1-9][0-9]* lines, [1-9][0-9]* regions")
set(_regex_pkg-config "^[1-9][0-9]* regions, [1-9][0-9]* lines\n$")
if(NOT LINESEG_SANITIZE)
foreach(mode cmake pkg-config)
  add_test(NAME examples/consumer_${mode}
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DWORK=${PROJECT_BINARY_DIR}/test_tmp/consumer_${mode}
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DREADME=${PROJECT_SOURCE_DIR}/README.md
            -DCXX=${CMAKE_CXX_COMPILER} -DIMAGE=${_image} -DMODE=${mode}
            "-DEXPECT_REGEX=${_regex_${mode}}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/ConsumerTest.cmake)
  set_tests_properties(examples/consumer_${mode} PROPERTIES LABELS unit TIMEOUT 300)
endforeach()

# The components: examples/consumer_eval renders a random corridor (seed 7), segments it and
# scores it against its ground truth, with find_package(lineseg CONFIG REQUIRED COMPONENTS
# scenegen eval).
if(LINESEG_BUILD_EVAL)
  add_test(NAME examples/consumer_components
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DWORK=${PROJECT_BINARY_DIR}/test_tmp/consumer_components
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer_eval
            -DCXX=${CMAKE_CXX_COMPILER} -DIMAGE=7
            -DMODE=components
            "-DEXPECT_REGEX=^[0-9]+x[0-9]+, [1-9][0-9]* regions, [1-9][0-9]* objects, mean IoU 0\\.[0-9]+, line recall"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/ConsumerTest.cmake)
  set_tests_properties(examples/consumer_components PROPERTIES LABELS unit TIMEOUT 300)
endif()
endif()  # NOT LINESEG_SANITIZE

# The segmenter alone configures with OpenCV, Eigen and nlohmann-json: every other package
# is hidden from find_package (configure only; building it is what consumer_* test).
set(_hidden "")
foreach(pkg OpenImageIO glm CLI11 GTest benchmark Python3 pybind11 PkgConfig)
  list(APPEND _hidden -DCMAKE_DISABLE_FIND_PACKAGE_${pkg}=ON)
endforeach()
add_test(NAME examples/segmenter_only_configure
  COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR}
          -B ${PROJECT_BINARY_DIR}/test_tmp/segmenter_only -G Ninja
          -DLINESEG_BUILD_SCENEGEN=OFF -DLINESEG_BUILD_TESTS=OFF ${_hidden})
set_tests_properties(examples/segmenter_only_configure PROPERTIES LABELS unit TIMEOUT 120
  PASS_REGULAR_EXPRESSION "Build files have been written to")

# The whole install tree, moved after installing: no compiled-in paths, the CLI finds its
# data beside itself, the Python module imports (examples/InstalledTreeTest.cmake).
if(LINESEG_BUILD_EVAL AND TARGET lineseg_python AND NOT LINESEG_SANITIZE)
  add_test(NAME examples/installed_tree_relocatable
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
            -DWORK=${PROJECT_BINARY_DIR}/test_tmp/installed_tree -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DIMAGE=${_image} -DPYTHON=${Python3_EXECUTABLE}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/InstalledTreeTest.cmake)
  set_tests_properties(examples/installed_tree_relocatable PROPERTIES LABELS unit TIMEOUT 300)
endif()
