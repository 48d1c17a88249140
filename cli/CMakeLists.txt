# The `lineseg` executable: one source file per verb, listed in main.cc's dispatch table.
add_executable(lineseg
  main.cc
  bench_command.cc
  eval_command.cc
  render_command.cc
  golden_command.cc
  segment_command.cc
  version_command.cc)
target_include_directories(lineseg PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(lineseg PRIVATE LINESEG_VERSION="${PROJECT_VERSION}")
target_link_libraries(lineseg PRIVATE lineseg_core lineseg_segmenter_pipeline lineseg_eval_lines
  lineseg_segmenter_baselines lineseg_eval_bench lineseg_eval_suite lineseg_eval_golden
  lineseg_scenegen_views CLI11::CLI11)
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

if(LINESEG_BUILD_TESTS)
  # Baselines (issue 4): refused names are named; every method runs end to end on a photo.
  add_test(NAME cli/segment_unknown_method
           COMMAND lineseg segment x.png --out ${PROJECT_BINARY_DIR}/cli_out --method watershed)
  set_tests_properties(cli/segment_unknown_method PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: method 'watershed' is not one of felzenszwalb\\|issa\\|meanshift\\|paper")
  add_test(NAME cli/segment_issa_contradicting_lines
           COMMAND lineseg segment x.png --out ${PROJECT_BINARY_DIR}/cli_out --method issa --lines lsd)
  set_tests_properties(cli/segment_issa_contradicting_lines PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: method issa uses the ISSA lines; --lines lsd contradicts it")
  add_test(NAME cli/bench_unknown_line_source
           COMMAND lineseg bench x.png --lines lsd,sobel)
  set_tests_properties(cli/bench_unknown_line_source PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: --lines: lines 'sobel' is not one of")
  set(york_image "${LINESEG_YORK_DIR}/P1020825.jpg")
  if(EXISTS "${york_image}")
    foreach(method paper issa felzenszwalb meanshift)
      add_test(NAME cli/segment_york_${method}
               COMMAND lineseg segment ${york_image} --out ${PROJECT_BINARY_DIR}/cli_out/${method}
                       --method ${method})
      set_tests_properties(cli/segment_york_${method} PROPERTIES LABELS unit
        PASS_REGULAR_EXPRESSION "P1020825.jpg: [0-9]+ lines, [1-9][0-9]* regions")
    endforeach()
    add_test(NAME cli/bench_york_one_frame
             COMMAND lineseg bench ${york_image} --runs 1 --out ${PROJECT_BINARY_DIR}/cli_out/bench.json)
    set_tests_properties(cli/bench_york_one_frame PROPERTIES LABELS unit
      PASS_REGULAR_EXPRESSION "meanshift.*\n.*lines.*paper.*issa.*lsd.*edlines.*fld.*houghp.*canny")
  endif()
endif()
