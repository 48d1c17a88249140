# The `lineseg` executable: one source file per verb, listed in main.cc's dispatch table.
add_executable(lineseg
  main.cc
  segment_command.cc
  version_command.cc)
target_include_directories(lineseg PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(lineseg PRIVATE LINESEG_VERSION="${PROJECT_VERSION}")
target_link_libraries(lineseg PRIVATE lineseg_core lineseg_segmenter_pipeline CLI11::CLI11)
set_target_properties(lineseg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(LINESEG_BUILD_TESTS)
  add_test(NAME cli/help COMMAND lineseg --help)
  add_test(NAME cli/unknown_command COMMAND lineseg frobnicate)
  set_tests_properties(cli/unknown_command PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(cli/help cli/unknown_command PROPERTIES LABELS unit)
endif()
