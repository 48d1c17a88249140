# The `lineseg` executable: one source file per verb, listed in main.cc's dispatch table.
add_executable(lineseg
  main.cc
  methods_command.cc
  bench_command.cc
  data_dir.cc
  eval_command.cc
  flags.cc
  image_inputs.cc
  option_grammar.cc
  render_command.cc
  report_command.cc
  golden_command.cc
  segment_command.cc
  version_command.cc)
target_include_directories(lineseg PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(lineseg PRIVATE LINESEG_VERSION="${PROJECT_VERSION}"
  # lineseg report: the interpreter the presets pin (/usr/bin/python3, with matplotlib).
  LINESEG_PYTHON="${Python3_EXECUTABLE}")
target_link_libraries(lineseg PRIVATE lineseg_core lineseg_segmenter_pipeline lineseg_eval_line_eval
  lineseg_eval_vp_eval
  lineseg_baselines_registry lineseg_eval_speed lineseg_eval_suite lineseg_eval_golden lineseg_eval_report
  lineseg_scenegen_views lineseg_scenegen_render CLI11::CLI11 Threads::Threads)
set_target_properties(lineseg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The CLI's data (cli/data_dir.h), no source path compiled in: in the build tree
# share/lineseg/{scenes,golden,reports} link to the source tree; installed, they are copies
# in PREFIX/share/lineseg beside PREFIX/bin/lineseg.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/lineseg)
foreach(dir scenes golden reports)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${PROJECT_BINARY_DIR}/share/lineseg/${dir} SYMBOLIC)
endforeach()
install(TARGETS lineseg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/golden
        DESTINATION ${CMAKE_INSTALL_DATADIR}/lineseg)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/reports DESTINATION ${CMAKE_INSTALL_DATADIR}/lineseg
        PATTERN testdata EXCLUDE PATTERN "*_test.py" EXCLUDE PATTERN CMakeLists.txt EXCLUDE)

if(LINESEG_BUILD_TESTS)
  add_test(NAME cli/help COMMAND lineseg --help)
  # Every option is listed from the tables that check them.
  add_test(NAME cli/segment_list_params COMMAND lineseg segment --list-params)
  set_tests_properties(cli/segment_list_params PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "preprocess.smoothing_sigma_px +number +0.7 +\\[0, 10\\] px.*merge.max_colour_distance.*issa.min_votes.*houghp.max_gap_px")
  # The registry is listed: every method and line source, with its kind.
  add_test(NAME cli/methods COMMAND lineseg methods)
  set_tests_properties(cli/methods PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "paper +lines +paper .*\n.*issa +lines +issa .*\n.*felzenszwalb +pixels .*lines:lsd +lines +lsd .*line sources.*houghp")
  add_test(NAME cli/unknown_command COMMAND lineseg frobnicate)
  set_tests_properties(cli/unknown_command PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(cli/help cli/unknown_command PROPERTIES LABELS unit)
  # lineseg --version and lineseg help [command] (issue 14).
  add_test(NAME cli/version_flag COMMAND lineseg --version)
  set_tests_properties(cli/version_flag PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "^lineseg ${PROJECT_VERSION}\nOpenCV 4")
  add_test(NAME cli/help_list COMMAND lineseg help)
  set_tests_properties(cli/help_list PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "usage: lineseg <command>.*\n  help .*\n  version .*\n  render .*\n  segment ")
  add_test(NAME cli/help_segment COMMAND lineseg help segment)
  set_tests_properties(cli/help_segment PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "lineseg segment.*--list-params.*--set")
  add_test(NAME cli/help_unknown_command
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:lineseg>;help;frobnicate"
                   -DEXPECT_RC=2 "-DEXPECT_REGEX=lineseg help: unknown command 'frobnicate'"
                   -P ${PROJECT_SOURCE_DIR}/cmake/ExpectFailure.cmake)
  set_tests_properties(cli/help_unknown_command PROPERTIES LABELS unit)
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
    PASS_REGULAR_EXPRESSION "error: unknown line source 'sobel' \\(valid: edlines, fld, houghp, issa, lsd, paper\\)")
endif()

if(LINESEG_BUILD_TESTS)
  # Baselines (issue 4): refused names are named; every method runs end to end on a photo.
  add_test(NAME cli/segment_unknown_method
           COMMAND lineseg segment x.png --out ${PROJECT_BINARY_DIR}/cli_out --method watershed)
  set_tests_properties(cli/segment_unknown_method PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: unknown method 'watershed' \\(valid: lineseg, paper, issa, felzenszwalb, meanshift, lines:")
  add_test(NAME cli/segment_issa_contradicting_lines
           COMMAND lineseg segment x.png --out ${PROJECT_BINARY_DIR}/cli_out --method issa --lines lsd)
  set_tests_properties(cli/segment_issa_contradicting_lines PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: method issa uses the issa lines; --lines lsd contradicts it")
  add_test(NAME cli/bench_unknown_line_source
           COMMAND lineseg bench x.png --lines lsd,sobel)
  set_tests_properties(cli/bench_unknown_line_source PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: --lines: lines 'sobel' is not one of")
  # A folder of frame folders (NAME/image.png, as lineseg render writes them) is a frame set;
  # a folder with neither images nor frame folders is refused by name.
  add_test(NAME cli/bench_render_frames
           COMMAND lineseg render ${PROJECT_SOURCE_DIR}/scenes/plain.json
                   ${PROJECT_SOURCE_DIR}/scenes/dim.json --out ${PROJECT_BINARY_DIR}/cli_out/bench_frames --quiet)
  set_tests_properties(cli/bench_render_frames PROPERTIES LABELS "unit;render"
    FIXTURES_SETUP bench_frames)
  add_test(NAME cli/bench_frame_folders
           COMMAND lineseg bench ${PROJECT_BINARY_DIR}/cli_out/bench_frames --runs 1
                   --methods paper,issa --lines paper)
  set_tests_properties(cli/bench_frame_folders PROPERTIES LABELS "unit;render"
    FIXTURES_REQUIRED bench_frames
    PASS_REGULAR_EXPRESSION "2 frames from [^\n]*bench_frames[^\n]*\n2 frames at 384x288, 1 runs each")
  add_test(NAME cli/bench_empty_folder COMMAND lineseg bench ${PROJECT_SOURCE_DIR}/cmake)
  set_tests_properties(cli/bench_empty_folder PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: .*cmake: folder holds no images and no frame folders")
  set(york_image "${LINESEG_YORK_DIR}/P1020825.jpg")
  if(EXISTS "${york_image}")
    foreach(method lineseg paper issa felzenszwalb meanshift)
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
  # Batch load (issue 16): 120 mixed good, corrupt, empty, huge and odd-format images through
  # segment and eval lines (ci/batch_load.py; the measured one-off ran 10 000).
  add_test(NAME cli/batch_load
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/ci/batch_load.py $<TARGET_FILE:lineseg>
                   ${PROJECT_BINARY_DIR}/cli_out/batch_load --count 120)
  set_tests_properties(cli/batch_load PROPERTIES LABELS unit TIMEOUT 600)
endif()

# `lineseg segment` end to end (runs the executable built above).
lineseg_add_test(cli SOURCES segment_command_test.cc robustness_test.cc segment_inputs_test.cc
  DEPS lineseg_segmenter_pipeline lineseg_scenegen_groundtruth)
if(LINESEG_BUILD_TESTS)
  add_dependencies(test_cli lineseg)
endif()

if(LINESEG_BUILD_TESTS)
  # lineseg report (issue 6): the quick report end to end, then its outputs checked against
  # eval/RESULTS_SCHEMA.md and reports/README.md by cli/report_test.py. The fixture renders
  # and evaluates 48 frames x 5 methods (a few minutes on 2 loaded cores).
  set(report_dir ${PROJECT_BINARY_DIR}/test_tmp/report)
  # With the York photographs here, the real-photograph section too (two photographs).
  set(_report_york "")
  if(EXISTS "${LINESEG_YORK_DIR}/P1020825.jpg")
    set(_report_york --york ${LINESEG_YORK_DIR} --york-gallery 2)
  endif()
  add_test(NAME cli/report_quick_run
           COMMAND ${CMAKE_COMMAND} -E env CI=1 MPLCONFIGDIR=${PROJECT_BINARY_DIR}/test_tmp/mplconfig
                   $<TARGET_FILE:lineseg> report --quick --keep-frames --out ${report_dir}
                   ${_report_york})
  set_tests_properties(cli/report_quick_run PROPERTIES LABELS render TIMEOUT 900
    FIXTURES_SETUP report_quick PASS_REGULAR_EXPRESSION "test_tmp/report/index.html")
  add_test(NAME cli/report_quick_outputs
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py
                   ${report_dir} ${PROJECT_SOURCE_DIR}/scenes)
  set_tests_properties(cli/report_quick_outputs PROPERTIES LABELS render TIMEOUT 120
    FIXTURES_REQUIRED report_quick)
  # Bad input: refused with exit code 1 before anything is rendered, naming the value.
  add_test(NAME cli/report_unknown_method
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:lineseg>;report;--quick;--out;${PROJECT_BINARY_DIR}/test_tmp/report_bad;--methods;paper,nosuch"
                   -DEXPECT_RC=1 "-DEXPECT_REGEX=lineseg report: error: --methods: unknown method 'nosuch' \\(valid: "
                   -P ${PROJECT_SOURCE_DIR}/cmake/ExpectFailure.cmake)
  add_test(NAME cli/report_bad_gallery
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:lineseg>;report;--quick;--out;${PROJECT_BINARY_DIR}/test_tmp/report_bad;--gallery;13"
                   -DEXPECT_RC=1 "-DEXPECT_REGEX=error: --gallery must be in 0..12, got 13"
                   -P ${PROJECT_SOURCE_DIR}/cmake/ExpectFailure.cmake)
  set_tests_properties(cli/report_unknown_method cli/report_bad_gallery PROPERTIES LABELS unit)
endif()
