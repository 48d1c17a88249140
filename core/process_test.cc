#include "core/process.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>

#include "core/error.h"

namespace lineseg {
namespace {

TEST(Process, FreedBlocksOfAFrameAreKeptForReuse) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan's allocator ignores mallopt";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "ASan's allocator ignores mallopt";
#endif
#endif
  KeepFreedMemoryForReuse();
  // A 4 MB block (a frame's buffer) comes from the heap, not from a fresh mapping, and
  // freeing it keeps it: mapped bytes do not grow, and the heap's free bytes do.
  const size_t mapped_before = mallinfo2().hblkhd;
  void* block = std::malloc(4 << 20);
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, 4 << 20);
  EXPECT_EQ(mallinfo2().hblkhd, mapped_before);
  std::free(block);
  EXPECT_GE(mallinfo2().fordblks, size_t{4 << 20});
  // Beyond kKeptBlockBytes blocks are mapped as before.
  void* big = std::malloc(kKeptBlockBytes + (1 << 20));
  ASSERT_NE(big, nullptr);
  EXPECT_GT(mallinfo2().hblkhd, mapped_before);
  std::free(big);
}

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
