#include "core/option_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"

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

}  // namespace
}  // namespace lineseg
