// The streamed harness (issue 15): records written whole and read back, a torn last line
// ignored, sums reduced, and the results of --jobs 2, of shards merged and of a resumed run
// equal to the plain run's (metrics; timings differ by nature).
#include "eval/suite/stream_eval.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "core/file_io.h"
#include "core/json_io.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using ::testing::HasSubstr;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::path(LINESEG_BINARY_DIR) / "stream_test" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Json Rec(size_t index, const std::string& method, double iou) {
  return {{"schema", kRecordSchema}, {"index", index}, {"method", method},
          {"sums", {{"frames", 1}, {"x", {{"a", iou}, {"m", {1, 2}}}}, {"ms_total", 5.0}}}};
}

TEST(Records, WholeLinesReadBackAndATornLastLineIgnored) {
  const fs::path dir = TempDir("torn");
  const fs::path file = dir / "records.jsonl";
  {
    RecordWriter w(file, true);
    w.Write(Rec(0, "paper", 0.5));
    w.Write(Rec(1, "paper", 0.25));
  }
  const uint64_t whole = fs::file_size(file);
  {
    std::ofstream out(file, std::ios::app);
    out << R"({"schema":"lineseg.record/1","ind)";  // killed while writing
  }
  std::vector<size_t> seen;
  const RecordFileReport r = ForEachRecord(
      file, [&](const Json& j, uint64_t, uint64_t) { seen.push_back(j["index"].get<size_t>()); });
  EXPECT_EQ(seen, (std::vector<size_t>{0, 1}));
  EXPECT_TRUE(r.torn_tail);
  EXPECT_EQ(r.good_bytes, whole);
  // Appending after the cut gives whole lines again.
  fs::resize_file(file, r.good_bytes);
  RecordWriter(file, false).Write(Rec(2, "paper", 1.0));
  seen.clear();
  EXPECT_FALSE(ForEachRecord(file, [&](const Json& j, uint64_t, uint64_t) {
                 seen.push_back(j["index"].get<size_t>());
               }).torn_tail);
  EXPECT_EQ(seen.size(), 3u);
}

TEST(Records, ABadLineBeforeTheLastIsAnErrorNamingTheLine) {
  const fs::path dir = TempDir("bad");
  const fs::path file = dir / "records.jsonl";
  WriteFileAtomic(file, Rec(0, "paper", 0.5).dump() + "\n{ broken\n" + Rec(1, "paper", 0.5).dump() + "\n");
  try {
    ForEachRecord(file, [](const Json&, uint64_t, uint64_t) {});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("records.jsonl:2"));
  }
}

TEST(Records, SummaryAddsEverySummedFieldElementWise) {
  SummaryReducer s({"paper"});
  s.Add(Rec(0, "paper", 0.5));
  s.Add(Rec(1, "paper", 0.25));
  const Json j = s.ToJson();
  EXPECT_EQ(j["paper"]["sums"]["frames"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["paper"]["sums"]["x"]["a"].get<double>(), 0.75);
  EXPECT_EQ(j["paper"]["sums"]["x"]["m"], Json::parse("[2.0, 4.0]"));
}

TEST(Records, ShardsAreADeterministicPartition) {
  EXPECT_EQ(ShardIndices(7, 1, 3), (std::vector<size_t>{1, 4}));
  EXPECT_EQ(ParseShard("2/5"), std::make_pair(2, 5));
  EXPECT_THROW(ParseShard("2/2"), Error);
  EXPECT_THROW(ParseShard("1"), Error);
  EXPECT_THROW(ParseShard("-1/2"), Error);
}

std::vector<FrameSpec> SmallFrames(int n) {
  SuiteSpec suite;
  suite.random_count = n;
  suite.random_seed = 5;
  suite.overrides = {"camera.width=160", "camera.height=120"};
  return SuiteFrames(suite);
}

EvalOptions SmallOptions() {
  EvalOptions o;
  o.methods = {"paper", "felzenszwalb"};
  o.write_segmentations = false;
  return o;
}

// The path of the first difference of two JSON values, "" when equal (a readable failure
// message instead of two whole results files).
std::string FirstDifference(const Json& a, const Json& b, const std::string& where = "") {
  if (a.type() != b.type()) return where + " (" + a.type_name() + " vs " + b.type_name() + ")";
  if (a.is_object()) {
    for (const auto& [k, v] : a.items()) {
      if (!b.contains(k)) return where + "." + k + " (only in the first)";
      const std::string d = FirstDifference(v, b[k], where + "." + k);
      if (!d.empty()) return d;
    }
    for (const auto& [k, v] : b.items())
      if (!a.contains(k)) return where + "." + k + " (only in the second)";
    return "";
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return where + " (" + std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " items)";
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string d = FirstDifference(a[i], b[i], where + "[" + std::to_string(i) + "]");
      if (!d.empty()) return d;
    }
    return "";
  }
  return a == b ? "" : where + " (" + a.dump() + " vs " + b.dump() + ")";
}

// results.json without its timings, which differ from run to run.
Json WithoutTimings(Json j) {
  for (Json& f : j["frames"])
    for (auto& [m, r] : f["methods"].items()) r.erase("timing_ms");
  for (auto& [m, s] : j["summary"].items()) {
    s.erase("ms_total_median");
    s.erase("cpu_ms_total_median");
    s["sums"].erase("ms_total");
    s["sums"].erase("cpu_ms_total");
  }
  return j;
}

Json RunEval(const std::vector<FrameSpec>& frames, const fs::path& out, int jobs, int shard = 0,
         int shards = 1, bool resume = false) {
  StreamedRunOptions ro;
  ro.out_dir = out;
  ro.suite = "test";
  ro.jobs = jobs;
  ro.shard = shard;
  ro.shards = shards;
  ro.resume = resume;
  const StreamedRun r = RunStreamedEvaluation(frames, SmallOptions(), ro);
  WriteResultsFromRecords(r.run, r.indices, {{out / "records.jsonl", out}}, out);
  return ReadJsonFile(out / "results.json");
}

TEST(StreamedRun, JobsTwoShardsAndResumeGiveThePlainRunsResults) {
  const fs::path dir = TempDir("runs");
  const std::vector<FrameSpec> frames = SmallFrames(5);
  const Json plain = WithoutTimings(RunEval(frames, dir / "plain", 1));
  ASSERT_EQ(plain["frames"].size(), 5u);
  EXPECT_EQ(plain["summary"]["paper"]["frames"].get<double>(), 5.0);
  // The summary's class means are the mean over frames of the frames' class means.
  double sum = 0;
  for (const Json& f : plain["frames"]) sum += f["methods"]["paper"]["classes"]["all"]["mean_iou"].get<double>();
  EXPECT_NEAR(plain["summary"]["paper"]["mean_iou"]["all"].get<double>(), sum / 5, 1e-6);
  EXPECT_FALSE(fs::exists(dir / "plain" / "frames")) << "frames are kept only when asked";
  // Records: one line per (frame, method).
  size_t lines = 0;
  ForEachRecord(dir / "plain" / "records.jsonl", [&](const Json&, uint64_t, uint64_t) { ++lines; });
  EXPECT_EQ(lines, 10u);

  EXPECT_EQ(FirstDifference(WithoutTimings(RunEval(frames, dir / "jobs2", 2)), plain), "")
      << "--jobs 2 differs";

  for (int s = 0; s < 2; ++s) RunEval(frames, dir / ("shard" + std::to_string(s)), 1, s, 2);
  MergeRuns({dir / "shard0", dir / "shard1"}, dir / "merged");
  EXPECT_EQ(FirstDifference(WithoutTimings(ReadJsonFile(dir / "merged" / "results.json")), plain), "")
      << "merged shards differ";
  // A missing shard: refused, naming what is missing.
  try {
    MergeRuns({dir / "shard0"}, dir / "merged_half");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("4 of 10 (frame, method) records are missing (first: random_5_1, paper)"));
  }
  // Overlapping shards: refused.
  EXPECT_THROW(MergeRuns({dir / "shard0", dir / "plain"}, dir / "merged_twice"), Error);

  // Resume: keep the first 3 records (of 10), then resume.
  {
    std::ifstream in(dir / "plain" / "records.jsonl");
    std::string text, line;
    for (int i = 0; i < 3 && std::getline(in, line); ++i) text += line + "\n";
    fs::create_directories(dir / "resumed");
    fs::copy_file(dir / "plain" / "run.json", dir / "resumed" / "run.json");
    WriteFileAtomic(dir / "resumed" / "records.jsonl", text + "{\"schema\":");  // torn
  }
  EXPECT_EQ(FirstDifference(WithoutTimings(RunEval(frames, dir / "resumed", 1, 0, 1, /*resume=*/true)), plain), "")
      << "resumed run differs";
  lines = 0;
  ForEachRecord(dir / "resumed" / "records.jsonl", [&](const Json&, uint64_t, uint64_t) { ++lines; });
  EXPECT_EQ(lines, 10u) << "resume evaluated again what was already recorded";

  // Resuming another run (another scene) is refused by name.
  std::vector<FrameSpec> other = frames;
  other[2].scene_json = other[2].SceneJson();
  other[2].scene_json["lighting"]["exposure"] = 2.0;
  try {
    RunEval(other, dir / "resumed", 1, 0, 1, true);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("the scene of frame random_5_2"));
  }
}

}  // namespace
}  // namespace lineseg::eval
