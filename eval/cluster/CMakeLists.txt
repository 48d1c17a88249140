# Resumed, sharded and multi-host evaluations (issue 15), end to end through the lineseg
# executable: the recipes of eval/README.md ("Sharded runs"), each run and its merged result
# compared with the one-machine result (compare_results.py: metrics, not timings).
if(LINESEG_BUILD_TESTS)
  foreach(test resume_after_kill gnu_parallel slurm_array two_hosts)
    add_test(NAME eval/cluster/${test}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.sh $<TARGET_FILE:lineseg>
                     ${PROJECT_BINARY_DIR}/test_tmp/cluster/${test})
    set_tests_properties(eval/cluster/${test} PROPERTIES LABELS render TIMEOUT 600
      SKIP_RETURN_CODE 77)
  endforeach()
endif()
