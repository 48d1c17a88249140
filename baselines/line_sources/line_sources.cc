#include "baselines/line_sources/line_sources.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.h"

namespace lineseg {
namespace {

// Records the first failed range check as "<name> must be <rule>, got <value>".
class RangeChecker {
 public:
  RangeChecker(const char* prefix) : prefix_(prefix) {}
  template <typename T>
  void Require(bool ok, const char* name, const char* rule, T value) {
    if (ok || !message_.empty()) return;
    std::ostringstream m;
    m << prefix_ << name << " must be " << rule << ", got " << value;
    message_ = m.str();
  }
  bool Done(std::string* error) const {
    if (message_.empty()) return true;
    if (error) *error = message_;
    return false;
  }

 private:
  const char* prefix_;
  std::string message_;
};

bool ValidAperture(int a) { return a == 3 || a == 5 || a == 7; }

void RequireGrey(const cv::Mat& grey, const char* source) {
  if (grey.empty()) throw Error(std::string("line source '") + source + "': empty image");
  if (grey.type() != CV_8UC1) {
    throw Error(std::string("line source '") + source +
                "': expected an 8-bit single-channel image, got " + std::to_string(grey.channels()) +
                " channel(s) of depth " + std::to_string(grey.depth()));
  }
}

template <typename Options>
void RequireValid(const Options& options, const char* source) {
  std::string error;
  if (!options.Check(&error)) throw Error(std::string("line source '") + source + "': " + error);
}

std::vector<LineSegment> ToSegments(const std::vector<cv::Vec4f>& lines, double offset) {
  std::vector<LineSegment> out;
  out.reserve(lines.size());
  for (const cv::Vec4f& l : lines) {
    out.push_back({Vec2(l[0] + offset, l[1] + offset), Vec2(l[2] + offset, l[3] + offset)});
  }
  return out;
}

}  // namespace

bool LsdSourceOptions::Check(std::string* error) const {
  RangeChecker c("lsd.");
  c.Require(refine >= 0 && refine <= 2, "refine", "0, 1 or 2", refine);
  c.Require(scale > 0.0 && scale <= 1.0, "scale", "in (0, 1]", scale);
  c.Require(sigma_scale > 0.0, "sigma_scale", "> 0", sigma_scale);
  c.Require(quant > 0.0, "quant", "> 0", quant);
  c.Require(angle_tolerance_deg > 0.0 && angle_tolerance_deg < 180.0, "angle_tolerance_deg",
            "in (0, 180)", angle_tolerance_deg);
  c.Require(std::isfinite(log_eps), "log_eps", "finite", log_eps);
  c.Require(density_threshold > 0.0 && density_threshold <= 1.0, "density_threshold",
            "in (0, 1]", density_threshold);
  c.Require(n_bins >= 1, "n_bins", ">= 1", n_bins);
  return c.Done(error);
}

bool EdLinesSourceOptions::Check(std::string* error) const {
  RangeChecker c("edlines.");
  c.Require(gradient_operator >= 0 && gradient_operator <= 3, "gradient_operator",
            "0 (Prewitt), 1 (Sobel), 2 (Scharr) or 3 (LSD)", gradient_operator);
  c.Require(gradient_threshold >= 0, "gradient_threshold", ">= 0", gradient_threshold);
  c.Require(anchor_threshold >= 0, "anchor_threshold", ">= 0", anchor_threshold);
  c.Require(scan_interval >= 1, "scan_interval", ">= 1", scan_interval);
  c.Require(min_path_length >= 2, "min_path_length", ">= 2", min_path_length);
  c.Require(sigma > 0.0, "sigma", "> 0", sigma);
  c.Require(min_line_length == -1 || min_line_length >= 2, "min_line_length", "-1 (automatic) or >= 2",
            min_line_length);
  c.Require(line_fit_error_threshold > 0.0, "line_fit_error_threshold", "> 0",
            line_fit_error_threshold);
  return c.Done(error);
}

bool FldSourceOptions::Check(std::string* error) const {
  RangeChecker c("fld.");
  c.Require(length_threshold >= 0, "length_threshold", ">= 0", length_threshold);
  c.Require(distance_threshold > 0.0, "distance_threshold", "> 0", distance_threshold);
  c.Require(canny_low >= 0.0, "canny_low", ">= 0", canny_low);
  c.Require(canny_high >= canny_low, "canny_high", ">= canny_low", canny_high);
  c.Require(canny_aperture == 0 || ValidAperture(canny_aperture), "canny_aperture",
            "0, 3, 5 or 7", canny_aperture);
  return c.Done(error);
}

bool HoughPSourceOptions::Check(std::string* error) const {
  RangeChecker c("houghp.");
  c.Require(canny_low >= 0.0, "canny_low", ">= 0", canny_low);
  c.Require(canny_high >= canny_low, "canny_high", ">= canny_low", canny_high);
  c.Require(ValidAperture(canny_aperture), "canny_aperture", "3, 5 or 7", canny_aperture);
  c.Require(rho_px > 0.0, "rho_px", "> 0", rho_px);
  c.Require(theta_deg > 0.0 && theta_deg <= 90.0, "theta_deg", "in (0, 90]", theta_deg);
  c.Require(votes >= 1, "votes", ">= 1", votes);
  c.Require(min_length_px >= 0.0, "min_length_px", ">= 0", min_length_px);
  c.Require(max_gap_px >= 0.0, "max_gap_px", ">= 0", max_gap_px);
  return c.Done(error);
}

const std::vector<std::string>& LineSourceNames() {
  static const std::vector<std::string> names = {"edlines", "fld", "houghp", "issa", "lsd",
                                                  "paper"};
  return names;
}

bool LineSourceOptions::Check(std::string* error) const {
  if (source == "lsd") return lsd.Check(error);
  if (source == "edlines") return edlines.Check(error);
  if (source == "fld") return fld.Check(error);
  if (source == "houghp") return houghp.Check(error);
  if (source == "paper") return paper.Check(error);
  if (source == "issa") return issa.Check(error);
  if (error) {
    std::string names;
    for (const std::string& n : LineSourceNames()) names += (names.empty() ? "" : ", ") + n;
    *error = "unknown line source '" + source + "' (valid: " + names + ")";
  }
  return false;
}

Json ToJson(const LineSourceOptions& o) {
  Json j;
  j["source"] = o.source;
  j["lsd"] = {{"refine", o.lsd.refine},
              {"scale", o.lsd.scale},
              {"sigma_scale", o.lsd.sigma_scale},
              {"quant", o.lsd.quant},
              {"angle_tolerance_deg", o.lsd.angle_tolerance_deg},
              {"log_eps", o.lsd.log_eps},
              {"density_threshold", o.lsd.density_threshold},
              {"n_bins", o.lsd.n_bins}};
  j["edlines"] = {{"gradient_operator", o.edlines.gradient_operator},
                  {"gradient_threshold", o.edlines.gradient_threshold},
                  {"anchor_threshold", o.edlines.anchor_threshold},
                  {"scan_interval", o.edlines.scan_interval},
                  {"min_path_length", o.edlines.min_path_length},
                  {"sigma", o.edlines.sigma},
                  {"nfa_validation", o.edlines.nfa_validation},
                  {"min_line_length", o.edlines.min_line_length},
                  {"line_fit_error_threshold", o.edlines.line_fit_error_threshold}};
  j["fld"] = {{"length_threshold", o.fld.length_threshold},
              {"distance_threshold", o.fld.distance_threshold},
              {"canny_low", o.fld.canny_low},
              {"canny_high", o.fld.canny_high},
              {"canny_aperture", o.fld.canny_aperture},
              {"merge", o.fld.merge}};
  j["houghp"] = {{"canny_low", o.houghp.canny_low},
                 {"canny_high", o.houghp.canny_high},
                 {"canny_aperture", o.houghp.canny_aperture},
                 {"rho_px", o.houghp.rho_px},
                 {"theta_deg", o.houghp.theta_deg},
                 {"votes", o.houghp.votes},
                 {"min_length_px", o.houghp.min_length_px},
                 {"max_gap_px", o.houghp.max_gap_px}};
  return j;
}

std::vector<LineSegment> DetectLines(const cv::Mat& grey, const LineSourceOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (options.source == "lsd") return DetectLinesLsd(grey, options.lsd);
  if (options.source == "edlines") return DetectLinesEdLines(grey, options.edlines);
  if (options.source == "fld") return DetectLinesFld(grey, options.fld);
  if (options.source == "houghp") return DetectLinesHoughP(grey, options.houghp);
  RequireGrey(grey, options.source.c_str());
  if (options.source == "paper") return DetectPaperLinesInImage(grey, options.paper).segments;
  return DetectIssaLines(grey, options.issa);
}

std::vector<LineSegment> DetectLinesLsd(const cv::Mat& grey, const LsdSourceOptions& options) {
  RequireValid(options, "lsd");
  RequireGrey(grey, "lsd");
  cv::Ptr<cv::LineSegmentDetector> lsd = cv::createLineSegmentDetector(
      options.refine, options.scale, options.sigma_scale, options.quant,
      options.angle_tolerance_deg, options.log_eps, options.density_threshold, options.n_bins);
  std::vector<cv::Vec4f> lines;
  lsd->detect(grey, lines);
  // Undo the half-pixel shift of OpenCV's rescaling (see the header).
  return ToSegments(lines, 0.5 / options.scale - 0.5);
}

std::vector<LineSegment> DetectLinesEdLines(const cv::Mat& grey,
                                            const EdLinesSourceOptions& options) {
  RequireValid(options, "edlines");
  RequireGrey(grey, "edlines");
  cv::Ptr<cv::ximgproc::EdgeDrawing> ed = cv::ximgproc::createEdgeDrawing();
  cv::ximgproc::EdgeDrawing::Params& p = ed->params;
  p.EdgeDetectionOperator = options.gradient_operator;
  p.GradientThresholdValue = options.gradient_threshold;
  p.AnchorThresholdValue = options.anchor_threshold;
  p.ScanInterval = options.scan_interval;
  p.MinPathLength = options.min_path_length;
  p.Sigma = static_cast<float>(options.sigma);
  p.NFAValidation = options.nfa_validation;
  p.MinLineLength = options.min_line_length;
  p.LineFitErrorThreshold = options.line_fit_error_threshold;
  ed->detectEdges(grey);
  std::vector<cv::Vec4f> lines;
  ed->detectLines(lines);
  return ToSegments(lines, 0.0);
}

std::vector<LineSegment> DetectLinesFld(const cv::Mat& grey, const FldSourceOptions& options) {
  RequireValid(options, "fld");
  RequireGrey(grey, "fld");
  // OpenCV 4.6's FastLineDetector fails an assertion (cv::Exception) on such images.
  if (grey.cols <= 5 || grey.rows <= 5) {
    throw Error("fld: the image is " + std::to_string(grey.cols) + "x" +
                std::to_string(grey.rows) + " px; fld needs more than 5 px each way");
  }
  cv::Ptr<cv::ximgproc::FastLineDetector> fld = cv::ximgproc::createFastLineDetector(
      options.length_threshold, static_cast<float>(options.distance_threshold),
      options.canny_low, options.canny_high, options.canny_aperture, options.merge);
  std::vector<cv::Vec4f> lines;
  fld->detect(grey, lines);
  return ToSegments(lines, 0.0);
}

std::vector<LineSegment> DetectLinesHoughP(const cv::Mat& grey,
                                           const HoughPSourceOptions& options) {
  RequireValid(options, "houghp");
  RequireGrey(grey, "houghp");
  cv::Mat edges;
  cv::Canny(grey, edges, options.canny_low, options.canny_high, options.canny_aperture);
  std::vector<cv::Vec4i> lines;
  cv::HoughLinesP(edges, lines, options.rho_px, options.theta_deg * std::numbers::pi / 180.0,
                  options.votes, options.min_length_px, options.max_gap_px);
  std::vector<LineSegment> out;
  out.reserve(lines.size());
  for (const cv::Vec4i& l : lines) out.push_back({Vec2(l[0], l[1]), Vec2(l[2], l[3])});
  return out;
}

}  // namespace lineseg
