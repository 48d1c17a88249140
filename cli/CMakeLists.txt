# The `lineseg` executable: one source file per verb, listed in main.cc's dispatch table.
add_executable(lineseg
  main.cc
  bench_command.cc
  eval_command.cc
  segment_command.cc
  version_command.cc)
target_include_directories(lineseg PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(lineseg PRIVATE LINESEG_VERSION="${PROJECT_VERSION}")
target_link_libraries(lineseg PRIVATE lineseg_core lineseg_segmenter_pipeline lineseg_eval_lines
  lineseg_segmenter_baselines lineseg_eval_bench CLI11::CLI11)
set_target_properties(lineseg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(LINESEG_BUILD_TESTS)
  add_test(NAME cli/help COMMAND lineseg --help)
  add_test(NAME cli/unknown_command COMMAND lineseg frobnicate)
  set_tests_properties(cli/unknown_command PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(cli/help cli/unknown_command PROPERTIES LABELS unit)
endif()

if(LINESEG_BUILD_TESTS)
  # Bad input to `lineseg eval lines`: the message names what is wrong.
  add_test(NAME cli/eval_lines_missing_dataset
           COMMAND lineseg eval lines --dataset ${PROJECT_BINARY_DIR}/no-such-dataset)
  set_tests_properties(cli/eval_lines_missing_dataset PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: .*no-such-dataset: not a dataset folder")
  add_test(NAME cli/eval_lines_unknown_source
           COMMAND lineseg eval lines --dataset ${PROJECT_BINARY_DIR} --lines lsd,sobel)
  set_tests_properties(cli/eval_lines_unknown_source PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: unknown line source 'sobel' \\(valid: edlines, fld, houghp, lsd\\)")
endif()
