# cmake -DCOMMAND="a;b;c" -DEXPECT_RC=1 -DEXPECT_REGEX="..." -P ExpectFailure.cmake
# Runs COMMAND and passes only when it exits with EXPECT_RC AND its output matches every
# regex of EXPECT_REGEX (a list): unlike WILL_FAIL, a crash or a different error fails.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "expected exit status ${EXPECT_RC}, got ${rc}")
endif()
foreach(re IN LISTS EXPECT_REGEX)
  if(NOT "${out}${err}" MATCHES "${re}")
    message(FATAL_ERROR "output does not match '${re}'")
  endif()
endforeach()
