#include "core/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace lineseg {
namespace {

// Everything written to `f` so far.
std::string Contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string out;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) out += static_cast<char>(c);
  return out;
}

TEST(Progress, OneLineRewrittenInPlaceAndEndedOnce) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("image", 3, /*enabled=*/true, f);
    p.Step("a.png");
    p.Step("a-much-longer-name.png");
    p.Step("c.png");
    p.Finish();
    p.Step("after finish");  // nothing
  }
  const std::string text = Contents(f);
  std::fclose(f);
  EXPECT_NE(text.find("\r  image 1/3 a.png"), std::string::npos) << text;
  EXPECT_NE(text.find("\r  image 3/3 c.png"), std::string::npos) << text;
  // The shorter last line blanks out what the longer one left: padded to its width.
  const std::string longer = "  image 2/3 a-much-longer-name.png";
  const std::string last = "  image 3/3 c.png";
  EXPECT_NE(text.find("\r" + last + std::string(longer.size() - last.size(), ' ') + "\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find('\n'), text.size() - 1) << "exactly one newline, at the end";
  EXPECT_EQ(text.find("after"), std::string::npos);
}

TEST(Progress, PrintClearsTheLineAndDrawsItAgain) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  Progress p("frame", 2, true, f);
  p.Set(1, "x");
  p.Print(f, "message\n");
  p.Finish();
  const std::string text = Contents(f);
  std::fclose(f);
  const size_t message = text.find("message\n");
  ASSERT_NE(message, std::string::npos) << text;
  EXPECT_EQ(text.substr(message - 1, 1), "\r") << "the message starts a clean line";
  EXPECT_NE(text.find("  frame 1/2 x", message), std::string::npos) << "drawn again after it";
}

TEST(Progress, DisabledWritesNothing) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    Progress p("image", 5, /*enabled=*/false, f);
    p.Step("a");
    p.Set(4);
    p.Finish();
  }
  EXPECT_EQ(Contents(f), "");
  std::fclose(f);
}

}  // namespace
}  // namespace lineseg
