#include "segmenter/pipeline/panels.h"

#include <opencv2/imgproc.hpp>

namespace lineseg {
namespace {

std::vector<cv::Vec3b> RandomColours(int n, uint64_t seed) {
  cv::RNG rng(seed);
  std::vector<cv::Vec3b> colours(n);
  for (cv::Vec3b& c : colours) {
    c = cv::Vec3b(static_cast<uchar>(rng.uniform(40, 256)), static_cast<uchar>(rng.uniform(40, 256)),
                  static_cast<uchar>(rng.uniform(40, 256)));
  }
  return colours;
}

// cv drawing works on integer pixel centres; shift = 4 gives 1/16 px sub-pixel precision.
constexpr int kShift = 4;
cv::Point Fixed(const Vec2& p) {
  return cv::Point(cvRound(p.x() * (1 << kShift)), cvRound(p.y() * (1 << kShift)));
}

void DrawRing(const Ring& ring, const cv::Scalar& colour, int thickness, cv::Mat* image) {
  std::vector<cv::Point> pts;
  for (const Vec2& p : ring) pts.push_back(Fixed(p));
  cv::polylines(*image, pts, /*isClosed=*/true, colour, thickness, cv::LINE_AA, kShift);
}

}  // namespace

cv::Mat RenderLabels(const cv::Mat& labels, int num_labels, uint64_t seed) {
  const std::vector<cv::Vec3b> colours = RandomColours(num_labels, seed);
  cv::Mat out(labels.size(), CV_8UC3, cv::Scalar(0, 0, 0));
  for (int j = 0; j < labels.rows; ++j) {
    const int32_t* l = labels.ptr<int32_t>(j);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(j);
    for (int i = 0; i < labels.cols; ++i) {
      if (l[i] >= 0 && l[i] < num_labels) o[i] = colours[l[i]];
    }
  }
  return out;
}

std::vector<std::pair<std::string, cv::Mat>> RenderStagePanels(const SegmentationDebug& debug,
                                                               uint64_t seed) {
  std::vector<std::pair<std::string, cv::Mat>> panels;
  cv::Mat bgr;
  cv::cvtColor(debug.preprocessed.yuv, bgr, cv::COLOR_YUV2BGR);
  panels.emplace_back("input", bgr.clone());
  cv::Mat dim;
  {
    cv::Mat grey;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(grey, dim, cv::COLOR_GRAY2BGR);
    dim *= 0.5;
  }

  cv::Mat edges;
  cv::cvtColor(debug.lines.edges, edges, cv::COLOR_GRAY2BGR);
  panels.emplace_back("edges", edges);

  cv::Mat chains;
  cv::cvtColor(debug.lines.thinned, chains, cv::COLOR_GRAY2BGR);
  chains *= 0.35;
  {
    const std::vector<cv::Vec3b> colours =
        RandomColours(static_cast<int>(debug.lines.chains.size()), seed);
    for (size_t c = 0; c < debug.lines.chains.size(); ++c) {
      for (const cv::Point& p : debug.lines.chains[c].points) {
        if (p.x >= 0 && p.y >= 0 && p.x < chains.cols && p.y < chains.rows) {
          chains.at<cv::Vec3b>(p) = colours[c];
        }
      }
    }
  }
  panels.emplace_back("chains", chains);

  cv::Mat lines = dim.clone();
  for (const LineSegment& s : debug.lines.segments) {
    cv::line(lines, Fixed(s.p0), Fixed(s.p1), cv::Scalar(0, 0, 255), 1, cv::LINE_AA, kShift);
  }
  panels.emplace_back("lines", lines);

  const Arrangement& a = debug.polygons.arrangement;
  cv::Mat inter = dim.clone();
  for (int e = 0; e < a.NumEdges(); ++e) {
    const HalfEdgeId h(2 * e);
    const bool supported = a.edge(h).supported;
    cv::line(inter, Fixed(a.OriginPosition(h)), Fixed(a.DestPosition(h)),
             supported ? cv::Scalar(0, 220, 0) : cv::Scalar(150, 150, 150), 1, cv::LINE_AA,
             kShift);
  }
  for (int v = 0; v < a.NumVertices(); ++v) {
    cv::circle(inter, Fixed(a.vertex(VertexId(v)).position), 2 << kShift, cv::Scalar(0, 255, 255),
               -1, cv::LINE_AA, kShift);
  }
  panels.emplace_back("intersections", inter);

  const int num_faces = static_cast<int>(debug.polygons.faces.size());
  panels.emplace_back("faces", RenderLabels(debug.polygons.homogeneity.labels, num_faces, seed));

  // Objects: each region tinted with a random colour over the image, outlines in white;
  // faces rejected by the homogeneity test stay dimmed.
  cv::Mat objects = dim.clone();
  {
    const std::vector<int>& region_of_face = debug.polygons.merge.region_of_face;
    // Region index of stage 9 -> sorted id of stage 10, for consistent colours.
    std::vector<int> id_of_region(debug.polygons.merge.num_regions, -1);
    const std::vector<std::vector<FaceId>>& region_faces = debug.polygons.region_faces;
    for (size_t id = 0; id < region_faces.size(); ++id) {
      if (!region_faces[id].empty())
        id_of_region[region_of_face[region_faces[id][0].value]] = static_cast<int>(id);
    }
    const std::vector<cv::Vec3b> colours =
        RandomColours(static_cast<int>(debug.polygons.regions.size()), seed + 1);
    const cv::Mat& labels = debug.polygons.homogeneity.labels;
    for (int j = 0; j < objects.rows; ++j) {
      const int32_t* l = labels.ptr<int32_t>(j);
      const cv::Vec3b* src = bgr.ptr<cv::Vec3b>(j);
      cv::Vec3b* o = objects.ptr<cv::Vec3b>(j);
      for (int i = 0; i < objects.cols; ++i) {
        if (l[i] < 0 || l[i] >= static_cast<int>(region_of_face.size())) continue;
        const int r = region_of_face[l[i]];
        if (r < 0 || id_of_region[r] < 0) continue;
        const cv::Vec3b& c = colours[id_of_region[r]];
        for (int k = 0; k < 3; ++k) o[i][k] = static_cast<uchar>((src[i][k] + c[k]) / 2);
      }
    }
    for (const Region& r : debug.polygons.regions) {
      for (const Polygon& p : r.polygons) {
        DrawRing(p.outer, cv::Scalar(255, 255, 255), 1, &objects);
        for (const Ring& h : p.holes) DrawRing(h, cv::Scalar(255, 255, 255), 1, &objects);
      }
    }
  }
  panels.emplace_back("objects", objects);
  return panels;
}

}  // namespace lineseg
