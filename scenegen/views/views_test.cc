// Render tests: the analytic ground truth against the GL id mask, on every default scene
// and on random corridors; and the `lineseg render` command's bad-input handling.
#include "scenegen/views/views.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sys/wait.h>

#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/polygon_ops.h"

namespace lineseg::scenegen {
namespace {

namespace fs = std::filesystem;

// GL samples pixel centres exactly like RasterizeMultiPolygon (core/polygon_ops.h), so the
// two masks differ only where float rounding in GL moves an edge across a pixel centre
// (a ~1e-5 px window), at cracks between faces, and at Clipper's 1/1024 px rounding.
// Over an object of >= 200 px a few such pixels keep IoU well above 0.98 (the issue's bar).
constexpr int kMinObjectPx = 200;
constexpr double kMinIoU = 0.98;
// A GT line lies on the mask's boundary: within this distance of each sample there are
// pixels of two different ids (or id 0, or the image border). 1.5 px = one pixel of
// rasterization offset on each side plus the half-pixel sampling grid.
constexpr double kLineRadiusPx = 1.5;
// Clipper rounds polygon vertices to 1/1024 px; a line sample on a polygon edge is within a
// few of those of the rounded edge.
constexpr double kOnPolygonBoundaryPx = 0.01;

Renderer& SharedRenderer() {
  static Renderer renderer;
  return renderer;
}

struct Agreement {
  double worst_iou = 1.0;
  int worst_id = 0;
  int objects_checked = 0;
  int line_samples = 0, line_samples_off = 0, line_samples_sliver = 0;
};

Agreement CheckAgreement(const SceneView& view, const std::string& name) {
  Agreement a;
  const cv::Mat& ids = view.rendered.ids;
  cv::Mat gt_mask(ids.size(), CV_16U, cv::Scalar(0));
  for (const GtObject& o : view.gt.objects) RasterizeMultiPolygon(o.polygons, o.id, &gt_mask);
  std::map<int, int> gl_count, gt_count, both;
  for (int y = 0; y < ids.rows; ++y) {
    for (int x = 0; x < ids.cols; ++x) {
      const int g = ids.at<uint16_t>(y, x), t = gt_mask.at<uint16_t>(y, x);
      ++gl_count[g];
      ++gt_count[t];
      if (g == t) ++both[g];
    }
  }
  std::set<int> all_ids;
  for (const auto& [id, n] : gl_count) all_ids.insert(id);
  for (const auto& [id, n] : gt_count) all_ids.insert(id);
  for (int id : all_ids) {
    if (id == 0) continue;
    const int gl = gl_count[id], gt = gt_count[id], inter = both[id];
    if (std::max(gl, gt) < kMinObjectPx) continue;
    const double iou = static_cast<double>(inter) / (gl + gt - inter);
    ++a.objects_checked;
    EXPECT_GE(iou, kMinIoU) << name << ": object " << id << " GL " << gl << " px, GT " << gt
                            << " px";
    if (iou < a.worst_iou) a.worst_iou = iou, a.worst_id = id;
  }
  const int r = static_cast<int>(std::ceil(kLineRadiusPx));
  // Samples every pixel along each line, skipping kEndSkipPx at both ends: at an endpoint
  // the object beside the line may end in a wedge thinner than a pixel (a far door frame's
  // top corner) that covers no pixel centre at all.
  constexpr double kEndSkipPx = 1.0;
  for (const GtLine& line : view.gt.lines) {
    const double len = line.segment.Length();
    const Vec2 dir = (line.segment.p1 - line.segment.p0) / len;
    for (double t = kEndSkipPx; t <= len - kEndSkipPx; t += 1.0) {
      const Vec2 p = line.segment.p0 + t * dir;
      std::set<int> seen;
      bool border = false;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const int x = static_cast<int>(std::lround(p.x())) + dx;
          const int y = static_cast<int>(std::lround(p.y())) + dy;
          if ((Vec2(x, y) - p).norm() > kLineRadiusPx) continue;
          if (x < 0 || y < 0 || x >= ids.cols || y >= ids.rows) {
            border = true;
            continue;
          }
          seen.insert(ids.at<uint16_t>(y, x));
        }
      }
      ++a.line_samples;
      if (!(border || seen.size() >= 2 || seen.count(0))) {
        // The mask shows one id around the sample: the object on the line's other side is a
        // sliver narrower than a pixel here (a far door frame) that covers no pixel centre.
        // Accept only if the sample lies exactly on the boundary of an analytic polygon of
        // another object (the polygons themselves are checked against the mask above).
        const int only = *seen.begin();
        double best = 1e9;
        for (const GtObject& o : view.gt.objects) {
          if (o.id == only) continue;
          for (const Polygon& poly : o.polygons) {
            std::vector<const Ring*> rings = {&poly.outer};
            for (const Ring& h : poly.holes) rings.push_back(&h);
            for (const Ring* ring : rings) {
              for (size_t i = 0; i < ring->size(); ++i) {
                best = std::min(best, DistancePointToSegment(
                                          p, {(*ring)[i], (*ring)[(i + 1) % ring->size()]}));
              }
            }
          }
        }
        ++a.line_samples_sliver;
        if (best <= kOnPolygonBoundaryPx) continue;
        ++a.line_samples_off;
        ADD_FAILURE() << name << ": " << line.kind << " line sample (" << p.x() << ", " << p.y()
                      << ") sees only id " << *seen.begin();
      }
    }
  }
  EXPECT_EQ(a.line_samples_off, 0) << name << ": GT line samples not on a mask boundary";
  return a;
}

std::vector<fs::path> DefaultSuite() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(LINESEG_SOURCE_DIR) / "scenes")) {
    if (e.path().extension() == ".json") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(MaskAgreement, EveryDefaultScene) {
  double worst = 1.0;
  for (const fs::path& p : DefaultSuite()) {
    const LoadedScene s = LoadSceneFile(p, {});
    const Agreement a = CheckAgreement(RenderSceneView(SharedRenderer(), s.scene), p.stem());
    EXPECT_GT(a.objects_checked, 5) << p;
    worst = std::min(worst, a.worst_iou);
    std::printf("%-16s worst IoU %.4f (id %d) over %d objects; %d line samples (%d by slivers)\n",
                p.stem().c_str(), a.worst_iou, a.worst_id, a.objects_checked, a.line_samples,
                a.line_samples_sliver);
  }
  std::printf("default suite: worst object IoU %.4f\n", worst);
}

TEST(MaskAgreement, RandomCorridors) {
  for (int i = 0; i < 6; ++i) {
    const LoadedScene s = LoadRandomScene(2026, i, {});
    const Agreement a = CheckAgreement(RenderSceneView(SharedRenderer(), s.scene), s.scene.name);
    std::printf("%-16s worst IoU %.4f (id %d) over %d objects; %d line samples (%d by slivers)\n",
                s.scene.name.c_str(), a.worst_iou, a.worst_id, a.objects_checked, a.line_samples,
                a.line_samples_sliver);
  }
}

// ---- lineseg render ------------------------------------------------------------------------

struct CliRun {
  int status;
  std::string output;
};

CliRun RunLineseg(const std::string& args) {
  const std::string cmd = std::string(LINESEG_EXE) + " render " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof(buf), pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

fs::path TestDir(const std::string& name) {
  const fs::path d = fs::path(LINESEG_BINARY_DIR) / "test_tmp" / "render_cli" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void WriteText(const fs::path& p, const std::string& s) { WriteFileAtomic(p, s); }

TEST(RenderCommand, WritesTheFilesOfEachScene) {
  const fs::path d = TestDir("ok");
  const CliRun r = RunLineseg(std::string(LINESEG_SOURCE_DIR) + "/scenes/plain.json --random 1 --seed 5 "
                           "--set lighting.exposure=0.7 --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr("fps"));
  for (const std::string scene : {"plain", "random-s5-000"}) {
    for (const std::string f : {"image.png", "ids.png", "gt.json", "scene.json"}) {
      EXPECT_TRUE(fs::exists(d / "out" / scene / f)) << scene << "/" << f;
    }
    const GroundTruth gt = ReadGroundTruth(d / "out" / scene / "gt.json");
    EXPECT_EQ(gt.width, 384);
    EXPECT_DOUBLE_EQ(gt.lighting["exposure"].get<double>(), 0.7);
    EXPECT_EQ(ReadImage(d / "out" / scene / "ids.png").depth(), CV_16U);
  }
  // No temporary files are left behind.
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

// Each bad input: status 1, a message naming the problem, and no output folder content.
TEST(RenderCommand, BadInputIsExplainedAndWritesNothing) {
  const fs::path d = TestDir("bad");
  WriteText(d / "malformed.json", "{ \"geometry\": { \"width_m\": 2.0,, } }");
  WriteText(d / "unknown.json", R"({"geometry": {"lenght_m": 12}})");
  WriteText(d / "range.json", R"({"lighting": {"exposure": 50}})");
  WriteText(d / "wide_door.json", R"({"geometry": {"doors": [{"wall": "end", "position_m": 0, "width_m": 2.5}]}})");
  WriteText(d / "good.json", "{}");
  WriteText(d / "blocker", "a file where a folder should be");
  const std::string out = " --out " + (d / "out").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(d / "missing.json").string() + out, "missing.json"},
      {(d / "malformed.json").string() + out, "malformed JSON"},
      {(d / "unknown.json").string() + out, "did you mean 'geometry.length_m'"},
      {(d / "range.json").string() + out, "lighting.exposure = 50 is out of range [0.01, 20]"},
      {(d / "wide_door.json").string() + out, "geometry.doors[0] is 2.62 m wide"},
      {(d / "good.json").string() + " --set lighting.exposur=1" + out, "did you mean 'lighting.exposure'"},
      {(d / "good.json").string() + " --out " + (d / "blocker" / "sub").string(), "blocker"},
      {"--random 0" + out, "no scenes"},
  };
  for (const auto& [args, expected] : cases) {
    const CliRun r = RunLineseg(args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.output;
    EXPECT_THAT(r.output, ::testing::HasSubstr(expected)) << args;
    EXPECT_THAT(r.output, ::testing::HasSubstr("lineseg render: error:")) << args;
    EXPECT_FALSE(fs::exists(d / "out")) << args << ": output written";
  }
}

// `--jobs` renders scenes in parallel, one context per worker: the files are byte for byte
// those of one worker (scenes with a sun, lamps, noise and plain random corridors).
TEST(RenderCommand, WorkersWriteTheFilesOfOneWorker) {
  const fs::path d = TestDir("jobs");
  const std::string scenes = std::string(LINESEG_SOURCE_DIR) + "/scenes/sunlight.json " +
                             LINESEG_SOURCE_DIR + "/scenes/plain.json --random 5 --seed 8 ";
  const CliRun one = RunLineseg(scenes + "--jobs 1 --out " + (d / "one").string());
  ASSERT_EQ(one.status, 0) << one.output;
  EXPECT_THAT(one.output, ::testing::HasSubstr("1 worker)"));
  const CliRun three = RunLineseg(scenes + "--jobs 3 --out " + (d / "three").string());
  ASSERT_EQ(three.status, 0) << three.output;
  EXPECT_THAT(three.output, ::testing::HasSubstr("3 workers)"));
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(d / "one")) {
    if (!e.is_regular_file()) continue;
    const fs::path other = d / "three" / fs::relative(e.path(), d / "one");
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(ReadFile(e.path()), ReadFile(other)) << other;
    ++files;
  }
  EXPECT_EQ(files, 7 * 4);
  int files_three = 0;
  for (const auto& e : fs::recursive_directory_iterator(d / "three")) files_three += e.is_regular_file();
  EXPECT_EQ(files_three, files);
}

TEST(RenderCommand, ListFieldsPrintsTheRegistry) {
  const CliRun r = RunLineseg("--list-fields");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, FieldTableMarkdown());
}

}  // namespace
}  // namespace lineseg::scenegen

namespace lineseg::scenegen {
namespace {

// The same scene (and seed) gives byte-identical images and ids, and the same ground truth.
TEST(Determinism, SameSceneSameBytes) {
  for (const LoadedScene& s : {LoadSceneFile(fs::path(LINESEG_SOURCE_DIR) / "scenes" / "sunlight.json", {}),
                               LoadRandomScene(99, 2, {})}) {
    const SceneView a = RenderSceneView(SharedRenderer(), s.scene);
    const SceneView b = RenderSceneView(SharedRenderer(), LoadRandomScene(99, 2, {}).scene.name == s.scene.name
                                                              ? LoadRandomScene(99, 2, {}).scene
                                                              : s.scene);
    EXPECT_EQ(cv::norm(a.rendered.image, b.rendered.image, cv::NORM_INF), 0.0) << s.scene.name;
    EXPECT_EQ(cv::norm(a.rendered.ids, b.rendered.ids, cv::NORM_INF), 0.0) << s.scene.name;
    EXPECT_EQ(GroundTruthToJson(a.gt).dump(), GroundTruthToJson(b.gt).dump()) << s.scene.name;
  }
}

}  // namespace
}  // namespace lineseg::scenegen
