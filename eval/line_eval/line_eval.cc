#include "eval/line_eval/line_eval.h"

#include "core/option_checks.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <set>
#include <sstream>

#include "baselines/registry/baseline_params.h"
#include "core/error.h"
#include "core/image_io.h"
#include "segmenter/pipeline/options_io.h"

namespace lineseg {
namespace {

cv::Mat ReadGrey(const std::filesystem::path& path) {
  cv::Mat grey;
  cv::cvtColor(ToBgr8(ReadImage(path)), grey, cv::COLOR_BGR2GRAY);
  return grey;
}

Json ScoresToJson(const LineScores& s) {
  Json j;
  j["recall"] = RoundTo(s.Recall(), 6);
  j["precision"] = RoundTo(s.Precision(), 6);
  j["f"] = RoundTo(s.F(), 6);
  j["gt_length_px"] = RoundTo(s.gt_length, 3);
  j["gt_covered_px"] = RoundTo(s.gt_covered_length, 3);
  j["detected_length_px"] = RoundTo(s.detected_length, 3);
  j["detected_covered_px"] = RoundTo(s.detected_covered_length, 3);
  j["gt_segments"] = s.gt_segments;
  j["detected_segments"] = s.detected_segments;
  return j;
}

}  // namespace

bool LineEvalOptions::Check(std::string* error) const {
  LINESEG_OPTION_RULE("lines", !sources.empty(), "at least one line source");
  std::set<std::string> seen;
  for (const std::string& s : sources) {
    LINESEG_OPTION_RULE("lines", seen.insert(s).second, "each source once ('" + s + "' twice)");
    LineSourceOptions o = source_options;
    o.source = s;
    LINESEG_OPTION_NESTED(o);
  }
  LINESEG_OPTION_RULE("lines", repeats >= 1, "--repeats >= 1 (got " + std::to_string(repeats) + ")");
  LINESEG_OPTION_NESTED(match);
  return true;
}

LineEvalResult EvaluateLineSources(const std::vector<LineDatasetImage>& dataset,
                                   const LineEvalOptions& options,
                                   const std::function<void(int, int)>& progress) {
  std::string error;
  if (!options.Check(&error)) throw Error("line evaluation: " + error);
  using Clock = std::chrono::steady_clock;
  const size_t n_sources = options.sources.size();
  LineEvalResult result;
  result.image_count = static_cast<int>(dataset.size());
  std::vector<std::vector<double>> image_ms(n_sources);
  std::vector<double> recall_sum(n_sources, 0.0), precision_sum(n_sources, 0.0);
  result.sources.resize(n_sources);
  for (size_t k = 0; k < n_sources; ++k) result.sources[k].source = options.sources[k];

  int scored = 0;
  for (size_t i = 0; i < dataset.size(); ++i) {
    // Every source on this image first: an image on which one source fails is left out of
    // every source's figures (so that they stay over the same images) and named.
    std::vector<LineEvalImage> rows;
    try {
      const cv::Mat grey = ReadGrey(dataset[i].image_path);
      for (size_t k = 0; k < n_sources; ++k) {
        LineSourceOptions o = options.source_options;
        o.source = options.sources[k];
        std::vector<LineSegment> detected;
        std::vector<double> ms;
        for (int r = 0; r < options.repeats; ++r) {
          const Clock::time_point t0 = Clock::now();
          std::vector<LineSegment> lines = DetectLines(grey, o);
          ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
          if (r == 0) detected = std::move(lines);
        }
        rows.push_back({dataset[i].name, o.source,
                        ScoreLines(dataset[i].lines, detected, options.match), Median(ms)});
      }
    } catch (const std::exception& e) {
      const std::string path = dataset[i].image_path.string();
      const std::string what = e.what();
      result.failures.push_back(what.find(path) == std::string::npos ? path + ": " + what
                                                                      : what);
      rows.clear();
    }
    for (size_t k = 0; k < rows.size(); ++k) {
      result.sources[k].total += rows[k].scores;
      recall_sum[k] += rows[k].scores.Recall();
      precision_sum[k] += rows[k].scores.Precision();
      image_ms[k].push_back(rows[k].ms);
      result.images.push_back(std::move(rows[k]));
    }
    scored += !rows.empty();
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(dataset.size()));
  }
  result.image_count = scored;
  for (size_t k = 0; k < n_sources; ++k) {
    const double n = std::max(1, scored);
    result.sources[k].mean_image_recall = recall_sum[k] / n;
    result.sources[k].mean_image_precision = precision_sum[k] / n;
    result.sources[k].timing = SummarizeTimings(image_ms[k]);
  }
  return result;
}

std::string FormatLineEvalTable(const LineEvalResult& result) {
  std::ostringstream out;
  char row[256];
  std::snprintf(row, sizeof(row), "%-10s %7s %9s %7s %9s %9s %9s %8s\n", "source", "recall",
                "precision", "F", "median_ms", "p10_ms", "p90_ms", "segments");
  out << row;
  for (const LineEvalSource& s : result.sources) {
    std::snprintf(row, sizeof(row), "%-10s %7.3f %9.3f %7.3f %9.2f %9.2f %9.2f %8d\n",
                  s.source.c_str(), s.total.Recall(), s.total.Precision(), s.total.F(),
                  s.timing.median_ms, s.timing.p10_ms, s.timing.p90_ms,
                  s.total.detected_segments);
    out << row;
  }
  out << "(" << result.image_count
      << " images; recall/precision/F length-weighted over the dataset; ms: median over "
         "images of the detector call)\n";
  return out.str();
}

Json LineEvalToJson(const LineEvalResult& result, const LineEvalOptions& options,
                    const std::string& dataset) {
  Json j;
  j["schema"] = "lineseg.line_eval/1";
  j["dataset"] = dataset;
  j["images"] = result.image_count;
  j["failed"] = result.failures;
  j["match"] = {{"max_distance_px", options.match.max_distance_px},
                {"max_angle_deg", options.match.max_angle_deg}};
  j["repeats"] = options.repeats;
  j["source_options"] = ToJson(options.source_options);
  j["source_options"].erase("source");
  // The paper's stages 1-5 and ISSA, in the JSON of `lineseg segment --params`.
  PaperSegmenterOptions paper;
  paper.lines = options.source_options.paper;
  const Json paper_json = OptionsToJson(paper);
  for (const char* stage : {"preprocess", "edges", "thinning", "chains", "fit"}) {
    j["source_options"]["paper"][stage] = paper_json.at(stage);
  }
  j["source_options"]["issa"] = ToJson(options.source_options.issa);
  Json sources = Json::array();
  for (const LineEvalSource& s : result.sources) {
    Json e = ScoresToJson(s.total);
    e["source"] = s.source;
    e["mean_image_recall"] = RoundTo(s.mean_image_recall, 6);
    e["mean_image_precision"] = RoundTo(s.mean_image_precision, 6);
    e["timing_ms"] = {{"median", RoundTo(s.timing.median_ms, 3)},
                      {"p10", RoundTo(s.timing.p10_ms, 3)},
                      {"p90", RoundTo(s.timing.p90_ms, 3)},
                      {"min", RoundTo(s.timing.min_ms, 3)},
                      {"max", RoundTo(s.timing.max_ms, 3)}};
    e["fps"] = RoundTo(s.timing.fps, 2);
    sources.push_back(std::move(e));
  }
  j["sources"] = std::move(sources);
  Json images = Json::array();
  for (const LineEvalImage& i : result.images) {
    Json e = ScoresToJson(i.scores);
    e["image"] = i.image;
    e["source"] = i.source;
    e["ms"] = RoundTo(i.ms, 3);
    images.push_back(std::move(e));
  }
  j["per_image"] = std::move(images);
  return j;
}

std::string LineEvalToCsv(const LineEvalResult& result) {
  std::ostringstream out;
  out << "image,source,recall,precision,f,ms,gt_segments,detected_segments,gt_length_px,"
         "detected_length_px\n";
  char row[512];
  auto write = [&](const std::string& image, const std::string& source, const LineScores& s,
                   double ms) {
    std::snprintf(row, sizeof(row), "%s,%s,%.6f,%.6f,%.6f,%.3f,%d,%d,%.3f,%.3f\n",
                  image.c_str(), source.c_str(), s.Recall(), s.Precision(), s.F(), ms,
                  s.gt_segments, s.detected_segments, s.gt_length, s.detected_length);
    out << row;
  };
  for (const LineEvalImage& i : result.images) write(i.image, i.source, i.scores, i.ms);
  for (const LineEvalSource& s : result.sources) {
    write("ALL", s.source, s.total, s.timing.median_ms);
  }
  return out.str();
}

}  // namespace lineseg
