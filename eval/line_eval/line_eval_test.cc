#include "eval/line_eval/line_eval.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/image_io.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

// Two images with a bright rectangle each and their four sides as ground truth: every
// source must recover them (the sides lie on pixel boundaries, 0.5 px from the edge
// pixels that EDLines/FLD/HoughP return, well inside the 2 px tolerance).
fs::path WriteRectangleDataset() {
  const fs::path dir = fs::path(LINESEG_BINARY_DIR) / "test_tmp" / "line_eval_rectangles";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int rects[2][4] = {{100, 80, 199, 159}, {40, 30, 260, 200}};
  for (int k = 0; k < 2; ++k) {
    const auto [x0, y0, x1, y1] = rects[k];
    cv::Mat image(240, 320, CV_8UC3, cv::Scalar::all(50));
    image(cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1)).setTo(cv::Scalar::all(200));
    const std::string name = "rect" + std::to_string(k);
    WriteImage(dir / (name + ".png"), image);
    const double l = x0 - 0.5, t = y0 - 0.5, r = x1 + 0.5, b = y1 + 0.5;
    std::ofstream(dir / (name + ".lines")) << l << " " << t << " " << r << " " << t << "\n"
                                           << r << " " << t << " " << r << " " << b << "\n"
                                           << r << " " << b << " " << l << " " << b << "\n"
                                           << l << " " << b << " " << l << " " << t << "\n";
  }
  return dir;
}

TEST(LineEval, RecoversDrawnRectanglesWithEverySource) {
  LineEvalOptions options;
  options.sources = LineSourceNames();
  options.repeats = 2;
  int calls = 0;
  const LineEvalResult r = EvaluateLineSources(ReadLineDataset(WriteRectangleDataset()), options,
                                               [&](int, int) { ++calls; });
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(r.image_count, 2);
  ASSERT_EQ(r.sources.size(), options.sources.size());
  ASSERT_EQ(r.images.size(), 2 * options.sources.size());
  for (const LineEvalSource& s : r.sources) {
    // Detectors stop a few px short of corners (diagonal gradients): >= 90% of each side.
    EXPECT_GE(s.total.Recall(), 0.9) << s.source;
    // Nothing but the rectangles is in the images.
    EXPECT_GE(s.total.Precision(), 0.95) << s.source;
    EXPECT_EQ(s.timing.count, 2);
    EXPECT_EQ(s.total.gt_segments, 8);
  }
  const Json j = LineEvalToJson(r, options, "rects");
  EXPECT_EQ(j["schema"], "lineseg.line_eval/1");
  EXPECT_EQ(j["sources"].size(), options.sources.size());
  EXPECT_EQ(j["per_image"].size(), r.images.size());
  EXPECT_EQ(j["source_options"]["houghp"]["min_length_px"], 20.0);
  const std::string csv = LineEvalToCsv(r);
  const long n = static_cast<long>(options.sources.size());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * n + n);  // header, rows, ALL
  EXPECT_NE(FormatLineEvalTable(r).find("edlines"), std::string::npos);
}

TEST(LineEval, RejectsBadOptions) {
  LineEvalOptions options;
  std::string error;
  EXPECT_FALSE(options.Check(&error));  // no source
  options.sources = {"lsd", "lsd"};
  EXPECT_FALSE(options.Check(&error));
  EXPECT_NE(error.find("twice"), std::string::npos);
  options.sources = {"lsd", "sobel"};
  EXPECT_FALSE(options.Check(&error));
  EXPECT_NE(error.find("'sobel'"), std::string::npos) << error;
  options.sources = {"lsd"};
  options.repeats = 0;
  EXPECT_FALSE(options.Check(&error));
  EXPECT_THROW(EvaluateLineSources({}, options), Error);
}

}  // namespace
}  // namespace lineseg
