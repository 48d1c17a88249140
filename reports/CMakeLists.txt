# reports: Python plotting scripts (see reports/README.md). Nothing to build; the tests run
# make_report.py on the synthetic fixtures of reports/testdata/ with the interpreter the
# presets pin (Python3_EXECUTABLE=/usr/bin/python3: Debian's matplotlib, numpy, jinja2).
if(NOT LINESEG_BUILD_TESTS)
  return()
endif()

# One ctest per unittest TestCase of make_report_test.py, named like the C++ tests:
# reports/make_report_test.<TestCase>.
foreach(test_case IN ITEMS ReportOutputTest BadInputTest SummaryKnownAnswerTest
                           MinimalInputTest ReaderAndNamesTest)
  add_test(NAME reports/make_report_test.${test_case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_report_test.py
                   ${test_case})
  set_tests_properties(reports/make_report_test.${test_case} PROPERTIES
    LABELS unit
    TIMEOUT 180
    # matplotlib's font cache, kept between runs in the build tree.
    ENVIRONMENT "MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/mplconfig")
endforeach()
