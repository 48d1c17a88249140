#include "eval/vp_eval/vp_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "baselines/registry/registry.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/timer.h"
#include "eval/datasets/line_dataset.h"
#include "segmenter/preprocess/preprocess.h"

namespace lineseg {

namespace fs = std::filesystem;

std::array<Eigen::Vector3d, 3> ReadVpFile(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot read the vanishing-direction file");
  std::array<Eigen::Vector3d, 3> out;
  std::string text;
  int row = 0, line_number = 0;
  while (std::getline(in, text)) {
    ++line_number;
    if (text.find_first_not_of(" \t\r") == std::string::npos || text[0] == '#') continue;
    std::istringstream s(text);
    double x, y, z;
    std::string rest;
    if (!(s >> x >> y >> z) || (s >> rest) || !std::isfinite(x) || !std::isfinite(y) ||
        !std::isfinite(z)) {
      throw Error(path.string() + ":" + std::to_string(line_number) +
                  ": expected three numbers \"dx dy dz\", got \"" + text + "\"");
    }
    if (row == 3) throw Error(path.string() + ": more than three directions");
    const Eigen::Vector3d d(x, y, z);
    if (std::abs(d.norm() - 1.0) > 1e-3) {
      throw Error(path.string() + ":" + std::to_string(line_number) +
                  ": direction is not a unit vector (norm " + std::to_string(d.norm()) + ")");
    }
    out[row++] = d.normalized();
  }
  if (row != 3) {
    throw Error(path.string() + ": expected three directions, got " + std::to_string(row));
  }
  return out;
}

std::vector<VpDatasetImage> ReadVpDataset(const fs::path& dir) {
  std::vector<VpDatasetImage> out;
  for (const LineDatasetImage& image : ReadLineDataset(dir)) {
    const fs::path vp = image.image_path.parent_path() / (image.name + ".vp");
    if (!fs::exists(vp)) {
      throw Error(image.image_path.string() + ": no ground-truth Manhattan frame (expected " +
                  vp.string() + ")");
    }
    out.push_back({image.name, image.image_path, ReadVpFile(vp)});
  }
  return out;
}

std::array<double, 3> DirectionErrorsDeg(const std::array<Eigen::Vector3d, 3>& truth,
                                         const std::vector<Eigen::Vector3d>& detected) {
  std::array<double, 3> errors;
  for (int j = 0; j < 3; ++j) {
    errors[j] = 90.0;
    for (const Eigen::Vector3d& d : detected)
      errors[j] = std::min(errors[j], DirectionAngleDeg(truth[j], d));
  }
  return errors;
}

AngularSummary SummarizeAngularErrors(const std::vector<double>& errors_deg) {
  AngularSummary s;
  s.count = static_cast<int>(errors_deg.size());
  if (errors_deg.empty()) return s;
  std::vector<double> sorted = errors_deg;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0, aa = 0;
  int under2 = 0, under5 = 0;
  for (double e : sorted) {
    sum += e;
    aa += std::max(0.0, 1.0 - e / 10.0);
    under2 += e < 2.0;
    under5 += e < 5.0;
  }
  const size_t n = sorted.size();
  s.mean_deg = sum / n;
  s.median_deg = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  s.under_2deg = static_cast<double>(under2) / n;
  s.under_5deg = static_cast<double>(under5) / n;
  s.aa10 = aa / n;
  return s;
}

bool VpEvalOptions::Check(std::string* error) const {
  const MethodEntry* entry = FindMethod(method);
  std::string why;
  if (!entry) {
    why = "unknown method '" + method + "' (one of " + MethodNameList(", ") + ")";
  } else if (!entry->HasLines()) {
    why = "method '" + method + "' has no lines: the Manhattan frame needs a lines method";
  } else if (!lines.empty() && !FindLineSource(lines)) {
    why = "unknown line source '" + lines + "' (one of " + LineSourceNameList(", ") + ")";
  } else if (!manhattan.Check(&why)) {
  } else if (use_calibration && !camera.Known()) {
    why = "the calibration's focal lengths must be positive";
  }
  if (why.empty()) return true;
  if (error) *error = why;
  return false;
}

VpEvalResult EvaluateVanishingPoints(const std::vector<VpDatasetImage>& dataset,
                                     const VpEvalOptions& options,
                                     const std::function<void(int, int)>& progress) {
  std::string error;
  if (!options.Check(&error)) throw Error("vanishing-point evaluation: " + error);
  MethodOptions method = MethodOptionsFor(options.method);
  if (!options.lines.empty()) method.lines = options.lines;
  ManhattanOptions manhattan = options.manhattan;
  if (options.use_calibration) {
    manhattan.fx = options.camera.fx;
    manhattan.fy = options.camera.fy;
    manhattan.cx = options.camera.cx;
    manhattan.cy = options.camera.cy;
  }
  VpEvalResult result;
  std::vector<double> errors, ms_lines, ms_manhattan;
  for (size_t i = 0; i < dataset.size(); ++i) {
    const cv::Mat image = ReadImage(dataset[i].image_path);
    PreprocessOptions pre_options = method.paper.lines.preprocess;
    pre_options.compute_yuv = false;
    const PreprocessedImage pre = Preprocess(image, pre_options);
    const TimedLines lines = DetectLinesWithSource(pre.grey, method);
    const ManhattanResult m =
        EstimateManhattanFrame(lines.segments, image.cols, image.rows, manhattan);
    VpEvalImage r;
    r.name = dataset[i].name;
    r.segments = static_cast<int>(lines.segments.size());
    r.ms_lines = lines.ms_edges + lines.ms_lines;
    r.ms_manhattan = m.ms;
    std::vector<Eigen::Vector3d> detected;
    if (m.frame) {
      r.found = true;
      ++result.frames_found;
      detected.assign(m.frame->directions.begin(), m.frame->directions.end());
      r.focal_source = m.frame->focal_source;
      r.focal_px = m.frame->K(0, 0);
      for (int d : m.segment_direction) r.assigned += d >= 0;
    }
    r.errors_deg = DirectionErrorsDeg(dataset[i].directions, detected);
    for (double e : r.errors_deg) errors.push_back(e);
    ms_lines.push_back(r.ms_lines);
    ms_manhattan.push_back(r.ms_manhattan);
    result.images.push_back(r);
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(dataset.size()));
  }
  result.summary = SummarizeAngularErrors(errors);
  result.lines_timing = SummarizeTimings(ms_lines);
  result.manhattan_timing = SummarizeTimings(ms_manhattan);
  return result;
}

std::string FormatVpEvalTable(const VpEvalResult& r, const VpEvalOptions& o) {
  std::ostringstream s;
  char buf[256];
  s << "Vanishing directions on " << r.images.size() << " images (" << r.frames_found
    << " with a frame), method " << o.method << (o.lines.empty() ? "" : " lines " + o.lines)
    << (o.use_calibration ? ", calibrated" : ", intrinsics unknown") << "\n";
  s << "                         mean    median   <2deg   <5deg   AA@10\n";
  std::snprintf(buf, sizeof buf, "  ours                  %5.2f    %5.2f    %5.3f   %5.3f   %5.3f\n",
                r.summary.mean_deg, r.summary.median_deg, r.summary.under_2deg,
                r.summary.under_5deg, r.summary.aa10);
  s << buf;
  s << "  diamond space (BMVC13) 2.11     1.12    0.81    0.96    0.850\n";
  std::snprintf(buf, sizeof buf,
                "  time per image: lines %.2f ms, Manhattan stage %.3f ms (medians; p90 %.3f)\n",
                r.lines_timing.median_ms, r.manhattan_timing.median_ms,
                r.manhattan_timing.p90_ms);
  s << buf;
  return s.str();
}

Json VpEvalToJson(const VpEvalResult& r, const VpEvalOptions& o, const std::string& dataset) {
  Json j;
  j["schema"] = "lineseg.vp_eval/1";
  j["dataset"] = dataset;
  j["method"] = o.method;
  j["lines"] = o.lines;
  j["use_calibration"] = o.use_calibration;
  j["camera"] = {o.camera.fx, o.camera.fy, o.camera.cx, o.camera.cy};
  j["inlier_angle_deg"] = o.manhattan.inlier_angle_deg;
  j["summary"] = {{"count", r.summary.count},
                  {"mean_deg", RoundTo(r.summary.mean_deg, 6)},
                  {"median_deg", RoundTo(r.summary.median_deg, 6)},
                  {"under_2deg", RoundTo(r.summary.under_2deg, 6)},
                  {"under_5deg", RoundTo(r.summary.under_5deg, 6)},
                  {"aa10", RoundTo(r.summary.aa10, 6)},
                  {"frames_found", r.frames_found}};
  j["reference_diamond_space"] = {{"mean_deg", 2.11}, {"median_deg", 1.12},
                                  {"under_2deg", 0.81}, {"under_5deg", 0.96}, {"aa10", 0.850}};
  j["timing_ms"] = {{"lines_median", RoundTo(r.lines_timing.median_ms, 3)},
                    {"manhattan_median", RoundTo(r.manhattan_timing.median_ms, 4)},
                    {"manhattan_p90", RoundTo(r.manhattan_timing.p90_ms, 4)},
                    {"manhattan_max", RoundTo(r.manhattan_timing.max_ms, 4)}};
  j["images"] = Json::array();
  for (const VpEvalImage& i : r.images) {
    j["images"].push_back({{"image", i.name},
                           {"errors_deg", {RoundTo(i.errors_deg[0], 6), RoundTo(i.errors_deg[1], 6),
                                           RoundTo(i.errors_deg[2], 6)}},
                           {"found", i.found},
                           {"segments", i.segments},
                           {"assigned", i.assigned},
                           {"focal_source", i.focal_source},
                           {"focal_px", RoundTo(i.focal_px, 3)},
                           {"ms_lines", RoundTo(i.ms_lines, 3)},
                           {"ms_manhattan", RoundTo(i.ms_manhattan, 4)}});
  }
  return j;
}

std::string VpEvalToCsv(const VpEvalResult& r) {
  std::ostringstream s;
  s << "image,error0_deg,error1_deg,error2_deg,found,segments,assigned,focal_source,focal_px,"
       "ms_lines,ms_manhattan\n";
  char buf[512];
  for (const VpEvalImage& i : r.images) {
    std::snprintf(buf, sizeof buf, "%s,%.6f,%.6f,%.6f,%d,%d,%d,%s,%.3f,%.3f,%.4f\n",
                  i.name.c_str(), i.errors_deg[0], i.errors_deg[1], i.errors_deg[2],
                  i.found ? 1 : 0, i.segments, i.assigned, i.focal_source.c_str(), i.focal_px,
                  i.ms_lines, i.ms_manhattan);
    s << buf;
  }
  // ALL: the mean error of each ground-truth direction, frames found, segment sums, median
  // times.
  double mean[3] = {0, 0, 0};
  int segments = 0, assigned = 0;
  for (const VpEvalImage& i : r.images) {
    for (int d = 0; d < 3; ++d) mean[d] += i.errors_deg[d] / std::max<size_t>(1, r.images.size());
    segments += i.segments;
    assigned += i.assigned;
  }
  std::snprintf(buf, sizeof buf, "ALL,%.6f,%.6f,%.6f,%d,%d,%d,,,%.3f,%.4f\n", mean[0], mean[1],
                mean[2], r.frames_found, segments, assigned, r.lines_timing.median_ms,
                r.manhattan_timing.median_ms);
  s << buf;
  return s.str();
}

}  // namespace lineseg
