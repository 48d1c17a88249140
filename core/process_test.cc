#include "core/process.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace lineseg {
namespace {

TEST(Process, ReturnsTheExitCode) {
  EXPECT_EQ(RunProcess({"/bin/sh", "-c", "exit 0"}, {}), 0);
  EXPECT_EQ(RunProcess({"/bin/sh", "-c", "exit 3"}, {}), 3);
}

TEST(Process, ExtraEnvironmentReplacesAVariableOfTheSameName) {
  setenv("LINESEG_PROCESS_TEST", "outer", 1);
  EXPECT_EQ(RunProcess({"/bin/sh", "-c", "test \"$LINESEG_PROCESS_TEST\" = inner"},
                       {"LINESEG_PROCESS_TEST=inner"}),
            0);
  EXPECT_EQ(RunProcess({"/bin/sh", "-c", "test \"$LINESEG_PROCESS_TEST\" = outer"}, {}), 0);
}

TEST(Process, AProgramThatCannotStartOrDiesFromASignalThrows) {
  EXPECT_THROW(RunProcess({"/no/such/program", "x"}, {}), Error);
  EXPECT_THROW(RunProcess({"/bin/sh", "-c", "kill -9 $$"}, {}), Error);
}

}  // namespace
}  // namespace lineseg
