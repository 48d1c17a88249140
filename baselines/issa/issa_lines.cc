#include "baselines/issa/issa_lines.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.h"
#include "core/option_checks.h"

namespace lineseg {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegPerRad = 180.0 / kPi;

// A closed or half-open range of Hough normal angles theta, in degrees within [0, 180).
struct ThetaRange {
  double min_deg;
  double max_deg;
  bool max_inclusive;
};

// Direction bands (alpha) to ranges of theta = alpha - 90 (mod 180). A band containing
// alpha = 90 wraps: theta in [alpha_min + 90, 180) and [0, alpha_max - 90].
std::vector<ThetaRange> ThetaRanges(const std::vector<AngleBand>& bands) {
  std::vector<ThetaRange> ranges;
  for (const AngleBand& b : bands) {
    if (b.min_deg >= 90.0) {
      // alpha = 180 is alpha = 0: leave it to the band that starts at 0, if any.
      ranges.push_back({b.min_deg - 90.0, b.max_deg - 90.0, b.max_deg < 180.0});
    } else if (b.max_deg < 90.0) {
      ranges.push_back({b.min_deg + 90.0, b.max_deg + 90.0, b.max_deg + 90.0 < 180.0});
    } else {
      ranges.push_back({b.min_deg + 90.0, 180.0, false});
      ranges.push_back({0.0, b.max_deg - 90.0, true});
    }
  }
  return ranges;
}

// cv::HoughLines accumulates theta_k = min_theta + k * step for k < numangle, where
// numangle = round((max_theta - min_theta) / step). We pass max_theta = min_theta +
// numangle * step with the numangle that covers exactly the wanted closed or half-open
// range.
struct HoughCell {
  double rho_px, theta_rad, votes;
};

void HoughInRange(const cv::Mat& edges, const IssaLineOptions& options, const ThetaRange& r,
                  std::vector<HoughCell>* out) {
  const double step = options.theta_step_deg;
  const double width = r.max_deg - r.min_deg;
  // A small epsilon: a range whose width is a multiple of the step includes its end.
  constexpr double kEps = 1e-9;
  const int numangle = r.max_inclusive ? static_cast<int>(std::floor(width / step + kEps)) + 1
                                       : static_cast<int>(std::ceil(width / step - kEps));
  if (numangle < 1) return;
  const double min_theta = r.min_deg / kDegPerRad;
  const double max_theta = (r.min_deg + numangle * step) / kDegPerRad;
  const double step_rad = step / kDegPerRad;
  std::vector<cv::Vec3f> lines;
  cv::HoughLines(edges, lines, options.rho_step_px, step_rad, options.min_votes,
                 /*srn=*/0, /*stn=*/0, min_theta, max_theta);
  for (const cv::Vec3f& v : lines) {
    // cv::HoughLines reports theta in float; put it back on its exact grid value
    // min_theta + k * step, so band membership is decided in double precision.
    const long k = std::lround((v[1] - min_theta) / step_rad);
    out->push_back({v[0], min_theta + static_cast<double>(k) * step_rad, v[2]});
  }
}

// Normalizes (rho, theta) so that theta lies in [0, pi).
void NormalizeLine(double* rho, double* theta) {
  while (*theta >= kPi) {
    *theta -= kPi;
    *rho = -*rho;
  }
  while (*theta < 0.0) {
    *theta += kPi;
    *rho = -*rho;
  }
}

double DirectionDegOf(double theta_rad) {
  double alpha = theta_rad * kDegPerRad + 90.0;
  if (alpha >= 180.0) alpha -= 180.0;
  return alpha;
}

// rho measured from the image centre (cx, cy) instead of the top-left corner:
//   rho_c = rho - (cx cos(theta) + cy sin(theta)).
// Two cells of one straight edge that both pass through the edge's middle point m differ in
// rho by |t_m| * dtheta, where t_m is m's position along the line from the foot of the
// normal. From the corner |t_m| reaches the image diagonal (480 px at 384x288: 8.4 px per
// degree); from the centre only half of it, which is what makes a fixed rho window work
// everywhere in the image.
double CentredRho(double rho, double theta, double cx, double cy) {
  return rho - (cx * std::cos(theta) + cy * std::sin(theta));
}

// True when (rho_a, theta_a) is within the NMS window of (rho_b, theta_b), rho centred. The
// same line is (rho, theta) and (-rho, theta - pi), so lines at theta near 0 and near pi are
// compared through that identity.
bool WithinNmsWindow(double rho_a, double theta_a, double rho_b, double theta_b,
                     const IssaLineOptions& o) {
  const double max_dtheta = o.nms_theta_deg / kDegPerRad;
  const double dtheta = std::abs(theta_a - theta_b);
  if (dtheta <= max_dtheta && std::abs(rho_a - rho_b) <= o.nms_rho_px) return true;
  if (kPi - dtheta <= max_dtheta && std::abs(rho_a + rho_b) <= o.nms_rho_px) return true;
  return false;
}

// The support pixels of the line rho = x cos(theta) + y sin(theta) (see the header), sorted
// by position along the line. Edge pixels within d of the line are enumerated along the
// line's major axis: for a line closer to horizontal (|sin theta| >= |cos theta|), column x
// holds the pixels with
//   |x cos + y sin - rho| <= d   <=>   y in [(rho - d - x cos) / sin, (rho + d - x cos) / sin]
// (swap the roles of x and y otherwise). Each pixel's position along the line is its
// projection t = -x sin(theta) + y cos(theta) on the direction (-sin, cos).
struct SupportPixel {
  double t;
  int x, y;
};

std::vector<SupportPixel> SupportPixels(const cv::Mat& edges, double rho, double theta,
                                        double d) {
  const double c = std::cos(theta), s = std::sin(theta);
  const bool along_x = std::abs(s) >= std::abs(c);
  const int major_size = along_x ? edges.cols : edges.rows;
  const int minor_size = along_x ? edges.rows : edges.cols;
  const double a = along_x ? c : s;  // coefficient of the major coordinate
  const double b = along_x ? s : c;  // coefficient of the minor coordinate, |b| >= 0.707
  std::vector<SupportPixel> pixels;
  for (int u = 0; u < major_size; ++u) {
    double lo = (rho - d - u * a) / b, hi = (rho + d - u * a) / b;
    if (lo > hi) std::swap(lo, hi);
    const int v0 = std::max(0, static_cast<int>(std::ceil(lo)));
    const int v1 = std::min(minor_size - 1, static_cast<int>(std::floor(hi)));
    for (int v = v0; v <= v1; ++v) {
      const int x = along_x ? u : v, y = along_x ? v : u;
      if (edges.at<uint8_t>(y, x) != 0) pixels.push_back({-x * s + y * c, x, y});
    }
  }
  std::sort(pixels.begin(), pixels.end(),
            [](const SupportPixel& p, const SupportPixel& q) { return p.t < q.t; });
  return pixels;
}

// The longest run (by extent along the line) of `pixels` whose consecutive positions are
// at most max_gap apart, as [begin, end) indices.
std::pair<size_t, size_t> LongestRun(const std::vector<SupportPixel>& pixels, double max_gap) {
  size_t best_begin = 0, best_end = 0, run_begin = 0;
  double best_extent = -1.0;
  for (size_t i = 1; i <= pixels.size(); ++i) {
    if (i < pixels.size() && pixels[i].t - pixels[i - 1].t <= max_gap) continue;
    const double extent = pixels[i - 1].t - pixels[run_begin].t;
    if (extent > best_extent) {
      best_extent = extent;
      best_begin = run_begin;
      best_end = i;
    }
    run_begin = i;
  }
  return {best_begin, best_end};
}

// Total least squares refit of `line` to pixels[begin, end) (see IssaLineOptions::refine).
// With the centroid (mx, my) and the central second moments Sxx, Syy, Sxy, the principal
// direction is phi = atan2(2 Sxy, Sxx - Syy) / 2; the normal angle is theta = phi + pi/2 and
// rho = mx cos(theta) + my sin(theta). Kept only when its direction lies in the bands.
void Refine(const std::vector<SupportPixel>& pixels, size_t begin, size_t end,
            const std::vector<AngleBand>& bands, IssaLine* line) {
  const double n = static_cast<double>(end - begin);
  double mx = 0, my = 0;
  for (size_t i = begin; i < end; ++i) mx += pixels[i].x, my += pixels[i].y;
  mx /= n;
  my /= n;
  double sxx = 0, syy = 0, sxy = 0;
  for (size_t i = begin; i < end; ++i) {
    const double dx = pixels[i].x - mx, dy = pixels[i].y - my;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy) + 0.5 * kPi;
  double rho = mx * std::cos(theta) + my * std::sin(theta);
  NormalizeLine(&rho, &theta);
  if (!LiesInBands(DirectionDegOf(theta), bands)) return;
  line->rho_px = rho;
  line->theta_rad = theta;
}

// Gives `line` its supported segment, unless the rules of the header drop it: the longest
// run is shorter than min_segment_length_px, or fewer than min_votes of its pixels are
// still unclaimed by stronger accepted lines. Claims the run's pixels when it accepts.
bool AcceptWithSupport(const cv::Mat& edges, const IssaLineOptions& o, cv::Mat* claimed,
                       IssaLine* line) {
  const std::vector<SupportPixel> pixels =
      SupportPixels(edges, line->rho_px, line->theta_rad, o.support_distance_px);
  if (pixels.empty()) return false;
  const auto [begin, end] = LongestRun(pixels, o.max_gap_px);
  const double t0 = pixels[begin].t, t1 = pixels[end - 1].t;
  if (t1 - t0 < o.min_segment_length_px) return false;
  int unclaimed = 0;
  for (size_t i = begin; i < end; ++i)
    unclaimed += claimed->at<uint8_t>(pixels[i].y, pixels[i].x) == 0;
  if (unclaimed < o.min_votes) return false;
  for (size_t i = begin; i < end; ++i) claimed->at<uint8_t>(pixels[i].y, pixels[i].x) = 1;
  if (o.refine) Refine(pixels, begin, end, o.bands, line);
  // Segment: the run's extreme pixels projected on the (refined) line.
  const double c = std::cos(line->theta_rad), s = std::sin(line->theta_rad);
  double u0 = std::numeric_limits<double>::infinity(), u1 = -u0;
  for (size_t i = begin; i < end; ++i) {
    const double u = -pixels[i].x * s + pixels[i].y * c;
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
  }
  const Vec2 foot(line->rho_px * c, line->rho_px * s), dir(-s, c);
  line->segment = LineSegment{foot + u0 * dir, foot + u1 * dir};
  line->support_pixels = static_cast<int>(end - begin);
  return true;
}

void CheckOrThrow(const IssaLineOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error("ISSA line options: " + error);
}

}  // namespace

std::vector<AngleBand> DefaultIssaBands() {
  return {{0.0, 8.0}, {20.0, 70.0}, {82.0, 98.0}, {110.0, 160.0}, {172.0, 180.0}};
}

double IssaLine::DirectionDeg() const { return DirectionDegOf(theta_rad); }

bool LiesInBands(double alpha_deg, const std::vector<AngleBand>& bands) {
  const double t = kIssaBandToleranceDeg;
  for (const AngleBand& b : bands) {
    if (alpha_deg >= b.min_deg - t && alpha_deg <= b.max_deg + t) return true;
    // A direction just below 180 deg is the direction just below 0 deg.
    if (b.min_deg <= t && alpha_deg >= 180.0 - t) return true;
  }
  return false;
}

bool IssaLineOptions::Check(std::string* error) const {
  LINESEG_OPTION_NESTED(edges);
  LINESEG_OPTION_IN_OPEN_BELOW("issa", rho_step_px, 0.0, 10.0);
  LINESEG_OPTION_IN_OPEN_BELOW("issa", theta_step_deg, 0.0, 10.0);
  LINESEG_OPTION_GE("issa", min_votes, 2);
  LINESEG_OPTION_RULE("issa", !bands.empty(), "bands holds at least one [min_deg, max_deg] band");
  LINESEG_OPTION_GE("issa", nms_rho_px, 0.0);
  LINESEG_OPTION_IN_OPEN_ABOVE("issa", nms_theta_deg, 0.0, 90.0);
  LINESEG_OPTION_GE("issa", max_lines, 1);
  LINESEG_OPTION_IN("issa", support_distance_px, 0.5, 10.0);
  LINESEG_OPTION_GE("issa", max_gap_px, 1.0);
  LINESEG_OPTION_GE("issa", min_segment_length_px, 0.0);
  for (size_t i = 0; i < bands.size(); ++i) {
    const AngleBand& b = bands[i];
    LINESEG_OPTION_RULE("issa", b.min_deg >= 0.0 && b.min_deg <= b.max_deg && b.max_deg <= 180.0,
                        "bands[" + std::to_string(i) + "] = [" + internal::Text(b.min_deg) + ", " +
                            internal::Text(b.max_deg) + "]: 0 <= min_deg <= max_deg <= 180");
  }
  return true;
}

std::vector<IssaLine> DetectIssaLinesFromEdges(const cv::Mat& edges,
                                               const IssaLineOptions& options) {
  CheckOrThrow(options);
  if (edges.empty() || edges.type() != CV_8UC1)
    throw Error("ISSA lines: the edge map must be a non-empty 8-bit single-channel image");

  std::vector<HoughCell> candidates;
  for (const ThetaRange& r : ThetaRanges(options.bands))
    HoughInRange(edges, options, r, &candidates);

  std::vector<IssaLine> cells;
  cells.reserve(candidates.size());
  for (const HoughCell& v : candidates) {
    IssaLine l;
    l.rho_px = v.rho_px;
    l.theta_rad = v.theta_rad;
    l.votes = static_cast<int>(std::lround(v.votes));
    NormalizeLine(&l.rho_px, &l.theta_rad);
    // The Hough ranges were built from the bands; this re-check makes "every line lies in
    // its bands" hold by construction, whatever OpenCV does at the ends of a range.
    if (LiesInBands(l.DirectionDeg(), options.bands)) cells.push_back(l);
  }
  // Strongest first; ties broken by (theta, rho) so the order is deterministic.
  std::sort(cells.begin(), cells.end(), [](const IssaLine& a, const IssaLine& b) {
    if (a.votes != b.votes) return a.votes > b.votes;
    if (a.theta_rad != b.theta_rad) return a.theta_rad < b.theta_rad;
    return a.rho_px < b.rho_px;
  });

  const double cx = 0.5 * (edges.cols - 1), cy = 0.5 * (edges.rows - 1);
  cv::Mat claimed = cv::Mat::zeros(edges.size(), CV_8UC1);
  std::vector<IssaLine> accepted;
  std::vector<double> accepted_rho_c;
  for (IssaLine& cand : cells) {
    if (static_cast<int>(accepted.size()) >= options.max_lines) break;
    const double rho_c = CentredRho(cand.rho_px, cand.theta_rad, cx, cy);
    bool suppressed = false;
    for (size_t i = 0; i < accepted.size() && !suppressed; ++i)
      suppressed = WithinNmsWindow(rho_c, cand.theta_rad, accepted_rho_c[i],
                                   accepted[i].theta_rad, options);
    if (suppressed || !AcceptWithSupport(edges, options, &claimed, &cand)) continue;
    accepted.push_back(cand);
    // Later candidates are compared with the accepted line as refined.
    accepted_rho_c.push_back(CentredRho(cand.rho_px, cand.theta_rad, cx, cy));
  }
  return accepted;
}

std::vector<IssaLine> DetectIssaLinesDetailed(const cv::Mat& grey,
                                              const IssaLineOptions& options) {
  CheckOrThrow(options);
  if (grey.empty() || grey.type() != CV_8UC1)
    throw Error("ISSA lines: the input must be a non-empty 8-bit grey image");
  return DetectIssaLinesFromEdges(DetectEdges(grey, options.edges), options);
}

std::vector<LineSegment> DetectIssaLines(const cv::Mat& grey, const IssaLineOptions& options) {
  std::vector<LineSegment> segments;
  for (const IssaLine& l : DetectIssaLinesDetailed(grey, options)) segments.push_back(l.segment);
  return segments;
}

}  // namespace lineseg
