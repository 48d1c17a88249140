#pragma once
// Scores line sources on a dataset of photographs with hand-marked segments
// (eval/datasets/line_dataset.h): every source runs on exactly the same grey images, one
// image at a time, the sources interleaved per image so that a slow phase of the shared
// machine affects them alike.
//
//  * Accuracy: eval/metrics/line_metrics.h per image; the dataset figure adds the lengths
//    of all images before dividing (length-weighted over the dataset, not a mean of
//    per-image ratios; the mean over images is reported beside it).
//  * Time: wall-clock time of the detector call alone (not image decoding or the grey
//    conversion), the median of `repeats` calls per image; the dataset figure is the median
//    over images. Single thread is the caller's choice (cv::setNumThreads(1)).

#include <functional>
#include <string>
#include <vector>

#include "baselines/line_sources/line_sources.h"
#include "core/json_io.h"
#include "eval/datasets/line_dataset.h"
#include "eval/metrics/line_metrics.h"
#include "eval/metrics/timing.h"

namespace lineseg {

struct LineEvalOptions {
  // Line sources to score, in report order; each one of LineSourceNames(), no repeats.
  std::vector<std::string> sources;
  // Options of every source (`source` itself is ignored: each of `sources` is run).
  LineSourceOptions source_options;
  LineMatchOptions match;
  // Detector calls per image for timing (median); accuracy uses the first. >= 1.
  int repeats = 1;

  bool Check(std::string* error) const;
};

struct LineEvalImage {
  std::string image;   // dataset name
  std::string source;
  LineScores scores;
  double ms = 0.0;     // median over repeats
};

struct LineEvalSource {
  std::string source;
  LineScores total;             // summed over the dataset (length-weighted)
  double mean_image_recall = 0.0;     // unweighted mean of per-image recall
  double mean_image_precision = 0.0;  // unweighted mean of per-image precision
  TimingSummary timing;         // over images, of each image's median
};

struct LineEvalResult {
  std::vector<LineEvalSource> sources;  // in LineEvalOptions::sources order
  std::vector<LineEvalImage> images;    // image-major, then source order
  int image_count = 0;                // images scored
  std::vector<std::string> failures;  // "path: why" of each image that could not be scored
};

// `progress`, when set, is called after each image with (done, total).
LineEvalResult EvaluateLineSources(const std::vector<LineDatasetImage>& dataset,
                                   const LineEvalOptions& options,
                                   const std::function<void(int, int)>& progress = {});

// The summary table printed by `lineseg eval lines`.
std::string FormatLineEvalTable(const LineEvalResult& result);
// lines_results.json ("schema": "lineseg.line_eval/1"): options, per-source totals and
// per-image scores. Keys sorted, numbers rounded to 6 decimals (times to 3).
Json LineEvalToJson(const LineEvalResult& result, const LineEvalOptions& options,
                    const std::string& dataset);
// lines_results.csv: one row per image x source plus one "ALL" row per source.
std::string LineEvalToCsv(const LineEvalResult& result);

}  // namespace lineseg
