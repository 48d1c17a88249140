# Golden regressions: golden/<suite>/<method>.json and the accuracy gate.
lineseg_add_library(eval_golden SOURCES golden.cc DEPS lineseg_eval_suite lineseg_core)

lineseg_add_test(eval/golden SOURCES golden_test.cc DEPS lineseg_eval_golden)

if(LINESEG_BUILD_TESTS)
  # Accuracy gate: per suite one fixture renders the frames into the build tree once; the
  # check of each method reuses them (eval/suite/frames.h reuse rule). Data paths come from
  # CMake, never from the working directory.
  set(_golden_dir ${PROJECT_SOURCE_DIR}/golden)
  foreach(suite default seeds)
    set(_frames ${PROJECT_BINARY_DIR}/accuracy/frames-${suite})
    add_test(NAME eval/accuracy/${suite}.render
      COMMAND lineseg golden render --suite ${suite} --frames ${_frames}
              --source-dir ${PROJECT_SOURCE_DIR})
    set_tests_properties(eval/accuracy/${suite}.render PROPERTIES
      FIXTURES_SETUP accuracy_frames_${suite} LABELS "accuracy;render")
    foreach(method lineseg paper issa)
      add_test(NAME eval/accuracy/${suite}.${method}
        COMMAND lineseg golden check --suite ${suite} --methods ${method} --frames ${_frames}
                --golden-dir ${_golden_dir} --source-dir ${PROJECT_SOURCE_DIR})
      set_tests_properties(eval/accuracy/${suite}.${method} PROPERTIES
        FIXTURES_REQUIRED accuracy_frames_${suite} LABELS accuracy TIMEOUT 120)
    endforeach()
  endforeach()

  # The gate can fail: with a Canny threshold no corridor edge reaches, the paper's method
  # finds almost no line, so its regions collapse and the check must fail with the table.
  add_test(NAME eval/accuracy/gate_fails_on_degraded_params
    COMMAND ${CMAKE_COMMAND}
      "-DCOMMAND=$<TARGET_FILE:lineseg>;golden;check;--suite;default;--methods;paper;--frames;${PROJECT_BINARY_DIR}/accuracy/frames-default;--golden-dir;${_golden_dir};--source-dir;${PROJECT_SOURCE_DIR};--set;paper:edges.high_threshold=900;--set;paper:edges.low_threshold=400"
      -DEXPECT_RC=1
      "-DEXPECT_REGEX=FAILED, [0-9]+ metric\\(s\\) fell below golden;\\(suite mean\\) +all.mean_iou"
      -P ${PROJECT_SOURCE_DIR}/cmake/ExpectFailure.cmake)
  set_tests_properties(eval/accuracy/gate_fails_on_degraded_params PROPERTIES
    FIXTURES_REQUIRED accuracy_frames_default LABELS accuracy TIMEOUT 120)
  # ...and so does the gate of the improved method, whose merge cannot recover lines that
  # were never found.
  add_test(NAME eval/accuracy/gate_fails_on_degraded_params.lineseg
    COMMAND ${CMAKE_COMMAND}
      "-DCOMMAND=$<TARGET_FILE:lineseg>;golden;check;--suite;default;--methods;lineseg;--frames;${PROJECT_BINARY_DIR}/accuracy/frames-default;--golden-dir;${_golden_dir};--source-dir;${PROJECT_SOURCE_DIR};--set;lineseg:edges.high_threshold=900;--set;lineseg:edges.low_threshold=400"
      -DEXPECT_RC=1
      "-DEXPECT_REGEX=FAILED, [0-9]+ metric\\(s\\) fell below golden;\\(suite mean\\) +all.mean_iou"
      -P ${PROJECT_SOURCE_DIR}/cmake/ExpectFailure.cmake)
  set_tests_properties(eval/accuracy/gate_fails_on_degraded_params.lineseg PROPERTIES
    FIXTURES_REQUIRED accuracy_frames_default LABELS accuracy TIMEOUT 120)

  # Bad input: a clear message naming the file; nothing is written.
  set(_td ${CMAKE_CURRENT_SOURCE_DIR}/testdata)
  add_test(NAME eval/golden/bad_input.missing_gt
    COMMAND lineseg eval frame --gt ${PROJECT_BINARY_DIR}/no-such/gt.json --segmentation ${_td}/corrupt.json)
  set_tests_properties(eval/golden/bad_input.missing_gt PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: .*no-such/gt.json")
  add_test(NAME eval/golden/bad_input.corrupt_gt
    COMMAND lineseg eval frame --gt ${_td}/corrupt.json --segmentation ${_td}/corrupt.json)
  set_tests_properties(eval/golden/bad_input.corrupt_gt PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: .*testdata/corrupt.json")
  add_test(NAME eval/golden/bad_input.other_schema
    COMMAND lineseg golden check --suite default --methods paper --golden-dir ${_td}/other_schema
            --source-dir ${PROJECT_SOURCE_DIR} --frames ${PROJECT_BINARY_DIR}/accuracy/unused)
  set_tests_properties(eval/golden/bad_input.other_schema PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: .*other_schema/default/paper.json.*lineseg.golden/0.*lineseg.golden/2|error: .*other_schema/default/paper.json.*lineseg.golden/2.*lineseg.golden/0")
endif()

if(LINESEG_BUILD_TESTS)
  add_test(NAME eval/golden/bad_input.corrupt_segmentation
    COMMAND lineseg eval frame --gt ${_td}/small_gt.json --segmentation ${_td}/corrupt.json)
  set_tests_properties(eval/golden/bad_input.corrupt_segmentation PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "error: .*testdata/corrupt.json")
endif()
