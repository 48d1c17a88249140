#pragma once
// Vanishing directions scored on a dataset of photographs with ground-truth Manhattan
// frames, York Urban style (`lineseg eval vp --dataset DIR`): NAME.jpg + NAME.lines
// (eval/datasets/line_dataset.h) + NAME.vp, three lines "dx dy dz", the scene's three
// orthogonal directions as unit vectors in the camera frame (x right, y down, z forward,
// sign-free).
//
// Score (the York Urban README's): for each ground-truth direction g, the error is the
// smallest angle to any detected direction d, sign-free, acos |g . d| in degrees (90 when
// the image has no frame). Over the dataset: mean, median, the fractions under 2 and 5
// degrees, and AA@10 = (1/10) * integral over x in [0, 10] of F(x), F the cumulative
// fraction of errors <= x; exactly the mean over errors of max(0, 1 - e / 10).
//
// Each image: stage 1 (grey) at full size, the line source of `method` (or `lines`), then
// the Manhattan stage (segmenter/manhattan) with the dataset's calibration. Timing: the
// line stage and the Manhattan stage separately, wall clock, one call each; the dataset
// figure is the median over images (single thread is the caller's choice).

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/json_io.h"
#include "eval/metrics/timing.h"
#include "segmenter/manhattan/manhattan.h"

namespace lineseg {

// Reads one .vp file. Throws Error naming the file and line when it does not hold three
// lines of three finite numbers forming (nearly, 1e-3) unit vectors.
std::array<Eigen::Vector3d, 3> ReadVpFile(const std::filesystem::path& path);

struct VpDatasetImage {
  std::string name;
  std::filesystem::path image_path;
  std::array<Eigen::Vector3d, 3> directions;  // ground truth
};

// Every image of `dir` (ReadLineDataset's) with its NAME.vp. Throws Error naming the file
// when an image has no .vp or a .vp is malformed.
std::vector<VpDatasetImage> ReadVpDataset(const std::filesystem::path& dir);

struct AngularSummary {
  int count = 0;
  double mean_deg = 0, median_deg = 0;
  double under_2deg = 0, under_5deg = 0;  // fractions
  double aa10 = 0;                        // AA@10 (definition above)
};

// Errors of the three ground-truth directions against `detected` (none: 90 each).
std::array<double, 3> DirectionErrorsDeg(const std::array<Eigen::Vector3d, 3>& truth,
                                         const std::vector<Eigen::Vector3d>& detected);
AngularSummary SummarizeAngularErrors(const std::vector<double>& errors_deg);

struct VpEvalOptions {
  std::string method = "lineseg";  // a registered lines method (its stage 1 and line source)
  std::string lines;               // another line source, or "" for the method's own
  // The Manhattan stage's options; its intrinsics are set to `camera` unless
  // use_calibration is false (then the stage runs without them, as on an unknown camera).
  ManhattanOptions manhattan;
  CameraIntrinsics camera = YorkCalibration();
  bool use_calibration = true;

  // York Urban's calibration (its README): f = 674.918 px, c = (306.551, 250.454).
  static CameraIntrinsics YorkCalibration() { return {674.918, 674.918, 306.551, 250.454}; }
  bool Check(std::string* error) const;
};

struct VpEvalImage {
  std::string name;
  std::array<double, 3> errors_deg{};
  bool found = false;          // a frame was estimated
  int segments = 0;            // line-stage segments
  int assigned = 0;            // of those, assigned to a direction
  std::string focal_source;    // "given", "estimated", "fallback" or "" (no frame)
  double focal_px = 0;         // the K used
  double ms_lines = 0, ms_manhattan = 0;
};

struct VpEvalResult {
  std::vector<VpEvalImage> images;
  AngularSummary summary;             // over all 3 x images errors
  TimingSummary lines_timing, manhattan_timing;
  int frames_found = 0;
};

VpEvalResult EvaluateVanishingPoints(const std::vector<VpDatasetImage>& dataset,
                                     const VpEvalOptions& options,
                                     const std::function<void(int, int)>& progress = {});

// The table printed by `lineseg eval vp`, with the diamond-space reference beside ours.
std::string FormatVpEvalTable(const VpEvalResult& result, const VpEvalOptions& options);
// vp_results.json ("schema": "lineseg.vp_eval/1"): options, summary, timing, per image.
Json VpEvalToJson(const VpEvalResult& result, const VpEvalOptions& options,
                  const std::string& dataset);
// vp_results.csv: one row per image (its three errors, times) plus an "ALL" row.
std::string VpEvalToCsv(const VpEvalResult& result);

}  // namespace lineseg
