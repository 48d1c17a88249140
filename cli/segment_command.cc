// lineseg segment IMAGE... --out DIR [--params FILE.json] [--set section.option=value]...
//                 [--stages] [--method paper|issa|felzenszwalb|meanshift]
//                 [--lines paper|issa|lsd|edlines|fld|houghp] [--lines-only]
//                 [--jobs N] [--max-side N] [--camera fx,fy,cx,cy]
// Runs the paper's pipeline on each image and writes DIR/<stem>.json
// (lineseg.segmentation/1) and, with --stages, the Fig. 6 panels DIR/<stem>.<panel>.png.
#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <thread>

#include "baselines/registry/baseline_params.h"
#include "baselines/registry/registry.h"
#include "cli/commands.h"
#include "cli/flags.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "segmenter/pipeline/options_io.h"
#include "segmenter/pipeline/panels.h"
#include "segmenter/pipeline/pipeline.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg::cli {

namespace {

namespace fs = std::filesystem;

struct SegmentArgs {
  std::vector<std::string> images;
  std::string out_dir, params_file;
  std::vector<std::string> assignments;
  bool stages = false, list_params = false, lines_only = false;
  uint64_t seed = 6;
  std::string method = "lineseg", lines;
  int jobs = 1;      // images processed at once
  int max_side = 0;  // longer side limit [px] before segmenting (0: none)
  std::string camera;  // "fx,fy,cx,cy" or empty
};

// The flags of `lineseg segment` into `args`.
void AddSegmentFlags(CLI::App* app, SegmentArgs* args) {
  app->add_option("images", args->images, "input images (any format OpenImageIO reads)");
  app->add_option("--out", args->out_dir, "output folder");
  app->add_flag("--list-params", args->list_params,
                "print every option (path, type, default, range, meaning) and exit");
  app->add_option("--params", args->params_file,
                  "JSON file of options, {\"section\": {\"option\": value}} (see "
                  "segmenter/README.md; the params block of an output JSON works too)");
  app->add_option("--set", args->assignments, "override one option: section.option=value")
      ->take_all();
  app->add_flag("--stages", args->stages, "also write the Fig. 6 panels as PNG");
  AddSeedOption(app, &args->seed, "seed of the panels' random colours");
  // The method registry (baselines/registry/registry.h).
  app->add_option("--method", args->method,
                  "one of " + MethodNameList(", ") + " (default lineseg, the improved method; "
                  "paper is the paper's own; `lineseg methods` describes each)");
  app->add_option("--lines", args->lines,
                  "line source of a lines method: " + LineSourceNameList(", ") +
                      " (default: the method's own)");
  app->add_option("--camera", args->camera,
                  "intrinsics fx,fy,cx,cy in pixels for the Manhattan frame (the same as "
                  "--set manhattan.fx=... or a \"manhattan\" params section; default: "
                  "unknown, the focal length estimated or a 60 deg field of view)");
  app->add_flag("--lines-only", args->lines_only,
                "stop after the line stage: write the lines and their timing, no regions");
  app->add_option("--jobs", args->jobs,
                  "images processed in parallel, each on one thread (outputs identical to "
                  "--jobs 1 but for timing_ms)")
      ->check(CLI::Range(1, 256));
  app->add_option("--max-side", args->max_side,
                  "downscale (cv::INTER_AREA) so that the longer side is at most N px before "
                  "segmenting; output in input coordinates (0: no limit but "
                  "pipeline.max_megapixels)")
      ->check(CLI::Range(0, 100000));
}

// --camera fx,fy,cx,cy into the Manhattan options. Throws Error naming the flag and the bad
// part (the principal point against the image is checked per image).
void ApplyCameraFlag(const std::string& text, ManhattanOptions* options) {
  std::vector<double> values;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size() || !std::isfinite(v)) {
      throw Error("--camera \"" + text + "\": \"" + part +
                  "\" is not a number (expected fx,fy,cx,cy in pixels)");
    }
    values.push_back(v);
    start = comma + 1;
  }
  if (values.size() != 4) {
    throw Error("--camera \"" + text + "\": expected four numbers fx,fy,cx,cy, got " +
                std::to_string(values.size()));
  }
  const char* names[] = {"fx", "fy"};
  for (int i = 0; i < 2; ++i) {
    if (!(values[i] > 0)) {
      throw Error("--camera \"" + text + "\": focal length " + names[i] + " = " + std::to_string(values[i]) + " must be positive");
    }
  }
  options->fx = values[0];
  options->fy = values[1];
  options->cx = values[2];
  options->cy = values[3];
}

// The method's options with --lines, --params and --set applied, checked. Throws Error.
MethodOptions ResolveMethodOptions(const SegmentArgs& args) {
  MethodOptions options = MethodOptionsFor(args.method);
  if (!args.lines.empty()) options.lines = args.lines;
  options.lines_only = args.lines_only;
  if (!args.params_file.empty()) {
    ApplyMethodOptionsJson(ReadJsonFile(args.params_file), args.params_file, &options);
  }
  for (const std::string& a : args.assignments) ApplyMethodOptionAssignment(a, &options);
  if (!args.camera.empty()) ApplyCameraFlag(args.camera, &options.paper.manhattan);
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  return options;
}

// Two inputs with one stem would overwrite each other's output: refused before any work.
void CheckDistinctStems(const std::vector<std::string>& images) {
  std::map<std::string, std::string> stems;
  for (const std::string& image : images) {
    const std::string stem = fs::path(image).stem().string();
    auto [it, inserted] = stems.emplace(stem, image);
    if (!inserted) {
      throw Error("inputs " + it->second + " and " + image + " would both write " + stem +
                  ".json; rename one or run them separately");
    }
  }
}

// Segments one image and writes its panels (with --stages) and then its JSON, whose presence
// means the image is complete. `paper_stages`: the method runs the paper's stages 1-10
// (SegmentImage, which can return the panels' intermediates). Throws Error.
// What one image printed: stdout and stderr text, printed in input order.
struct ImageMessages {
  std::string out, err;
};

std::string Format(const char* format, auto... values) {
  char buffer[2048];
  std::snprintf(buffer, sizeof(buffer), format, values...);
  return buffer;
}

void SegmentOneImage(const std::string& image_path, const SegmentArgs& args,
                     const MethodOptions& method_options, bool paper_stages,
                     ImageMessages* messages) {
  const PaperSegmenterOptions& options = method_options.paper;
  const cv::Mat input = ReadImage(image_path);
  if (input.empty() || input.cols == 0 || input.rows == 0) {
    throw Error(image_path + ": empty image");
  }
  // --max-side: the image the method sees, and the factor back to the input.
  cv::Mat image = input;
  double side_scale = 1.0;
  if (args.max_side > 0 && std::max(input.cols, input.rows) > args.max_side) {
    side_scale = static_cast<double>(args.max_side) / std::max(input.cols, input.rows);
    cv::resize(input, image,
               cv::Size(std::max(1, static_cast<int>(std::lround(input.cols * side_scale))),
                        std::max(1, static_cast<int>(std::lround(input.rows * side_scale)))),
               0, 0, cv::INTER_AREA);
    side_scale = static_cast<double>(image.cols) / input.cols;
    messages->err += Format(
        "lineseg segment: %s is %dx%d, downscaled to %dx%d (--max-side %d); output in input "
        "coordinates\n",
        image_path.c_str(), input.cols, input.rows, image.cols, image.rows, args.max_side);
  }
  const double megapixels = image.cols * static_cast<double>(image.rows) / 1e6;
  if (megapixels > options.max_megapixels) {
    messages->err += Format(
        "lineseg segment: %s is %.1f MP, downscaled to %.1f MP (pipeline.max_megapixels); "
        "output in input coordinates\n",
        image_path.c_str(), megapixels, options.max_megapixels);
  }
  SegmentationDebug debug;
  Segmentation s = paper_stages ? SegmentImage(image, options, args.stages ? &debug : nullptr)
                                : SegmentImageWithMethod(image, method_options);
  if (side_scale != 1.0) ScaleToInput(image.size(), input.cols, input.rows, &s);
  s.method = method_options.Entry()->name;
  s.image = fs::path(image_path).filename().string();
  const fs::path stem = fs::path(image_path).stem();
  if (args.stages) {
    for (const auto& [name, panel] : RenderStagePanels(debug, args.seed)) {
      WriteImage(fs::path(args.out_dir) / (stem.string() + "." + name + ".png"), panel);
    }
  }
  WriteSegmentation(fs::path(args.out_dir) / (stem.string() + ".json"), s);
  messages->out += Format("%s: %zu lines, %zu regions, %.2f ms\n", image_path.c_str(),
                          s.lines.size(), s.regions.size(), s.timing_ms.total);
  if (!s.manhattan_warning.empty()) {
    messages->err += Format("lineseg segment: warning: %s: Manhattan frame: %s\n",
                            image_path.c_str(), s.manhattan_warning.c_str());
  }
  if (!s.validation_error.empty()) {
    messages->err += Format("lineseg segment: warning: %s: arrangement check: %s\n",
                            image_path.c_str(), s.validation_error.c_str());
  }
  if (!s.partition_warning.empty()) {
    messages->err += Format("lineseg segment: warning: %s: %s\n", image_path.c_str(),
                            s.partition_warning.c_str());
  }
}

}  // namespace

int RunSegment(int argc, char** argv) {
  CLI::App app{
      "Segment images into objects (walls, doors, floor, ...) with the paper's line-and-polygon "
      "method. Writes OUT/<stem>.json (lineseg.segmentation/1) per image."};
  app.name("lineseg segment");
  SegmentArgs args;
  AddSegmentFlags(&app, &args);
  CLI11_PARSE(app, argc, argv);
  if (args.list_params) {
    std::vector<OptionSpec> specs = SegmenterOptionSpecs();
    for (const OptionSpec& s : BaselineOptionSpecs()) specs.push_back(s);
    std::fputs(FormatOptionList(specs).c_str(), stdout);
    return 0;
  }
  if (args.images.empty()) throw Error("no input images (lineseg segment IMAGE... --out DIR)");
  if (args.out_dir.empty()) {
    throw Error(app.count("--out") > 0 ? "--out '': the output folder name is empty"
                                       : "--out is required");
  }

  const MethodOptions method_options = ResolveMethodOptions(args);
  // The paper's stages 1-10 (the paper method and its improved preset): SegmentImage, which
  // can also return the intermediates the Fig. 6 panels draw.
  const MethodEntry* entry = method_options.Entry();
  const bool paper_stages =
      entry->HasLines() && entry->lines == "paper" && !method_options.lines_only;
  if (args.stages && !paper_stages) {
    throw Error("--stages draws the panels of the paper's stages; it is not available with "
                "--method " + method_options.method + " --lines " + method_options.lines +
                (method_options.lines_only ? " --lines-only" : ""));
  }
  EnsureWritableDirectory(args.out_dir);
  CheckDistinctStems(args.images);

  // --jobs N: N workers take the images in turn; each image runs on one thread (OpenCV's
  // own threads off), so its output is that of --jobs 1. With --jobs > 1 the messages print
  // in input order once every image is done.
  const int num_images = static_cast<int>(args.images.size());
  const int jobs = std::min(args.jobs, num_images);
  if (jobs > 1) cv::setNumThreads(1);
  std::vector<ImageMessages> messages(num_images);
  std::vector<char> failed(num_images, 0);
  auto run_one = [&](int i) {
    try {
      SegmentOneImage(args.images[i], args, method_options, paper_stages, &messages[i]);
    } catch (const std::exception& e) {
      // Whatever its type (ours, OpenCV's assertions, bad_alloc): this image fails, named,
      // and the batch goes on.
      failed[i] = 1;
      messages[i].err +=
          Format("lineseg segment: error: %s\n", NameInMessage(args.images[i], e.what()).c_str());
    } catch (...) {
      failed[i] = 1;
      messages[i].err +=
          Format("lineseg segment: error: %s: unknown failure\n", args.images[i].c_str());
    }
  };
  int failures = 0;
  auto print = [&](int i) {
    std::fputs(messages[i].out.c_str(), stdout);
    std::fflush(stdout);
    std::fputs(messages[i].err.c_str(), stderr);
    failures += failed[i];
  };
  if (jobs <= 1) {
    for (int i = 0; i < num_images; ++i) {
      run_one(i);
      print(i);
    }
  } else {
    std::atomic<int> next{0};
    std::vector<std::thread> workers;
    for (int w = 0; w < jobs; ++w) {
      workers.emplace_back([&] {
        for (int i = next++; i < num_images; i = next++) run_one(i);
      });
    }
    for (std::thread& t : workers) t.join();
    for (int i = 0; i < num_images; ++i) print(i);
  }
  if (failures > 0) {
    std::fprintf(stderr, "lineseg segment: %d of %zu images failed\n", failures,
                 args.images.size());
    return 1;
  }
  return 0;
}

}  // namespace lineseg::cli
