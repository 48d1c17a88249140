#include "baselines/line_sources/line_sources.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.h"
#include "core/option_checks.h"
#include "core/strings.h"

namespace lineseg {
namespace {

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
  LINESEG_OPTION_ONE_OF("lsd", refine, 0, 1, 2);
  LINESEG_OPTION_IN_OPEN_BELOW("lsd", scale, 0.0, 1.0);
  LINESEG_OPTION_GT("lsd", sigma_scale, 0.0);
  LINESEG_OPTION_GT("lsd", quant, 0.0);
  LINESEG_OPTION_IN_OPEN("lsd", angle_tolerance_deg, 0.0, 180.0);
  LINESEG_OPTION_FINITE("lsd", log_eps);
  LINESEG_OPTION_IN_OPEN_BELOW("lsd", density_threshold, 0.0, 1.0);
  LINESEG_OPTION_GE("lsd", n_bins, 1);
  return true;
}

bool EdLinesSourceOptions::Check(std::string* error) const {
  // gradient_operator: 0 Prewitt, 1 Sobel, 2 Scharr, 3 LSD.
  LINESEG_OPTION_IN("edlines", gradient_operator, 0, 3);
  LINESEG_OPTION_GE("edlines", gradient_threshold, 0);
  LINESEG_OPTION_GE("edlines", anchor_threshold, 0);
  LINESEG_OPTION_GE("edlines", scan_interval, 1);
  LINESEG_OPTION_GE("edlines", min_path_length, 2);
  LINESEG_OPTION_GT("edlines", sigma, 0.0);
  LINESEG_OPTION_RULE("edlines", min_line_length == -1 || min_line_length >= 2,
                      "min_line_length = -1 (automatic) or >= 2");
  LINESEG_OPTION_GT("edlines", line_fit_error_threshold, 0.0);
  return true;
}

bool FldSourceOptions::Check(std::string* error) const {
  LINESEG_OPTION_GE("fld", length_threshold, 0);
  LINESEG_OPTION_GT("fld", distance_threshold, 0.0);
  LINESEG_OPTION_GE("fld", canny_low, 0.0);
  LINESEG_OPTION_GE("fld", canny_high, canny_low);
  LINESEG_OPTION_ONE_OF("fld", canny_aperture, 0, 3, 5, 7);
  return true;
}

bool HoughPSourceOptions::Check(std::string* error) const {
  LINESEG_OPTION_GE("houghp", canny_low, 0.0);
  LINESEG_OPTION_GE("houghp", canny_high, canny_low);
  LINESEG_OPTION_ONE_OF("houghp", canny_aperture, 3, 5, 7);
  LINESEG_OPTION_GT("houghp", rho_px, 0.0);
  LINESEG_OPTION_IN_OPEN_BELOW("houghp", theta_deg, 0.0, 90.0);
  LINESEG_OPTION_GE("houghp", votes, 1);
  LINESEG_OPTION_GE("houghp", min_length_px, 0.0);
  LINESEG_OPTION_GE("houghp", max_gap_px, 0.0);
  return true;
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
  if (error)
    *error = "unknown line source '" + source + "' (valid: " + JoinStrings(LineSourceNames(), ", ") + ")";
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
