// lineseg segment PATH... --out DIR [--params FILE.json] [--set section.option=value]...
//                 [--overlay] [--labels] [--format json|geojson|json,geojson]
//                 [--stages] [--method lineseg|paper|issa|felzenszwalb|meanshift|lines:SRC]
//                 [--lines paper|issa|lsd|edlines|fld|houghp] [--lines-only]
//                 [--jobs N] [--max-side N | --size WxH] [--camera fx,fy,cx,cy] [--quiet]
// PATH: image files, folders (recursive) and @list files (cli/image_inputs.h, which also
// names the outputs: NAME is the input's path relative to the inputs' common root, without
// extension). Runs the method on each image and writes DIR/NAME.json
// (lineseg.segmentation/2), with --format geojson DIR/NAME.geojson, with --overlay
// DIR/NAME.overlay.png, with --labels DIR/NAME.labels.png (segmenter/pipeline/
// segmentation_export.h) and with --stages the Fig. 6 panels DIR/NAME.<panel>.png.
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
#include "cli/image_inputs.h"
#include "cli/option_grammar.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/progress.h"
#include "segmenter/pipeline/options_io.h"
#include "segmenter/pipeline/panels.h"
#include "segmenter/pipeline/pipeline.h"
#include "segmenter/pipeline/segmentation_export.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg::cli {

namespace {

namespace fs = std::filesystem;

struct SegmentArgs {
  std::vector<std::string> paths;      // files, folders, @lists
  std::vector<ImageInput> images;      // what they expand to
  std::string out_dir;
  MethodOptionFlags option_flags;      // --params, --set (cli/option_grammar.h)
  bool stages = false, lines_only = false;
  bool overlay = false, labels = false, quiet = false;
  std::string format = "json";
  bool write_json = true, write_geojson = false;
  uint64_t seed = 6;
  std::string method = "lineseg", lines;
  int jobs = 1;      // images processed at once
  int max_side = 0;  // longer side limit [px] before segmenting (0: none)
  std::string size;  // --size WxH: the size segmented (empty or native: the input's)
  std::string camera;  // "fx,fy,cx,cy" or empty
};

// The flags of `lineseg segment` into `args`.
void AddSegmentFlags(CLI::App* app, SegmentArgs* args) {
  app->add_option("paths", args->paths,
                  "images (any format OpenImageIO reads), folders (every image below, "
                  "sorted) and @LIST files (one path a line)");
  app->add_option("--out", args->out_dir,
                  "output folder; each input's path relative to the inputs' common folder is "
                  "kept under it (DIR/NAME.json)");
  AddMethodOptionFlags(app, &args->option_flags);
  app->add_flag("--overlay", args->overlay,
                "also write DIR/NAME.overlay.png: the image with the regions tinted (by class "
                "when classified) and outlined, the lines in red");
  app->add_flag("--labels", args->labels,
                "also write DIR/NAME.labels.png: 16-bit, pixel = region id + 1 (the JSON's "
                "\"id\" + 1), 0 where no region covers the pixel centre");
  app->add_option("--format", args->format,
                  "json (lineseg.segmentation/2, the default), geojson (DIR/NAME.geojson: a "
                  "FeatureCollection, one Polygon per region polygon, y-down pixel "
                  "coordinates), or json,geojson for both")
      ->capture_default_str();
  app->add_flag("--quiet", args->quiet, "no progress line on the terminal");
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
  app->add_option("--size", args->size,
                  "resize every image to WxH (cv::INTER_AREA down, cv::INTER_LINEAR up; each "
                  "axis by its own factor) before segmenting; output in input coordinates "
                  "(native: no resize)")
      ->excludes("--max-side");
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
  ApplyMethodOptionFlags(args.option_flags, "segment", &options);
  if (!args.camera.empty()) ApplyCameraFlag(args.camera, &options.paper.manhattan);
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  return options;
}

// --format json|geojson|json,geojson into args. Throws Error naming the value.
void ParseFormat(SegmentArgs* args) {
  args->write_json = args->write_geojson = false;
  for (const std::string& f : SplitCommas(args->format)) {
    if (f == "json") args->write_json = true;
    else if (f == "geojson") args->write_geojson = true;
    else throw Error("--format " + args->format + ": '" + f + "' is not one of json, geojson");
  }
  if (!args->write_json && !args->write_geojson) {
    throw Error("--format '" + args->format + "': expected json, geojson or json,geojson");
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

// The image the method sees: `input` resized by --size or --max-side (said on stderr), or
// `input` itself.
cv::Mat ImageToSegment(const cv::Mat& input, const std::string& image_path,
                       const SegmentArgs& args, ImageMessages* messages) {
  const cv::Size size = ParseSizeFlag(args.size.empty() ? "native" : args.size);
  if (!size.empty()) {
    if (size == input.size()) return input;
    const bool down = size.width <= input.cols && size.height <= input.rows;
    cv::Mat image;
    cv::resize(input, image, size, 0, 0, down ? cv::INTER_AREA : cv::INTER_LINEAR);
    messages->err += Format(
        "lineseg segment: %s is %dx%d, resized to %dx%d (--size); output in input "
        "coordinates\n",
        image_path.c_str(), input.cols, input.rows, image.cols, image.rows);
    return image;
  }
  if (args.max_side <= 0 || std::max(input.cols, input.rows) <= args.max_side) return input;
  const double scale = static_cast<double>(args.max_side) / std::max(input.cols, input.rows);
  cv::Mat image;
  cv::resize(input, image,
             cv::Size(std::max(1, static_cast<int>(std::lround(input.cols * scale))),
                      std::max(1, static_cast<int>(std::lround(input.rows * scale)))),
             0, 0, cv::INTER_AREA);
  messages->err += Format(
      "lineseg segment: %s is %dx%d, downscaled to %dx%d (--max-side %d); output in input "
      "coordinates\n",
      image_path.c_str(), input.cols, input.rows, image.cols, image.rows, args.max_side);
  return image;
}

void SegmentOneImage(const ImageInput& image_input, const SegmentArgs& args,
                     const MethodOptions& method_options, bool paper_stages,
                     ImageMessages* messages) {
  const PaperSegmenterOptions& options = method_options.paper;
  const std::string image_path = image_input.path.string();
  if (!image_input.error.empty()) throw Error(image_input.error);
  const cv::Mat input = ReadImage(image_input.path);
  if (input.empty() || input.cols == 0 || input.rows == 0) {
    throw Error(image_path + ": empty image");
  }
  const cv::Mat image = ImageToSegment(input, image_path, args, messages);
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
  if (image.size() != input.size()) ScaleToInput(image.size(), input.cols, input.rows, &s);
  s.method = method_options.Entry()->name;
  s.image = fs::path(image_path).filename().string();
  // DIR/NAME.*: the views first, the JSON last (its presence means the image is complete).
  const std::string base = (fs::path(args.out_dir) / image_input.output).string();
  fs::create_directories(fs::path(base).parent_path());
  if (args.stages) {
    for (const auto& [name, panel] : RenderStagePanels(debug, args.seed)) {
      WriteImage(base + "." + name + ".png", panel);
    }
  }
  if (args.overlay) WriteImage(base + ".overlay.png", DrawOverlay(input, s));
  if (args.labels) WriteImage(base + ".labels.png", RegionIdImage(s));
  if (args.write_geojson) WriteJsonFile(base + ".geojson", SegmentationToGeoJson(s));
  if (args.write_json) WriteSegmentation(base + ".json", s);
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
      "Segment images into objects (walls, doors, floor, ...) with a line-and-polygon method "
      "(default lineseg, the improved one; --method paper for the paper's). PATH: image files, "
      "folders (recursive, sorted) and @LIST files. Writes OUT/NAME.json "
      "(lineseg.segmentation/2) per image, NAME being the input's path relative to the "
      "inputs' common folder without extension (frames/a/image.png -> OUT/a/image.json).\n"
      "Options: --params FILE and --set [method:]section.option=value, the same in segment, "
      "eval, bench, report and golden; --list-params lists them."};
  app.name("lineseg segment");
  SegmentArgs args;
  AddSegmentFlags(&app, &args);
  CLI11_PARSE(app, argc, argv);
  if (args.paths.empty()) {
    throw Error("no input images (lineseg segment IMAGE|FOLDER|@LIST... --out DIR)");
  }
  if (args.out_dir.empty()) {
    throw Error(app.count("--out") > 0 ? "--out '': the output folder name is empty"
                                       : "--out is required");
  }

  ParseFormat(&args);
  if (!args.size.empty()) ParseSizeFlag(args.size);  // a bad --size fails before any image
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
  args.images = ExpandImageInputs(args.paths, args.out_dir);
  EnsureWritableDirectory(args.out_dir);

  // --jobs N: N workers take the images in turn; each image runs on one thread (OpenCV's
  // own threads off), so its output is that of --jobs 1. With --jobs > 1 the messages print
  // in input order once every image is done.
  const int num_images = static_cast<int>(args.images.size());
  const int jobs = std::min(args.jobs, num_images);
  if (jobs > 1) cv::setNumThreads(1);
  std::vector<ImageMessages> messages(num_images);
  std::vector<char> failed(num_images, 0);
  Progress progress("image", num_images, num_images > 1 && !args.quiet && ProgressWanted());
  auto run_one = [&](int i) {
    const std::string name = args.images[i].path.string();
    try {
      SegmentOneImage(args.images[i], args, method_options, paper_stages, &messages[i]);
    } catch (const std::exception& e) {
      // Whatever its type (ours, OpenCV's assertions, bad_alloc): this image fails, named,
      // and the batch goes on.
      failed[i] = 1;
      messages[i].err +=
          Format("lineseg segment: error: %s\n", NameInMessage(name, e.what()).c_str());
    } catch (...) {
      failed[i] = 1;
      messages[i].err += Format("lineseg segment: error: %s: unknown failure\n", name.c_str());
    }
    progress.Step(args.images[i].output.string());
  };
  int failures = 0;
  auto print = [&](int i) {
    progress.Print(stdout, messages[i].out);
    progress.Print(stderr, messages[i].err);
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
    progress.Finish();
    for (int i = 0; i < num_images; ++i) print(i);
  }
  progress.Finish();
  if (failures > 0) {
    std::fprintf(stderr, "lineseg segment: %d of %zu images failed\n", failures,
                 args.images.size());
    return 1;
  }
  return 0;
}

}  // namespace lineseg::cli
