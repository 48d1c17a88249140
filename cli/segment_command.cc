// lineseg segment IMAGE... --out DIR [--params FILE.json] [--set section.option=value]...
//                 [--stages] [--method paper|issa|felzenszwalb|meanshift]
//                 [--lines paper|issa|lsd|edlines|fld|houghp] [--lines-only]
// Runs the paper's pipeline on each image and writes DIR/<stem>.json
// (lineseg.segmentation/1) and, with --stages, the Fig. 6 panels DIR/<stem>.<panel>.png.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <map>

#include "baselines/registry/baseline_params.h"
#include "baselines/registry/registry.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "segmenter/pipeline/options_io.h"
#include "segmenter/pipeline/panels.h"
#include "segmenter/pipeline/pipeline.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg::cli {

int RunSegment(int argc, char** argv) {
  CLI::App app{
      "Segment images into objects (walls, doors, floor, ...) with the paper's line-and-polygon "
      "method. Writes OUT/<stem>.json (lineseg.segmentation/1) per image."};
  app.name("lineseg segment");
  std::vector<std::string> images;
  std::string out_dir, params_file;
  std::vector<std::string> assignments;
  bool stages = false;
  uint64_t seed = 6;
  bool list_params = false;
  app.add_option("images", images, "input images (any format OpenImageIO reads)");
  app.add_option("--out", out_dir, "output folder");
  app.add_flag("--list-params", list_params,
               "print every option (path, type, default, range, meaning) and exit");
  app.add_option("--params", params_file,
                 "JSON file of options, {\"section\": {\"option\": value}} (see "
                 "segmenter/README.md; the params block of an output JSON works too)");
  app.add_option("--set", assignments, "override one option: section.option=value")
      ->take_all();
  app.add_flag("--stages", stages, "also write the Fig. 6 panels as PNG");
  app.add_option("--seed", seed, "seed of the panels' random colours");
  // Baselines (issue 4; baselines/registry/registry.h).
  std::string method = "lineseg", lines;
  bool lines_only = false;
  app.add_option("--method", method,
                 "one of " + MethodNameList(", ") + " (default lineseg, the improved method; "
                 "paper is the paper's own; `lineseg methods` describes each)");
  app.add_option("--lines", lines,
                 "line source of a lines method: " + LineSourceNameList(", ") +
                     " (default: the method's own)");
  app.add_flag("--lines-only", lines_only,
               "stop after the line stage: write the lines and their timing, no regions");
  CLI11_PARSE(app, argc, argv);
  if (list_params) {
    std::vector<OptionSpec> specs = SegmenterOptionSpecs();
    for (const OptionSpec& s : BaselineOptionSpecs()) specs.push_back(s);
    std::fputs(FormatOptionList(specs).c_str(), stdout);
    return 0;
  }
  if (images.empty()) throw Error("no input images (lineseg segment IMAGE... --out DIR)");
  if (out_dir.empty()) throw Error("--out is required");

  MethodOptions method_options = MethodOptionsFor(method);
  if (!lines.empty()) method_options.lines = lines;
  method_options.lines_only = lines_only;

  if (!params_file.empty()) {
    ApplyMethodOptionsJson(ReadJsonFile(params_file), params_file, &method_options);
  }
  for (const std::string& a : assignments) ApplyMethodOptionAssignment(a, &method_options);
  std::string error;
  if (!method_options.Check(&error)) throw Error(error);
  const PaperSegmenterOptions& options = method_options.paper;
  // The paper's stages 1-10 (the paper method and its improved preset): SegmentImage, which
  // can also return the intermediates the Fig. 6 panels draw.
  const MethodEntry* entry = method_options.Entry();
  const bool paper_method =
      entry->HasLines() && entry->lines == "paper" && !method_options.lines_only;
  if (stages && !paper_method) {
    throw Error("--stages draws the panels of the paper's stages; it is not available with "
                "--method " + method_options.method + " --lines " + method_options.lines +
                (method_options.lines_only ? " --lines-only" : ""));
  }
  EnsureWritableDirectory(out_dir);

  // Two inputs with one stem would overwrite each other's output.
  std::map<std::string, std::string> stems;
  for (const std::string& image : images) {
    const std::string stem = std::filesystem::path(image).stem().string();
    auto [it, inserted] = stems.emplace(stem, image);
    if (!inserted) {
      throw Error("inputs " + it->second + " and " + image + " would both write " + stem +
                  ".json; rename one or run them separately");
    }
  }

  int failures = 0;
  for (const std::string& image_path : images) {
    try {
      const cv::Mat image = ReadImage(image_path);
      if (image.empty() || image.cols == 0 || image.rows == 0) {
        throw Error(image_path + ": empty image");
      }
      const double megapixels = image.cols * static_cast<double>(image.rows) / 1e6;
      if (megapixels > options.max_megapixels) {
        std::fprintf(stderr,
                     "lineseg segment: %s is %.1f MP, downscaled to %.1f MP "
                     "(pipeline.max_megapixels); output in input coordinates\n",
                     image_path.c_str(), megapixels, options.max_megapixels);
      }
      SegmentationDebug debug;
      Segmentation s = paper_method ? SegmentImage(image, options, stages ? &debug : nullptr)
                                    : SegmentImageWithMethod(image, method_options);
      s.method = entry->name;
      s.image = std::filesystem::path(image_path).filename().string();
      const std::filesystem::path stem = std::filesystem::path(image_path).stem();
      if (stages) {
        for (const auto& [name, panel] : RenderStagePanels(debug, seed)) {
          WriteImage(std::filesystem::path(out_dir) / (stem.string() + "." + name + ".png"),
                     panel);
        }
      }
      // The JSON last: its presence means the image is complete.
      WriteSegmentation(std::filesystem::path(out_dir) / (stem.string() + ".json"), s);
      std::printf("%s: %zu lines, %zu regions, %.2f ms\n", image_path.c_str(), s.lines.size(),
                  s.regions.size(), s.timing_ms.total);
      if (!s.validation_error.empty()) {
        std::fprintf(stderr, "lineseg segment: warning: %s: arrangement check: %s\n",
                     image_path.c_str(), s.validation_error.c_str());
      }
    } catch (const Error& e) {
      ++failures;
      std::fprintf(stderr, "lineseg segment: error: %s\n", e.what());
    }
  }
  if (failures > 0) {
    std::fprintf(stderr, "lineseg segment: %d of %zu images failed\n", failures, images.size());
    return 1;
  }
  return 0;
}

}  // namespace lineseg::cli
