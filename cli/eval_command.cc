// lineseg eval: scores methods against ground truth.
//   lineseg eval lines --dataset DIR --lines lsd,edlines,fld,houghp [--out DIR]
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/json_io.h"
#include "eval/datasets/line_dataset.h"
#include "eval/lines/line_eval.h"

namespace lineseg::cli {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> SplitCommas(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    const std::string item =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

int RunEvalLines(const std::string& dataset_dir, const std::string& sources,
                 const std::string& out_dir, const LineEvalOptions& base, bool quiet) {
  LineEvalOptions options = base;
  options.sources = SplitCommas(sources);
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (!out_dir.empty()) EnsureWritableDirectory(out_dir);
  const std::vector<LineDatasetImage> dataset = ReadLineDataset(dataset_dir);
  // One thread: timings compare detectors, not how well each one parallelises.
  cv::setNumThreads(1);
  const bool show_progress = !quiet && isatty(fileno(stderr)) && !std::getenv("CI");
  const LineEvalResult result =
      EvaluateLineSources(dataset, options, [&](int done, int total) {
        if (show_progress) std::fprintf(stderr, "\r  image %d/%d", done, total);
        if (show_progress && done == total) std::fprintf(stderr, "\n");
      });
  std::printf("%s", FormatLineEvalTable(result).c_str());
  if (!out_dir.empty()) {
    WriteJsonFile(fs::path(out_dir) / "lines_results.json",
                  LineEvalToJson(result, options, fs::absolute(dataset_dir).string()));
    WriteFileAtomic(fs::path(out_dir) / "lines_results.csv", LineEvalToCsv(result));
    std::printf("wrote %s and %s\n", (fs::path(out_dir) / "lines_results.json").c_str(),
                (fs::path(out_dir) / "lines_results.csv").c_str());
  }
  return 0;
}

}  // namespace

int RunEval(int argc, char** argv) {
  CLI::App app{"Score methods against ground truth."};
  app.name("lineseg eval");
  app.require_subcommand(1);

  CLI::App* lines = app.add_subcommand(
      "lines",
      "Score line detection on a folder of NAME.jpg + NAME.lines (York Urban style): "
      "recall, precision and F by length-based coverage, and ms per image, for each line "
      "source in one run, single thread.");
  std::string dataset_dir, sources = "paper,lsd,edlines,fld,houghp", out_dir;
  LineEvalOptions options;
  bool quiet = false;
  std::string valid;
  for (const std::string& n : LineSourceNames()) valid += (valid.empty() ? "" : ",") + n;
  lines->add_option("--dataset", dataset_dir, "dataset folder (NAME.jpg + NAME.lines)")
      ->required();
  lines->add_option("--lines", sources, "comma-separated line sources (" + valid + ")")
      ->capture_default_str();
  lines->add_option("--out", out_dir, "write lines_results.json and lines_results.csv here");
  lines->add_option("--repeats", options.repeats, "detector calls per image for timing (median)")
      ->capture_default_str();
  lines->add_option("--max-distance", options.match.max_distance_px,
                    "coverage distance tolerance, px")
      ->capture_default_str();
  lines->add_option("--max-angle", options.match.max_angle_deg,
                    "coverage direction tolerance, degrees")
      ->capture_default_str();
  lines->add_flag("--quiet", quiet, "no progress on the terminal");

  CLI11_PARSE(app, argc, argv);
  if (lines->parsed()) return RunEvalLines(dataset_dir, sources, out_dir, options, quiet);
  return 2;
}

}  // namespace lineseg::cli
