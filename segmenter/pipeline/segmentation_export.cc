#include "segmenter/pipeline/segmentation_export.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <string>

#include "core/error.h"
#include "core/geometry.h"
#include "core/json_io.h"
#include "core/polygon_ops.h"
#include "segmenter/semantics/semantics.h"

namespace lineseg {
namespace {

// Largest region id a 16-bit label image holds (labels are id + 1, 0 = none).
constexpr int kMaxLabelledRegions = 65535;
// Tint: the share of the region colour in a tinted pixel.
constexpr double kTintAlpha = 0.35;
// Sub-pixel bits of the drawn outlines and lines (cv::polylines' shift).
constexpr int kDrawShift = 4;

nlohmann::json ClosedRing(const Ring& ring) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec2& p : ring) out.push_back({RoundTo(p.x(), 3), RoundTo(p.y(), 3)});
  if (!ring.empty()) out.push_back(out.front());
  return out;
}

// A colour of a region without a class: a hue from its id (golden-angle steps, so
// neighbouring ids differ), full saturation and value.
cv::Scalar IdColor(int id) {
  const double hue = std::fmod(id * 137.508, 360.0);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue / 2.0, 200, 255));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return cv::Scalar(c[0], c[1], c[2]);
}

cv::Mat ToBgr8Local(const cv::Mat& image) {
  cv::Mat eight;
  if (image.depth() == CV_8U) eight = image;
  else if (image.depth() == CV_16U) image.convertTo(eight, CV_8U, 255.0 / 65535.0);
  else if (image.depth() == CV_32F || image.depth() == CV_64F) image.convertTo(eight, CV_8U, 255.0);
  else throw Error("overlay: unsupported image depth " + std::to_string(image.depth()));
  cv::Mat bgr;
  switch (eight.channels()) {
    case 1: cv::cvtColor(eight, bgr, cv::COLOR_GRAY2BGR); break;
    case 3: bgr = eight.clone(); break;
    case 4: cv::cvtColor(eight, bgr, cv::COLOR_BGRA2BGR); break;
    default: throw Error("overlay: unsupported channel count " + std::to_string(eight.channels()));
  }
  return bgr;
}

std::vector<cv::Point> FixedPoint(const Ring& ring) {
  std::vector<cv::Point> out;
  out.reserve(ring.size());
  for (const Vec2& p : ring) {
    out.emplace_back(static_cast<int>(std::lround(p.x() * (1 << kDrawShift))),
                     static_cast<int>(std::lround(p.y() * (1 << kDrawShift))));
  }
  return out;
}

}  // namespace

cv::Mat RegionIdImage(const Segmentation& segmentation) {
  if (segmentation.width <= 0 || segmentation.height <= 0) {
    throw Error("label image: the segmentation has no size (" +
                std::to_string(segmentation.width) + "x" + std::to_string(segmentation.height) +
                ")");
  }
  if (segmentation.regions.size() > static_cast<size_t>(kMaxLabelledRegions)) {
    throw Error("label image: " + std::to_string(segmentation.regions.size()) +
                " regions do not fit a 16-bit label image (at most 65535)");
  }
  cv::Mat labels(segmentation.height, segmentation.width, CV_16U, cv::Scalar(0));
  for (const Region& r : segmentation.regions) RasterizeMultiPolygon(r.polygons, r.id + 1, &labels);
  return labels;
}

nlohmann::json SegmentationToGeoJson(const Segmentation& segmentation) {
  nlohmann::json features = nlohmann::json::array();
  for (const Region& r : segmentation.regions) {
    for (size_t p = 0; p < r.polygons.size(); ++p) {
      const Polygon& polygon = r.polygons[p];
      nlohmann::json rings = nlohmann::json::array({ClosedRing(polygon.outer)});
      for (const Ring& hole : polygon.holes) rings.push_back(ClosedRing(hole));
      nlohmann::json properties = {
          {"id", r.id},
          {"polygon", p},
          {"class", r.label ? nlohmann::json(RegionClassName(r.label->region_class)) : nullptr},
          {"class_confidence", r.label ? nlohmann::json(RoundTo(r.label->confidence, 4)) : nullptr},
          {"mean_yuv",
           {RoundTo(r.mean_yuv.x(), 3), RoundTo(r.mean_yuv.y(), 3), RoundTo(r.mean_yuv.z(), 3)}},
          {"area", RoundTo(r.area, 3)},
          {"polygon_area", RoundTo(Area(polygon), 3)}};
      features.push_back({{"type", "Feature"},
                          {"id", std::to_string(r.id) + "." + std::to_string(p)},
                          {"geometry", {{"type", "Polygon"}, {"coordinates", rings}}},
                          {"properties", properties}});
    }
  }
  return {{"type", "FeatureCollection"},
          {"coordinate_system",
           "image pixels: x right, y down, origin at the top-left pixel's centre (pixel (i, j) "
           "covers [i-0.5, i+0.5] x [j-0.5, j+0.5]); not geographic"},
          {"image", segmentation.image},
          {"width", segmentation.width},
          {"height", segmentation.height},
          {"method", segmentation.method},
          {"features", features}};
}

cv::Scalar RegionClassColor(RegionClass c) {
  // reports/style.py CLASS_COLORS, as BGR.
  switch (c) {
    case RegionClass::kFloor: return cv::Scalar(0x02, 0xAB, 0xE6);
    case RegionClass::kWall: return cv::Scalar(0x1E, 0xA6, 0x66);
    case RegionClass::kDoor: return cv::Scalar(0x8A, 0x29, 0xE7);
    case RegionClass::kCeiling: return cv::Scalar(0xB3, 0x70, 0x75);
    case RegionClass::kOther: return cv::Scalar(0xBB, 0xBB, 0xBB);
  }
  return cv::Scalar(0xBB, 0xBB, 0xBB);
}

cv::Mat DrawOverlay(const cv::Mat& image, const Segmentation& segmentation) {
  if (image.cols != segmentation.width || image.rows != segmentation.height) {
    throw Error("overlay: image " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                " differs from the segmentation's " + std::to_string(segmentation.width) + "x" +
                std::to_string(segmentation.height));
  }
  cv::Mat out = ToBgr8Local(image);
  // Tint: every region's pixels (its label) blended with its colour.
  cv::Mat labels(out.rows, out.cols, CV_32S, cv::Scalar(-1));
  const std::vector<Region>& regions = segmentation.regions;
  for (size_t i = 0; i < regions.size(); ++i)
    RasterizeMultiPolygon(regions[i].polygons, static_cast<int>(i), &labels);
  std::vector<cv::Vec3b> colors;
  for (const Region& r : segmentation.regions) {
    const cv::Scalar c = r.label ? RegionClassColor(r.label->region_class) : IdColor(r.id);
    colors.emplace_back(static_cast<uchar>(c[0]), static_cast<uchar>(c[1]),
                        static_cast<uchar>(c[2]));
  }
  for (int y = 0; y < out.rows; ++y) {
    const int* label = labels.ptr<int>(y);
    cv::Vec3b* pixel = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < out.cols; ++x) {
      if (label[x] < 0 || label[x] >= static_cast<int>(colors.size())) continue;
      for (int k = 0; k < 3; ++k) {
        pixel[x][k] = cv::saturate_cast<uchar>((1 - kTintAlpha) * pixel[x][k] +
                                               kTintAlpha * colors[label[x]][k]);
      }
    }
  }
  // Outlines: dark under bright, so they show on light and dark regions alike.
  const int thickness = std::max(1, static_cast<int>(std::lround(std::max(out.cols, out.rows) / 640.0)));
  std::vector<std::vector<cv::Point>> rings;
  std::vector<cv::Scalar> ring_colors;
  for (size_t i = 0; i < regions.size(); ++i) {
    for (const Polygon& p : regions[i].polygons) {
      rings.push_back(FixedPoint(p.outer));
      ring_colors.push_back(cv::Scalar(colors[i][0], colors[i][1], colors[i][2]));
      for (const Ring& h : p.holes) {
        rings.push_back(FixedPoint(h));
        ring_colors.push_back(ring_colors.back());
      }
    }
  }
  for (size_t i = 0; i < rings.size(); ++i) {
    cv::polylines(out, rings[i], true, cv::Scalar(0, 0, 0), thickness + 2, cv::LINE_AA, kDrawShift);
  }
  for (size_t i = 0; i < rings.size(); ++i) {
    cv::polylines(out, rings[i], true, ring_colors[i], thickness, cv::LINE_AA, kDrawShift);
  }
  // The line segments, red.
  for (const LineSegment& l : segmentation.lines) {
    cv::line(out, FixedPoint({l.p0})[0], FixedPoint({l.p1})[0], cv::Scalar(0, 0, 255), thickness,
             cv::LINE_AA, kDrawShift);
  }
  return out;
}

}  // namespace lineseg
