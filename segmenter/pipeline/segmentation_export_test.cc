#include "segmenter/pipeline/segmentation_export.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace lineseg {
namespace {

// Pixels x0..x1, y0..y1 inclusive as a polygon along their borders.
Ring PixelRect(int x0, int y0, int x1, int y1) {
  return {Vec2(x0 - 0.5, y0 - 0.5), Vec2(x1 + 0.5, y0 - 0.5), Vec2(x1 + 0.5, y1 + 0.5),
          Vec2(x0 - 0.5, y1 + 0.5)};
}

Ring Reversed(Ring r) { return Ring(r.rbegin(), r.rend()); }

// 40 x 30: region 0 a 20 x 20 square with a 2 x 2 hole, a floor; region 1 two separate
// squares (a MultiPolygon of two), unclassified; everything else no region.
Segmentation Known() {
  Segmentation s;
  s.image = "known.png";
  s.width = 40;
  s.height = 30;
  s.method = "paper";
  Region a;
  a.id = 0;
  a.polygons = {{PixelRect(0, 0, 19, 19), {Reversed(PixelRect(8, 8, 9, 9))}}};
  a.area = 396;
  a.mean_yuv = Eigen::Vector3d(100, 120, 130);
  a.label = RegionLabel{RegionClass::kFloor, 0.75};
  Region b;
  b.id = 1;
  b.polygons = {{PixelRect(25, 0, 29, 4), {}}, {PixelRect(30, 20, 34, 29), {}}};
  b.area = 75;
  s.regions = {a, b};
  s.lines = {{Vec2(0, 25), Vec2(15, 25)}};
  return s;
}

TEST(SegmentationExport, LabelImageHoldsIdPlusOne) {
  const cv::Mat labels = RegionIdImage(Known());
  ASSERT_EQ(labels.type(), CV_16U);
  ASSERT_EQ(labels.size(), cv::Size(40, 30));
  EXPECT_EQ(labels.at<uint16_t>(0, 0), 1);
  EXPECT_EQ(labels.at<uint16_t>(19, 19), 1);
  EXPECT_EQ(labels.at<uint16_t>(8, 8), 0);  // the hole
  EXPECT_EQ(labels.at<uint16_t>(9, 9), 0);
  EXPECT_EQ(labels.at<uint16_t>(20, 20), 0);
  EXPECT_EQ(labels.at<uint16_t>(2, 27), 2);   // (row, col): first square of region 1
  EXPECT_EQ(labels.at<uint16_t>(29, 34), 2);  // second square
  EXPECT_EQ(cv::countNonZero(labels == 1), 396);
  EXPECT_EQ(cv::countNonZero(labels == 2), 75);
}

TEST(SegmentationExport, LabelImageRefusesTooManyRegions) {
  Segmentation s = Known();
  s.regions.resize(65536);
  EXPECT_THROW(RegionIdImage(s), Error);
  s.regions.resize(1);
  s.width = 0;
  EXPECT_THROW(RegionIdImage(s), Error);
}

TEST(SegmentationExport, GeoJsonOneFeaturePerPolygon) {
  const nlohmann::json g = nlohmann::json::parse(SegmentationToGeoJson(Known()).dump());
  EXPECT_EQ(g.at("type"), "FeatureCollection");
  EXPECT_NE(g.at("coordinate_system").get<std::string>().find("y down"), std::string::npos);
  ASSERT_EQ(g.at("features").size(), 3u);
  const nlohmann::json& f0 = g["features"][0];
  EXPECT_EQ(f0["geometry"]["type"], "Polygon");
  ASSERT_EQ(f0["geometry"]["coordinates"].size(), 2u);  // outer + hole
  const nlohmann::json& outer = f0["geometry"]["coordinates"][0];
  ASSERT_EQ(outer.size(), 5u);  // closed
  EXPECT_EQ(outer.front(), outer.back());
  EXPECT_EQ(f0["properties"]["id"], 0);
  EXPECT_EQ(f0["properties"]["class"], "floor");
  EXPECT_DOUBLE_EQ(f0["properties"]["class_confidence"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(f0["properties"]["area"].get<double>(), 396.0);
  EXPECT_DOUBLE_EQ(f0["properties"]["mean_yuv"][1].get<double>(), 120.0);
  EXPECT_TRUE(g["features"][1]["properties"]["class"].is_null());
  EXPECT_EQ(g["features"][1]["properties"]["id"], 1);
  EXPECT_EQ(g["features"][2]["properties"]["id"], 1);
  EXPECT_EQ(g["features"][2]["properties"]["polygon"], 1);
  EXPECT_DOUBLE_EQ(g["features"][2]["properties"]["polygon_area"].get<double>(), 50.0);
}

TEST(SegmentationExport, OverlayTintsRegionsByClassAndDrawsLines) {
  const cv::Mat grey(30, 40, CV_8UC1, cv::Scalar(100));
  const cv::Mat overlay = DrawOverlay(grey, Known());
  ASSERT_EQ(overlay.type(), CV_8UC3);
  ASSERT_EQ(overlay.size(), grey.size());
  // Inside the floor region, away from its outline: 0.65 grey + 0.35 the floor colour.
  const cv::Scalar floor = RegionClassColor(RegionClass::kFloor);
  const cv::Vec3b inside = overlay.at<cv::Vec3b>(14, 14);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(inside[k], 0.65 * 100 + 0.35 * floor[k], 1.0) << k;
  // Outside every region and line: unchanged.
  EXPECT_EQ(overlay.at<cv::Vec3b>(27, 22), cv::Vec3b(100, 100, 100));
  // On the line (y 25, x 0..15): red.
  const cv::Vec3b on_line = overlay.at<cv::Vec3b>(25, 8);
  EXPECT_GT(on_line[2], 200);
  EXPECT_LT(on_line[1], 60);
  EXPECT_THROW(DrawOverlay(cv::Mat(10, 10, CV_8UC3), Known()), Error);
}

}  // namespace
}  // namespace lineseg
