#include "segmenter/pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/polygon_ops.h"
#include "segmenter/pipeline/options_io.h"
#include "segmenter/pipeline/panels.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg {
namespace {

constexpr int kWidth = 192;
constexpr int kHeight = 144;

Polygon PixelRect(int x0, int y0, int x1, int y1) {
  return {{Vec2(x0 - 0.5, y0 - 0.5), Vec2(x1 + 0.5, y0 - 0.5), Vec2(x1 + 0.5, y1 + 0.5),
           Vec2(x0 - 0.5, y1 + 0.5)},
          {}};
}

// A wall with a door (pixels x 70..119, y 40..143, touching the bottom) and a window
// (x 10..49, y 20..59), with seeded sensor noise (sigma 2 levels).
cv::Mat WallScene() {
  cv::Mat bgr(kHeight, kWidth, CV_8UC3, cv::Scalar(150, 170, 180));
  bgr(cv::Rect(70, 40, 50, 104)).setTo(cv::Scalar(40, 60, 110));
  bgr(cv::Rect(10, 20, 40, 40)).setTo(cv::Scalar(230, 220, 200));
  cv::Mat noise(kHeight, kWidth, CV_16SC3);
  cv::RNG rng(12);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2.0);
  cv::Mat out;
  cv::add(bgr, noise, out, cv::noArray(), CV_8UC3);
  return out;
}

double BestIoU(const Segmentation& s, const MultiPolygon& truth) {
  double best = 0;
  for (const Region& r : s.regions) best = std::max(best, IoU(r.polygons, truth));
  return best;
}

// Detected lines are within about half a pixel of the drawn edges; half a pixel all round
// a 50 x 104 door changes its area by ~3%, so 0.9 leaves room for that and nothing else
// (a door merged into the wall or split in two scores below 0.6).
constexpr double kMinDetectedIoU = 0.9;

TEST(Pipeline, FindsTheDoorTheWindowAndTheWallWithItsOwnLines) {
  SegmentationDebug debug;
  const Segmentation s = SegmentImage(WallScene(), PaperSegmenterOptions{}, &debug);
  ASSERT_TRUE(debug.polygons.validation_error.empty()) << debug.polygons.validation_error;
  EXPECT_GE(s.lines.size(), 6u);
  const MultiPolygon door{PixelRect(70, 40, 119, 143)};
  const MultiPolygon window{PixelRect(10, 20, 49, 59)};
  const MultiPolygon wall =
      Difference(Difference({PixelRect(0, 0, kWidth - 1, kHeight - 1)}, door), window);
  EXPECT_GE(BestIoU(s, door), kMinDetectedIoU);
  EXPECT_GE(BestIoU(s, window), kMinDetectedIoU);
  EXPECT_GE(BestIoU(s, wall), kMinDetectedIoU);
  EXPECT_EQ(s.width, kWidth);
  EXPECT_GT(s.timing_ms.total, 0.0);
  EXPECT_EQ(RenderStagePanels(debug).size(), 7u);
}

TEST(Pipeline, ConstantImageIsOneRegionWithoutLines) {
  const cv::Mat grey(kHeight, kWidth, CV_8UC1, cv::Scalar(77));
  const Segmentation s = SegmentImage(grey, PaperSegmenterOptions{});
  EXPECT_TRUE(s.lines.empty());
  ASSERT_EQ(s.regions.size(), 1u);
  EXPECT_NEAR(Area(s.regions[0].polygons), kWidth * kHeight, 1e-9);
  EXPECT_NEAR(s.regions[0].mean_yuv[0], 77.0, 0.5);
}

TEST(Pipeline, SixteenBitAndDownscaledImagesKeepInputCoordinates) {
  cv::Mat big;
  cv::resize(WallScene(), big, cv::Size(2 * kWidth, 2 * kHeight), 0, 0, cv::INTER_NEAREST);
  cv::Mat big16;
  big.convertTo(big16, CV_16UC3, 257.0);
  PaperSegmenterOptions options;
  options.max_megapixels = kWidth * kHeight / 1e6;  // forces a 2x downscale
  const Segmentation s = SegmentImage(big16, options);
  EXPECT_EQ(s.width, 2 * kWidth);
  EXPECT_EQ(s.height, 2 * kHeight);
  double total = 0;
  for (const Region& r : s.regions) total += Area(r.polygons);
  EXPECT_LE(total, 4.0 * kWidth * kHeight * (1 + 1e-9));
  // The door, in input coordinates (pixels 140..239, 80..287).
  EXPECT_GE(BestIoU(s, {PixelRect(140, 80, 239, 287)}), kMinDetectedIoU);
}

TEST(Pipeline, DownscaledOutputReachesEveryBorderOfTheInput) {
  // 333 x 250 at most 0.01 MP: 115 x 87 processed (rounded), so the two axes' factors
  // differ (2.8957 and 2.8736); one factor for both stopped 0.43 px short of the bottom.
  const cv::Mat input(250, 333, CV_8UC3, cv::Scalar(120, 130, 140));
  PaperSegmenterOptions options;
  options.max_megapixels = 0.01;
  const Segmentation s = SegmentImage(input, options);
  ASSERT_EQ(s.width, 333);
  ASSERT_EQ(s.height, 250);
  double x1 = -1e9, y1 = -1e9, x0 = 1e9, y0 = 1e9, total = 0;
  for (const Region& r : s.regions) {
    total += Area(r.polygons);
    for (const Polygon& p : r.polygons) {
      for (const Vec2& v : p.outer) {
        x0 = std::min(x0, v.x()), y0 = std::min(y0, v.y());
        x1 = std::max(x1, v.x()), y1 = std::max(y1, v.y());
      }
    }
  }
  EXPECT_NEAR(x0, -0.5, 1e-9);
  EXPECT_NEAR(y0, -0.5, 1e-9);
  EXPECT_NEAR(x1, 332.5, 1e-9);
  EXPECT_NEAR(y1, 249.5, 1e-9);
  EXPECT_NEAR(total, 333.0 * 250.0, 1e-6);
}

TEST(Pipeline, ScaleToInputMapsTheManhattanFrameLikeTheLines) {
  // A frame found on a 100 x 80 processed image, mapped to the 200 x 160 input
  // (`segment --max-side`): K, the vanishing points and the horizon must move with the
  // pixels (x_in = 2 x + 0.5), so that K_in d projects where the mapped point lies.
  Segmentation s;
  s.width = 100, s.height = 80;
  ManhattanFrame frame;
  frame.K << 100, 0, 50, 0, 100, 40, 0, 0, 1;
  frame.directions = {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0),
                      Eigen::Vector3d(0.6, 0, 0.8)};
  frame.image_points = {std::nullopt, std::nullopt, Vec2(125, 40)};  // K d2 = (125, 40)
  frame.horizon = Eigen::Vector3d(0, 1, -40);
  s.manhattan = frame;
  s.lines = {{Vec2(10, 20), Vec2(30, 20)}};
  ScaleToInput(cv::Size(100, 80), 200, 160, &s);
  ASSERT_TRUE(s.manhattan.has_value());
  const ManhattanFrame& f = *s.manhattan;
  EXPECT_NEAR(f.K(0, 0), 200, 1e-12);
  EXPECT_NEAR(f.K(1, 1), 200, 1e-12);
  EXPECT_NEAR(f.K(0, 2), 100.5, 1e-12);
  EXPECT_NEAR(f.K(1, 2), 80.5, 1e-12);
  ASSERT_TRUE(f.image_points[2].has_value());
  EXPECT_NEAR(f.image_points[2]->x(), 250.5, 1e-12);
  EXPECT_NEAR(f.image_points[2]->y(), 80.5, 1e-12);
  const Eigen::Vector3d v = f.K * f.directions[2];
  EXPECT_NEAR(v.x() / v.z(), f.image_points[2]->x(), 1e-9);
  EXPECT_NEAR(v.y() / v.z(), f.image_points[2]->y(), 1e-9);
  ASSERT_TRUE(f.horizon.has_value());  // y = 40 becomes y = 80.5
  EXPECT_NEAR((*f.horizon)[0], 0, 1e-12);
  EXPECT_NEAR((*f.horizon)[1], 1, 1e-12);
  EXPECT_NEAR((*f.horizon)[2], -80.5, 1e-12);
  EXPECT_NEAR(s.lines[0].p0.y(), 40.5, 1e-12);  // the line on it moved the same way
}

TEST(OptionsIo, RoundTripsAndNamesBadOptions) {
  PaperSegmenterOptions o;
  o.polygons.merge.max_colour_distance = 7.5;
  o.lines.edges.mode = CannyThresholdMode::kMedianRelative;
  const nlohmann::json j = OptionsToJson(o);
  PaperSegmenterOptions back;
  ApplyOptionsJson(j, "params.json", &back);
  EXPECT_EQ(OptionsToJson(back), j);
  EXPECT_EQ(j["edges"]["mode"], "median_relative");

  auto message = [](const nlohmann::json& bad) {
    PaperSegmenterOptions x;
    try {
      ApplyOptionsJson(bad, "p.json", &x);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{"merge", {{"max_color_distance", 3}}}}).find("merge.max_color_distance"),
            std::string::npos);
  EXPECT_NE(message({{"mergee", {{"x", 3}}}}).find("unknown section \"mergee\""),
            std::string::npos);
  const std::string range = message({{"homogeneity", {{"min_pixels", 0}}}});
  EXPECT_NE(range.find("homogeneity.min_pixels"), std::string::npos) << range;
  EXPECT_NE(message({{"fit", {{"method", "ransac"}}}}).find("two_form"), std::string::npos);
  EXPECT_NE(message({{"edges", {{"aperture_size", 3.5}}}}).find("integer"), std::string::npos);

  ApplyOptionAssignment("arrangement.snap_distance_px=0.25", &back);
  EXPECT_EQ(back.polygons.arrangement.snap_distance_px, 0.25);
  ApplyOptionAssignment("fit.method=two_form", &back);
  EXPECT_EQ(back.lines.fit.method, LineFitMethod::kTwoForm);
  EXPECT_THROW(ApplyOptionAssignment("arrangement.snap_distance_px=5", &back), Error);
  EXPECT_THROW(ApplyOptionAssignment("nonsense", &back), Error);
}

TEST(OptionsIo, SemanticsOptionsAreBoundRecordedAndRefusedByName) {
  PaperSegmenterOptions o;
  ApplyOptionAssignment("semantics.door_max_aspect=12", &o);
  EXPECT_EQ(o.semantics.door_max_aspect, 12.0);
  ApplyOptionsJson({{"semantics", {{"door_min_fill", 0.4}}}}, "p.json", &o);
  EXPECT_EQ(o.semantics.door_min_fill, 0.4);
  EXPECT_EQ(OptionsToJson(o)["semantics"]["door_max_aspect"], 12.0);
  auto refusal = [](const std::string& assignment) {
    PaperSegmenterOptions x;
    try {
      ApplyOptionAssignment(assignment, &x);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal("semantics.door_max_aspect=-1").find("semantics.door_max_aspect"),
            std::string::npos);
  EXPECT_NE(refusal("semantics.edge_angle_deg=0").find("semantics.edge_angle_deg"),
            std::string::npos);
  EXPECT_NE(refusal("semantics.door_min_fill=1.5").find("semantics.door_min_fill"),
            std::string::npos);
  // The cross-field rule, in Check(): a maximum below the minimum.
  EXPECT_NE(refusal("semantics.door_max_aspect=1").find("door_max_aspect >= door_min_aspect"),
            std::string::npos);
  EXPECT_NE(refusal("semantics.door_max_aspekt=3").find("semantics.door_max_aspekt"),
            std::string::npos);
}

TEST(Pipeline, SegmentImageClassesWithTheGivenSemanticsOptions) {
  // No region can be a door when a door may cover none of the image; by default the door of
  // WallScene is one (a tall filled box with two vertical sides, straddling the row H / 2).
  PaperSegmenterOptions on, no_doors;
  no_doors.semantics.door_max_area_fraction = 0.0;
  auto doors = [](const Segmentation& s) {
    int n = 0;
    for (const Region& r : s.regions) n += r.label && r.label->region_class == RegionClass::kDoor;
    return n;
  };
  EXPECT_GE(doors(SegmentImage(WallScene(), on)), 1);
  EXPECT_EQ(doors(SegmentImage(WallScene(), no_doors)), 0);
}

// The table's ranges are the stages' Check() ranges: a value just outside a finite bound
// (set on the struct directly, past the table) fails Check(), and the defaults pass.
TEST(OptionsIo, TheTableRangesAreTheChecksRanges) {
  PaperSegmenterOptions defaults;
  std::string error;
  ASSERT_TRUE(defaults.Check(&error)) << error;
  for (const OptionSpec& spec : SegmenterOptionSpecs()) {
    if (spec.type != OptionType::kNumber && spec.type != OptionType::kInteger) continue;
    const double step = spec.type == OptionType::kInteger ? 1.0 : 1e-6;
    std::vector<double> outside;
    if (std::isfinite(spec.min)) outside.push_back(spec.min_exclusive ? spec.min : spec.min - step);
    if (std::isfinite(spec.max)) outside.push_back(spec.max + step);
    for (const double v : outside) {
      PaperSegmenterOptions o;
      for (const BoundOption& b : BindSegmenterOptions(&o))
        if (b.spec.path == spec.path) b.set(nlohmann::json(v));
      EXPECT_FALSE(o.Check(&error)) << spec.path << " = " << v << " passes Check()";
      // ...and the table refuses it with the common message.
      PaperSegmenterOptions t;
      const std::string section = spec.path.substr(0, spec.path.find('.'));
      const std::string key = spec.path.substr(spec.path.find('.') + 1);
      try {
        ApplyOptionsJson({{section, {{key, v}}}}, "p.json", &t);
        ADD_FAILURE() << spec.path << " = " << v << " accepted";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("p.json: " + spec.path + " = "), std::string::npos)
            << e.what();
      }
    }
  }
}

TEST(SegmentationIo, WritesAndReadsBackEveryField) {
  Segmentation s = SegmentImage(WallScene(), PaperSegmenterOptions{});
  s.image = "wall.png";
  const std::filesystem::path path =
      std::filesystem::path(LINESEG_BINARY_DIR) / "test_tmp" / "segmentation_io" / "wall.json";
  WriteSegmentation(path, s);
  const Segmentation r = ReadSegmentation(path);
  EXPECT_EQ(r.image, "wall.png");
  EXPECT_EQ(r.width, s.width);
  EXPECT_EQ(r.method, "paper");
  EXPECT_EQ(r.params, s.params);
  EXPECT_EQ(r.validation_error, "");
  EXPECT_FALSE(SegmentationToJson(s).contains("validation_error"));  // written only when set
  ASSERT_EQ(r.lines.size(), s.lines.size());
  ASSERT_EQ(r.regions.size(), s.regions.size());
  for (size_t i = 0; i < r.regions.size(); ++i) {
    EXPECT_EQ(r.regions[i].id, s.regions[i].id);
    EXPECT_EQ(r.regions[i].faces, s.regions[i].faces);
    EXPECT_EQ(r.regions[i].neighbours, s.regions[i].neighbours);
    EXPECT_DOUBLE_EQ(r.regions[i].area, s.regions[i].area);
    // Coordinates are written with full precision: the rings come back bit-exact.
    ASSERT_EQ(r.regions[i].polygons.size(), s.regions[i].polygons.size());
    for (size_t k = 0; k < r.regions[i].polygons.size(); ++k) {
      EXPECT_EQ(r.regions[i].polygons[k].outer, s.regions[i].polygons[k].outer);
      EXPECT_EQ(r.regions[i].polygons[k].holes, s.regions[i].polygons[k].holes);
    }
    EXPECT_NEAR(r.regions[i].mean_yuv[0], s.regions[i].mean_yuv[0], 1e-3);  // 3 decimals
  }
  // A failed arrangement check travels with the file.
  s.validation_error = "face 3: not convex at vertex (1, 2): 1.2 px on the reflex side";
  WriteSegmentation(path, s);
  EXPECT_EQ(ReadSegmentation(path).validation_error, s.validation_error);
  // A wrong schema is refused with the file's name.
  nlohmann::json j = SegmentationToJson(s);
  j["schema"] = "lineseg.segmentation/0";
  EXPECT_THROW(SegmentationFromJson(j, "x.json"), Error);
  j = SegmentationToJson(s);
  j["regions"][0].erase("mean_yuv");
  try {
    SegmentationFromJson(j, "x.json");
    FAIL() << "missing mean_yuv accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.json.regions[0]"), std::string::npos) << e.what();
  }
}

TEST(SegmentationIo, TheManhattanFrameTravelsAndVersionOneFilesStillRead) {
  Segmentation s = SegmentImage(WallScene(), PaperSegmenterOptions{});
  s.image = "wall.png";
  // A frame by hand (the wall scene may have too few lines for one of its own).
  ManhattanFrame f;
  f.K << 300, 0, 100, 0, 310, 80, 0, 0, 1;
  f.directions = {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(-1, 0, 0)};
  f.image_points = {std::nullopt, Vec2(100, 80), std::nullopt};
  f.horizon = Eigen::Vector3d(0, 1, -80);
  f.segments_per_direction = {2, 1, 0};
  f.focal_source = "given";
  f.score = 12.5;
  s.manhattan = f;
  s.line_directions.assign(s.lines.size(), -1);
  if (!s.lines.empty()) s.line_directions[0] = 1;
  s.manhattan_warning = "a warning";
  const nlohmann::json j = SegmentationToJson(s);
  EXPECT_EQ(j["schema"], "lineseg.segmentation/2");
  EXPECT_TRUE(j["manhattan"]["image_points"][0].is_null());
  const Segmentation r = SegmentationFromJson(j, "x.json");
  ASSERT_TRUE(r.manhattan.has_value());
  EXPECT_EQ(r.manhattan->K, f.K);
  EXPECT_EQ(r.manhattan->directions[2], f.directions[2]);
  EXPECT_FALSE(r.manhattan->image_points[0].has_value());
  EXPECT_EQ(*r.manhattan->image_points[1], Vec2(100, 80));
  EXPECT_EQ(*r.manhattan->horizon, *f.horizon);
  EXPECT_EQ(r.manhattan->segments_per_direction, f.segments_per_direction);
  EXPECT_EQ(r.manhattan->focal_source, "given");
  EXPECT_EQ(r.line_directions, s.line_directions);
  EXPECT_EQ(r.manhattan_warning, "a warning");
  // No frame: null.
  s.manhattan.reset();
  EXPECT_TRUE(SegmentationToJson(s)["manhattan"].is_null());
  EXPECT_FALSE(SegmentationFromJson(SegmentationToJson(s), "x.json").manhattan.has_value());
  // A version-1 file (no Manhattan fields) is still read, without a frame.
  nlohmann::json v1 = SegmentationToJson(s);
  v1["schema"] = "lineseg.segmentation/1";
  v1.erase("manhattan");
  v1.erase("line_directions");
  v1.erase("manhattan_warning");
  const Segmentation old = SegmentationFromJson(v1, "old.json");
  EXPECT_FALSE(old.manhattan.has_value());
  EXPECT_TRUE(old.line_directions.empty());
  EXPECT_EQ(old.regions.size(), s.regions.size());
  // line_directions of the wrong length or value is refused by name.
  nlohmann::json bad = SegmentationToJson(s);
  bad["line_directions"] = {7};
  EXPECT_THROW(SegmentationFromJson(bad, "x.json"), Error);
  // An unknown schema names both that are read.
  bad = SegmentationToJson(s);
  bad["schema"] = "lineseg.segmentation/9";
  try {
    SegmentationFromJson(bad, "x.json");
    FAIL() << "schema 9 accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("lineseg.segmentation/1"), std::string::npos);
  }
}

TEST(Pipeline, SegmentImageAddsTheManhattanFrameWithoutChangingRegions) {
  PaperSegmenterOptions on, off;
  off.manhattan.enabled = false;
  const Segmentation a = SegmentImage(WallScene(), on);
  const Segmentation b = SegmentImage(WallScene(), off);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (size_t i = 0; i < a.regions.size(); ++i) EXPECT_EQ(a.regions[i].area, b.regions[i].area);
  EXPECT_EQ(a.line_directions.size(), a.lines.size());
  EXPECT_TRUE(b.line_directions.empty());
  EXPECT_FALSE(b.manhattan.has_value());
  EXPECT_TRUE(a.manhattan.has_value() || !a.manhattan_warning.empty());
  // Every region has a class, written and read back; without the stage, none.
  for (const Region& r : a.regions) {
    ASSERT_TRUE(r.label.has_value());
    EXPECT_GE(r.label->confidence, 0.0);
    EXPECT_LE(r.label->confidence, 1.0);
  }
  for (const Region& r : b.regions) EXPECT_FALSE(r.label.has_value());
  nlohmann::json j = SegmentationToJson(a);
  ASSERT_FALSE(a.regions.empty());
  EXPECT_EQ(j["regions"][0]["class"], RegionClassName(a.regions[0].label->region_class));
  const Segmentation back = SegmentationFromJson(j, "x.json");
  EXPECT_EQ(back.regions[0].label->region_class, a.regions[0].label->region_class);
  j["regions"][0]["class"] = "window";
  try {
    SegmentationFromJson(j, "x.json");
    FAIL() << "class window accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.json.regions[0].class"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace lineseg
