#include "eval/report/report.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace lineseg::eval {
namespace {

ReportOptions Valid() {
  ReportOptions o;
  o.out_dir = "out";
  o.python = "/usr/bin/python3";
  o.report_script = "reports/make_report.py";
  return o;
}

TEST(ReportOptions, BadValuesAreRefusedByName) {
  std::string error;
  EXPECT_TRUE(Valid().Check(&error)) << error;
  ReportOptions o = Valid();
  o.gallery = 13;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("--gallery"), std::string::npos) << error;
  o = Valid();
  o.sweep_scenes = -2;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("--sweep-scenes"), std::string::npos) << error;
  o = Valid();
  o.out_dir.clear();
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("--out"), std::string::npos) << error;
  o = Valid();
  o.growth_file = "no_such_growth.json";
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("--growth no_such_growth.json"), std::string::npos) << error;
}

// Options are checked before any frame is rendered or any folder is made.
TEST(MakeReport, RefusesBadOptionsBeforeWritingAnything) {
  ReportOptions o = Valid();
  o.out_dir = std::filesystem::path(LINESEG_BINARY_DIR) / "report_test_never_written";
  o.methods = {"watershed"};
  EXPECT_THROW(MakeReport(o, nullptr), Error);
  EXPECT_FALSE(std::filesystem::exists(o.out_dir));
}

}  // namespace
}  // namespace lineseg::eval
