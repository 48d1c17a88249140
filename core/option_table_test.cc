#include "core/option_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/option_checks.h"

#include <cmath>

namespace lineseg {
namespace {

using ::testing::HasSubstr;
using Json = nlohmann::json;

std::string ErrorOf(const OptionSpec& spec, const Json& value) {
  try {
    CheckOptionValue(spec, value, spec.path, "file.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(OptionTable, NumbersAreCheckedAgainstTheirRangeWithOneMessage) {
  const OptionSpec sigma{"preprocess.smoothing_sigma_px", OptionType::kNumber, 0.7, 0, 10,
                         {}, "px", "Gaussian sigma"};
  EXPECT_EQ(CheckOptionValue(sigma, 2, sigma.path, "x"), Json(2.0));
  EXPECT_EQ(ErrorOf(sigma, 11),
            "file.json: preprocess.smoothing_sigma_px = 11 is out of range [0, 10] px");
  EXPECT_EQ(ErrorOf(sigma, "a"),
            "file.json: preprocess.smoothing_sigma_px = \"a\" is invalid: expected a number");
}

TEST(OptionTable, ExclusiveBoundsAreRefusedAndShownOpen) {
  OptionSpec rms{"fit.merge_max_rms_px", OptionType::kNumber, 1.0, 0, 50, {}, "px", "rms"};
  rms.min_exclusive = true;
  EXPECT_THAT(ErrorOf(rms, 0), HasSubstr("is out of range (0, 50] px"));
  EXPECT_EQ(ErrorOf(rms, 1e-9), "");
  EXPECT_EQ(ErrorOf(rms, 50), "");
}

TEST(OptionTable, IntegersBoolsAndEnumsKeepTheirType) {
  const OptionSpec n{"chains.min_length_points", OptionType::kInteger, 8, 2, 100000, {}, "",
                     "points"};
  EXPECT_TRUE(CheckOptionValue(n, 12.0, n.path, "x").is_number_integer());
  EXPECT_THAT(ErrorOf(n, 2.5), HasSubstr("is invalid: expected an integer"));
  const OptionSpec b{"arrangement.split_crossings", OptionType::kBool, false, 0, 1, {}, "", ""};
  EXPECT_THAT(ErrorOf(b, 1), HasSubstr("expected true or false"));
  const OptionSpec e{"edges.mode", OptionType::kEnum, "absolute", 0, 0,
                     {"absolute", "median_relative"}, "", ""};
  EXPECT_THAT(ErrorOf(e, "relative"), HasSubstr("expected one of absolute, median_relative"));
  EXPECT_EQ(ErrorOf(e, "median_relative"), "");
}

TEST(OptionTable, ListingsShowEveryOption) {
  const std::vector<OptionSpec> specs = {
      {"a.x", OptionType::kNumber, 1.5, 0, 2, {}, "px", "the x"},
      {"a.mode", OptionType::kEnum, "p", 0, 0, {"p", "q"}, "", "the mode"}};
  const std::string md = OptionTableMarkdown(specs);
  EXPECT_THAT(md, HasSubstr("| `a.x` | number | px | `1.5` | [0, 2] | the x |"));
  EXPECT_THAT(md, HasSubstr("| `a.mode` | string |  | `\"p\"` | p, q | the mode |"));
  const std::string text = FormatOptionList(specs);
  EXPECT_THAT(text, HasSubstr("a.x"));
  EXPECT_THAT(text, HasSubstr("[0, 2] px"));
  EXPECT_THAT(text, HasSubstr("p, q"));
}

// An options struct whose Check() is one rule a line.
struct ExampleOptions {
  double sigma = 1.0;
  int count = 3;
  double low = 1, high = 2;
  int aperture = 3;
  double angle = 10, scale = 1;
  bool Check(std::string* error) const {
    LINESEG_OPTION_IN("example", sigma, 0.0, 10.0);
    LINESEG_OPTION_IN_OPEN_BELOW("example", high, 0.0, 100.0);
    LINESEG_OPTION_GE("example", count, 1);
    LINESEG_OPTION_RULE("example", low <= high, "low <= high");
    LINESEG_OPTION_ONE_OF("example", aperture, 3, 5, 7);
    LINESEG_OPTION_IN_OPEN("example", angle, 0.0, 180.0);
    LINESEG_OPTION_FINITE("example", scale);
    LINESEG_OPTION_GE("example", scale, low);
    return true;
  }
};

TEST(OptionChecks, EachRuleNamesTheFieldTheValueAndTheRule) {
  std::string error;
  ExampleOptions o;
  EXPECT_TRUE(o.Check(&error));
  o.sigma = 11;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "example.sigma = 11 is out of range [0, 10]");
  o = ExampleOptions{};
  o.count = 0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "example.count = 0 is out of range [1, inf]");
  o = ExampleOptions{};
  o.high = 0;
  EXPECT_FALSE(o.Check(nullptr));  // no message wanted: still false
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "example.high = 0 is out of range (0, 100]");
  o = ExampleOptions{};
  o.low = 5;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "example: low <= high does not hold");
  o = ExampleOptions{};
  o.aperture = 4;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "example.aperture = 4 must be 3, 5 or 7");
  o = ExampleOptions{};
  o.angle = 180;  // open above: the bound itself fails
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "example.angle = 180 is out of range (0, 180)");
  o = ExampleOptions{};
  o.scale = std::nan("");
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "example.scale = nan must be finite");
  o = ExampleOptions{};
  o.scale = 0.5;  // below the option it names
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "example.scale = 0.5 must be >= example.low (1)");
}

// The same option refused by the table (from a file or --set) and by Check() (from code)
// reads the same, but for the table's unit and its JSON spelling of the value.
TEST(OptionChecks, RangeWordsMatchTheOptionTable) {
  ExampleOptions o;
  o.count = 0;
  std::string error;
  ASSERT_FALSE(o.Check(&error));
  OptionSpec spec{"example.count", OptionType::kInteger, 3, 1.0, kUnbounded, {}, "", "n"};
  try {
    CheckOptionValue(spec, nlohmann::json(0), "example.count", "file.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "file.json: " + error);
  }
}

}  // namespace
}  // namespace lineseg
