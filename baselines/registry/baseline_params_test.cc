#include "baselines/registry/baseline_params.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace lineseg {
namespace {

TEST(BaselineParams, RoundTripsEveryIssaOption) {
  IssaLineOptions changed;
  changed.rho_step_px = 2;
  changed.theta_step_deg = 0.5;
  changed.min_votes = 17;
  changed.bands = {{1, 2}, {85, 95}};
  changed.nms_rho_px = 3;
  changed.nms_theta_deg = 4;
  changed.max_lines = 5;
  changed.support_distance_px = 2.5;
  changed.max_gap_px = 7;
  changed.min_segment_length_px = 9;
  changed.refine = false;
  IssaLineOptions read;
  UpdateFromJson(ToJson(changed), "params.issa", &read);
  // Comparing the JSON compares every field, and ToJson of the defaults differs in each.
  EXPECT_EQ(ToJson(read), ToJson(changed));
  const Json defaults = ToJson(IssaLineOptions()), expected = ToJson(changed);
  for (const auto& [key, value] : defaults.items())
    EXPECT_NE(value, expected[key]) << key << " is not exercised by this test";
}

TEST(BaselineParams, RoundTripsRegionOptions) {
  FelzenszwalbOptions f;
  f.sigma_px = 1.5;
  f.k = 700;
  f.min_size_px = 20;
  FelzenszwalbOptions f_read;
  UpdateFromJson(ToJson(f), "params.felzenszwalb", &f_read);
  EXPECT_EQ(ToJson(f_read), ToJson(f));
  MeanShiftOptions m;
  m.spatial_radius_px = 5;
  m.colour_radius = 30;
  m.max_pyramid_level = 2;
  m.max_iterations = 9;
  m.join_distance = 2;
  m.min_region_px = 10;
  MeanShiftOptions m_read;
  UpdateFromJson(ToJson(m), "params.meanshift", &m_read);
  EXPECT_EQ(ToJson(m_read), ToJson(m));
}

TEST(BaselineParams, RoundTripsEveryLineSourceOption) {
  // ToJson of baselines/line_sources writes every field; reading each section back into
  // defaults must give the same JSON, and the changed values must differ from defaults.
  LineSourceOptions changed;
  changed.lsd.refine = 2;
  changed.lsd.scale = 0.5;
  changed.lsd.sigma_scale = 0.7;
  changed.lsd.quant = 3;
  changed.lsd.angle_tolerance_deg = 20;
  changed.lsd.log_eps = 1;
  changed.lsd.density_threshold = 0.6;
  changed.lsd.n_bins = 512;
  changed.edlines = {1, 30, 2, 2, 12, 1.5, false, 20, 1.5};
  changed.fld = {15, 2.0, 40, 60, 5, true};
  changed.houghp = {40, 120, 5, 2, 2, 60, 30, 8};
  const Json expected = ToJson(changed), defaults = ToJson(LineSourceOptions());
  LineSourceOptions read;
  for (const std::string section : {"lsd", "edlines", "fld", "houghp"}) {
    UpdateFromJson(expected[section], "params." + section, section, &read);
    for (const auto& [key, value] : defaults[section].items())
      EXPECT_NE(value, expected[section][key]) << section << "." << key << " not exercised";
  }
  EXPECT_EQ(ToJson(read), expected);
  EXPECT_THROW(UpdateFromJson(Json{{"votes", 1.5}}, "p.houghp", "houghp", &read), Error);
  EXPECT_THROW(UpdateFromJson(Json{{"merge", 1}}, "p.fld", "fld", &read), Error);
}

TEST(BaselineParams, OverridesOnlyGivenKeys) {
  IssaLineOptions o;
  UpdateFromJson(Json{{"max_lines", 7}}, "params.issa", &o);
  EXPECT_EQ(o.max_lines, 7);
  EXPECT_EQ(o.min_votes, IssaLineOptions().min_votes);
}

TEST(BaselineParams, RefusesUnknownKeysAndWrongTypesByName) {
  IssaLineOptions o;
  try {
    UpdateFromJson(Json{{"max_line", 7}}, "params.json", &o);
    FAIL() << "an unknown key was accepted";
  } catch (const Error& e) {
    // The file, the full option path, and the known options of the section.
    EXPECT_NE(std::string(e.what()).find("params.json: unknown option \"issa.max_line\""),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("max_lines"), std::string::npos) << e.what();
  }
  // Out of range: the common message of core/option_table.h.
  try {
    UpdateFromJson(Json{{"max_lines", 0}}, "params.json", &o);
    FAIL() << "max_lines 0 was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "params.json: issa.max_lines = 0 is out of range [1, inf]");
  }
  EXPECT_THROW(UpdateFromJson(Json{{"max_lines", 2.5}}, "params.issa", &o), Error);
  EXPECT_THROW(UpdateFromJson(Json{{"bands", {{1, 2, 3}}}}, "params.issa", &o), Error);
  MeanShiftOptions m;
  EXPECT_THROW(UpdateFromJson(Json{{"colour_radius", "big"}}, "params.meanshift", &m), Error);
}

}  // namespace
}  // namespace lineseg
