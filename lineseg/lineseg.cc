#include "lineseg/lineseg.h"

#include "core/json_io.h"
#include "core/polygon_ops.h"

namespace lineseg {

void SetOption(const std::string& name, const std::string& value, SegmenterOptions* options) {
  ApplyOptionAssignment(name + "=" + value, options);
}

SegmenterOptions LoadSegmenterOptions(const std::filesystem::path& path,
                                      const SegmenterOptions& defaults) {
  SegmenterOptions options = defaults;
  nlohmann::json j = ReadJsonFile(path);
  // A whole lineseg.segmentation/1 file: its "params" block.
  if (j.is_object() && j.contains("params") && j["params"].is_object()) j = j["params"];
  // The "run" section of a params block records how the run was made, not an option.
  if (j.is_object()) j.erase("run");
  ApplyOptionsJson(j, path.string(), &options);
  return options;
}

void SaveSegmenterOptions(const std::filesystem::path& path, const PaperSegmenterOptions& options) {
  WriteJsonFile(path, OptionsToJson(options));
}

std::vector<LineSegment> DetectLines(const cv::Mat& image, const SegmenterOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (image.empty()) throw Error("DetectLines: empty image");
  double scale = 1.0;
  const cv::Mat processed = LimitImageSize(image, options.max_megapixels, &scale);
  Segmentation s;
  s.lines = DetectPaperLinesInImage(processed, options.lines).segments;
  ScaleToInput(processed.size(), image.cols, image.rows, &s);
  return s.lines;
}

cv::Mat LabelImage(const Segmentation& segmentation) {
  cv::Mat labels(segmentation.height, segmentation.width, CV_32S, cv::Scalar(-1));
  for (const Region& r : segmentation.regions) {
    RasterizeMultiPolygon(r.polygons, r.id, &labels);
  }
  return labels;
}

}  // namespace lineseg
