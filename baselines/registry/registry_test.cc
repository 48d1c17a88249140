#include "baselines/registry/registry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg {
namespace {

// A drawn corridor (BGR, 384x288): walls, a floor trapezoid, a door; seeded noise.
cv::Mat DrawCorridor() {
  cv::Mat bgr(288, 384, CV_8UC3, cv::Scalar(170, 180, 190));
  const std::vector<cv::Point> floor = {{0, 287}, {150, 160}, {234, 160}, {383, 287}};
  cv::fillPoly(bgr, std::vector<std::vector<cv::Point>>{floor}, cv::Scalar(60, 70, 90));
  cv::rectangle(bgr, cv::Point(60, 40), cv::Point(119, 170), cv::Scalar(30, 60, 140), cv::FILLED);
  cv::Mat noise(bgr.size(), CV_16SC3);
  cv::RNG rng(31);
  rng.fill(noise, cv::RNG::NORMAL, 0, 3.0);
  cv::add(bgr, noise, bgr, cv::noArray(), CV_8UC3);
  return bgr;
}

double TotalArea(const Segmentation& s) {
  double a = 0.0;
  for (const Region& r : s.regions) a += Area(r.polygons);
  return a;
}

MethodOptions With(const std::string& method, const std::string& lines, bool lines_only = false) {
  MethodOptions o;
  o.method = method;
  o.lines = lines;
  o.lines_only = lines_only;
  return o;
}

TEST(Methods, NamesAndContradictionsAreChecked) {
  std::string error;
  EXPECT_TRUE(With("paper", "paper").Check(&error)) << error;
  EXPECT_TRUE(With("issa", "paper").Check(&error)) << error;
  EXPECT_TRUE(With("paper", "houghp", true).Check(&error)) << error;
  EXPECT_FALSE(With("watershed", "paper").Check(&error));
  EXPECT_NE(error.find("watershed"), std::string::npos) << error;
  EXPECT_FALSE(With("paper", "canny").Check(&error));
  EXPECT_NE(error.find("canny"), std::string::npos) << error;
  EXPECT_FALSE(With("issa", "lsd").Check(&error));
  EXPECT_FALSE(With("felzenszwalb", "lsd").Check(&error));
  EXPECT_FALSE(With("meanshift", "paper", true).Check(&error));
  MethodOptions bad = With("issa", "issa");
  bad.issa.max_lines = 0;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_NE(error.find("issa.max_lines"), std::string::npos) << error;
  EXPECT_THROW(SegmentImageWithMethod(DrawCorridor(), bad), Error);
}

TEST(Methods, OutputNames) {
  EXPECT_EQ(With("paper", "paper").OutputName(), "paper");
  EXPECT_EQ(With("issa", "paper").OutputName(), "issa");
  EXPECT_EQ(With("paper", "issa").OutputName(), "issa");
  EXPECT_EQ(With("paper", "lsd").OutputName(), "lines:lsd");
  EXPECT_EQ(With("meanshift", "paper").OutputName(), "meanshift");
}

TEST(Registry, EveryMethodAndLineSourceIsFoundByItsNameOnce) {
  for (const MethodEntry& m : MethodRegistry()) {
    EXPECT_EQ(FindMethod(m.name), &m) << m.name;
    EXPECT_FALSE(m.description.empty()) << m.name;
    if (m.HasLines()) {
      EXPECT_NE(FindLineSource(m.lines), nullptr) << m.name << " uses " << m.lines;
    } else {
      EXPECT_NE(m.segment_pixels, nullptr) << m.name;
    }
  }
  for (const LineSourceEntry& l : LineSourceRegistry()) {
    EXPECT_EQ(FindLineSource(l.name), &l) << l.name;
    EXPECT_NE(l.detect, nullptr) << l.name;
  }
  // Every line source is reachable as a method of its own.
  for (const LineSourceEntry& l : LineSourceRegistry()) {
    const MethodOptions o = With("paper", l.name);
    ASSERT_NE(o.Entry(), nullptr) << l.name;
    EXPECT_EQ(o.Entry()->lines, l.name);
  }
  EXPECT_EQ(FindMethod("watershed"), nullptr);
  EXPECT_EQ(FindLineSource("canny"), nullptr);
}

TEST(Registry, UnknownMethodsAreRefusedWithTheValidNames) {
  try {
    MethodOptionsFor("watershed");
    FAIL() << "no exception";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("watershed"), std::string::npos) << what;
    EXPECT_NE(what.find("felzenszwalb"), std::string::npos) << what;
    EXPECT_NE(what.find("lines:houghp"), std::string::npos) << what;
  }
}

// "--method lines:lsd" and "--method paper --lines lsd" name one run: same output.
TEST(Registry, ALineSourceMethodEqualsThePaperMethodWithThatSource) {
  const cv::Mat bgr = DrawCorridor();
  const Segmentation a = SegmentImageWithMethod(bgr, MethodOptionsFor("lines:lsd"));
  const Segmentation b = SegmentImageWithMethod(bgr, With("paper", "lsd"));
  EXPECT_EQ(a.method, "lines:lsd");
  EXPECT_EQ(b.method, "lines:lsd");
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (size_t i = 0; i < a.lines.size(); ++i) {
    EXPECT_EQ(a.lines[i].p0, b.lines[i].p0);
    EXPECT_EQ(a.lines[i].p1, b.lines[i].p1);
  }
  EXPECT_EQ(a.regions.size(), b.regions.size());
  EXPECT_FALSE(With("lines:lsd", "fld").Check(nullptr));  // a contradiction
  EXPECT_TRUE(With("lines:lsd", "lsd").Check(nullptr));
}

TEST(Registry, TheListingNamesEveryEntry) {
  const std::string text = FormatRegistry();
  for (const MethodEntry& m : MethodRegistry()) EXPECT_NE(text.find(m.name), std::string::npos);
  for (const LineSourceEntry& l : LineSourceRegistry())
    EXPECT_NE(text.find(l.name), std::string::npos);
}

TEST(Methods, PolygonMethodsGiveRegionsAndTheirTimings) {
  const cv::Mat bgr = DrawCorridor();
  for (const std::string lines : {"issa", "lsd", "edlines", "fld", "houghp"}) {
    const Segmentation s = SegmentImageWithMethod(bgr, With("paper", lines));
    EXPECT_EQ(s.method, With("paper", lines).OutputName());
    EXPECT_EQ(s.width, 384);
    EXPECT_FALSE(s.lines.empty()) << lines;
    EXPECT_FALSE(s.regions.empty()) << lines;
    EXPECT_GT(s.timing_ms.lines, 0.0) << lines;
    EXPECT_GT(s.timing_ms.intersections, 0.0) << lines;
    EXPECT_GE(s.timing_ms.total, s.timing_ms.lines) << lines;
    EXPECT_EQ(s.params["run"]["lines"], lines);
  }
}

TEST(Methods, LinesOnlyStopsAfterTheLineStage) {
  const Segmentation s = SegmentImageWithMethod(DrawCorridor(), With("issa", "issa", true));
  EXPECT_FALSE(s.lines.empty());
  EXPECT_TRUE(s.regions.empty());
  EXPECT_EQ(s.timing_ms.intersections, 0.0);
  EXPECT_GT(s.timing_ms.edges, 0.0);
}

TEST(Methods, RegionMethodsPartitionTheImageAndReportTheirStages) {
  const cv::Mat bgr = DrawCorridor();
  for (const std::string method : {"felzenszwalb", "meanshift"}) {
    const Segmentation s = SegmentImageWithMethod(bgr, With(method, "paper"));
    EXPECT_EQ(s.method, method);
    EXPECT_TRUE(s.lines.empty());
    // Pixel-border outlines: exact partition of the 384x288 image.
    EXPECT_DOUBLE_EQ(TotalArea(s), 384.0 * 288.0) << method;
    // Their stages, then the region classes (by position: no lines, no Manhattan frame).
    ASSERT_EQ(s.timing_ms.extra.size(), 3u);
    EXPECT_EQ(s.timing_ms.extra[0].first, "segment");
    EXPECT_EQ(s.timing_ms.extra[1].first, "regions");
    EXPECT_EQ(s.timing_ms.extra[2].first, "semantics");
    EXPECT_FALSE(s.manhattan.has_value());
    for (const Region& r : s.regions) {
      EXPECT_EQ(r.faces, 0);
      ASSERT_TRUE(r.label.has_value());
      EXPECT_LE(r.label->confidence, 0.5);  // position alone
    }
  }
}

TEST(Methods, LargeImagesAreDownscaledAndMappedBack) {
  cv::Mat big;
  cv::resize(DrawCorridor(), big, cv::Size(768, 576), 0, 0, cv::INTER_NEAREST);
  MethodOptions o = With("felzenszwalb", "paper");
  o.paper.max_megapixels = 0.12;  // 768x576 = 0.44 MP -> processed at about 400x300
  const Segmentation s = SegmentImageWithMethod(big, o);
  EXPECT_EQ(s.width, 768);
  EXPECT_EQ(s.height, 576);
  // The processed partition scaled back covers the input image (up to float rounding).
  EXPECT_NEAR(TotalArea(s), 768.0 * 576.0, 1e-6 * 768 * 576);
}

TEST(Methods, ParamsRoundTripAndExtraTimingsSurviveTheJsonFile) {
  MethodOptions o = With("issa", "issa");
  o.issa.max_lines = 12;
  MethodOptions read = With("issa", "issa");
  ApplyMethodOptionsJson(MethodOptionsToJson(o), "params", &read);
  EXPECT_EQ(read.issa.max_lines, 12);
  EXPECT_EQ(MethodOptionsToJson(read), MethodOptionsToJson(o));
  ApplyMethodOptionAssignment("houghp.votes=77", &read);
  EXPECT_EQ(read.line_sources.houghp.votes, 77);
  ApplyMethodOptionAssignment("issa.max_lines=9", &read);
  EXPECT_EQ(read.issa.max_lines, 9);
  EXPECT_THROW(ApplyMethodOptionAssignment("issa.no_such=1", &read), Error);
  EXPECT_THROW(ApplyMethodOptionsJson({{"nonsense", {{"a", 1}}}}, "params", &read), Error);

  Segmentation s = SegmentImageWithMethod(DrawCorridor(), With("meanshift", "paper"));
  s.image = "corridor.png";
  const std::filesystem::path path =
      std::filesystem::path(LINESEG_BINARY_DIR) / "methods_test_meanshift.json";
  WriteSegmentation(path, s);
  const Segmentation back = ReadSegmentation(path);
  ASSERT_EQ(back.timing_ms.extra.size(), 3u);
  // Keys come back in sorted order: "regions", "segment", "semantics".
  EXPECT_EQ(back.timing_ms.extra[0].first, "regions");
  EXPECT_EQ(back.timing_ms.extra[2].first, "semantics");
  EXPECT_EQ(back.method, "meanshift");
  EXPECT_EQ(back.regions.size(), s.regions.size());
}

}  // namespace
}  // namespace lineseg
