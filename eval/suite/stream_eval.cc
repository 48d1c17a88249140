#include "eval/suite/stream_eval.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <mutex>
#include <set>

#include "core/error.h"
#include "core/file_io.h"
#include "core/parallel_for_each.h"
#include "core/json_io.h"
#include "core/version.h"
#include "scenegen/render/renderer.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

}  // namespace

void EvaluateTasks(const std::vector<FrameSpec>& frames, const std::vector<FrameTask>& tasks,
                   const EvalOptions& options, const fs::path& frames_dir, const fs::path& out_dir,
                   int jobs, const std::function<void(const Json&)>& sink,
                   const std::function<void(int, int)>& progress) {
  std::mutex mutex;
  int done = 0;
  const int total = static_cast<int>(tasks.size());
  ParallelForEachIndex(
      tasks.size(), jobs, [&] { return FramePreparer(frames_dir); },
      [&](FramePreparer& preparer, size_t t) {
        const FrameTask& task = tasks[t];
        const FrameResult fr =
            EvaluateFrame(preparer, frames.at(task.index), task.methods, options, out_dir);
        std::vector<Json> records;
        for (const std::string& m : task.methods) records.push_back(MakeRecord(fr, task.index, m));
        std::lock_guard<std::mutex> lock(mutex);
        for (const Json& r : records) sink(r);
        ++done;
        if (progress) progress(done, total);
      });
}

bool StreamedRunOptions::Check(std::string* error) const {
  std::string e;
  if (out_dir.empty()) e = "--out is required";
  else if (jobs < 1 || jobs > 64) e = "--jobs must be in 1..64, got " + std::to_string(jobs);
  else if (shards < 1 || shard < 0 || shard >= shards)
    e = "--shard " + std::to_string(shard) + "/" + std::to_string(shards) + ": expected i/N with 0 <= i < N";
  if (e.empty()) return true;
  if (error) *error = e;
  return false;
}

StreamedRun RunStreamedEvaluation(const std::vector<FrameSpec>& frames, const EvalOptions& options,
                                  const StreamedRunOptions& ro) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (!ro.Check(&error)) throw Error(error);
  if (frames.empty()) throw Error("no frames to evaluate");
  StreamedRun out;
  out.run = MakeRunInfo(ro.suite, frames, options);  // bad method parameters fail here
  out.run.shard = ro.shard;
  out.run.shards = ro.shards;
  out.run.software["lineseg"] = kVersion;
  {
    scenegen::Renderer renderer;  // names the renderer (its workers make their own)
    out.run.software["gl_renderer"] = renderer.GlRenderer();
  }
  out.indices = ShardIndices(frames.size(), ro.shard, ro.shards);
  const fs::path run_file = ro.out_dir / "run.json";
  const fs::path records_file = ro.out_dir / "records.jsonl";
  EnsureWritableDirectory(ro.out_dir);

  std::set<std::pair<size_t, std::string>> recorded;
  const bool resuming = ro.resume && fs::exists(records_file);
  if (resuming) {
    if (!fs::exists(run_file))
      throw Error("--resume: " + records_file.string() + " has no run.json beside it");
    const RunInfo before = ReadRunInfo(run_file);
    std::string diff = RunDifference(before, out.run);
    if (diff.empty() && (before.shard != ro.shard || before.shards != ro.shards))
      diff = "shard (" + std::to_string(before.shard) + "/" + std::to_string(before.shards) + ")";
    if (!diff.empty())
      throw Error("--resume: " + run_file.string() + " is of another run: its " + diff +
                  " differs from this one's (drop --resume to start afresh)");
    const RecordFileReport report = ForEachRecord(records_file, [&](const Json& r, uint64_t, uint64_t) {
      const size_t index = r.at("index").get<size_t>();
      if (index >= frames.size() || out.run.frames[index] != r.at("frame").get<std::string>() ||
          out.run.scene_hashes[index] != r.at("scene_hash").get<std::string>())
        throw Error("--resume: " + records_file.string() + " holds a record of frame " +
                    r.at("frame").get<std::string>() + " that is not this run's frame " +
                    std::to_string(index));
      recorded.insert({index, r.at("method").get<std::string>()});
    });
    if (report.torn_tail) {
      std::fprintf(stderr,
                   "lineseg eval: note: %s: cutting off a torn last record (the earlier run "
                   "was killed while writing it); that pair is evaluated again\n",
                   records_file.c_str());
      fs::resize_file(records_file, report.good_bytes);
    }
    out.recorded_before = recorded.size();
  } else {
    WriteJsonFile(run_file, RunInfoToJson(out.run));
  }

  std::vector<FrameTask> tasks;
  for (size_t i : out.indices) {
    FrameTask task{i, {}};
    for (const std::string& m : options.methods)
      if (!recorded.count({i, m})) task.methods.push_back(m);
    out.evaluated += task.methods.size();
    if (!task.methods.empty()) tasks.push_back(std::move(task));
  }
  RecordWriter writer(records_file, /*truncate=*/!resuming);
  EvaluateTasks(frames, tasks, options, ro.frames_dir, ro.out_dir, ro.jobs,
                [&](const Json& r) { writer.Write(r); }, ro.progress);
  return out;
}

SummaryReducer MergeRuns(const std::vector<fs::path>& dirs, const fs::path& out_dir) {
  if (dirs.empty()) throw Error("eval merge: no folders to merge");
  std::vector<RunInfo> runs;
  std::vector<RecordSource> sources;
  for (const fs::path& d : dirs) {
    if (fs::exists(out_dir) && fs::exists(d) && fs::equivalent(d, out_dir))
      throw Error("eval merge: --out " + out_dir.string() + " is one of the folders merged");
    const fs::path run_file = d / "run.json";
    if (!fs::exists(run_file)) throw Error("eval merge: " + d.string() + ": no run.json (not an evaluation folder)");
    runs.push_back(ReadRunInfo(run_file));
    const std::string diff = RunDifference(runs.front(), runs.back());
    if (!diff.empty())
      throw Error("eval merge: " + d.string() + " is of another run than " + dirs.front().string() +
                  ": its " + diff + " differs");
    sources.push_back({d / "records.jsonl", d});
  }
  RunInfo run = runs.front();
  run.shard = 0;
  run.shards = 1;
  std::vector<size_t> all(run.frames.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  EnsureWritableDirectory(out_dir);
  SummaryReducer summary = WriteResultsFromRecords(run, all, sources, out_dir);
  // The merged records, each folder's in turn, their paths relative to OUT.
  const fs::path records_file = out_dir / "records.jsonl";
  const fs::path tmp = TemporarySibling(records_file);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    for (const RecordSource& s : sources) {
      ForEachRecord(s.file, [&](const Json& r, uint64_t, uint64_t) {
        Json rec = r;
        auto rebase = [&](Json* field) {
          const fs::path p = field->get<std::string>();
          if (p.is_relative()) {
            std::error_code ec;
            const fs::path rel = fs::relative(fs::absolute(s.base_dir / p), fs::absolute(out_dir), ec);
            *field = ec || rel.empty() ? fs::absolute(s.base_dir / p).string() : rel.string();
          }
        };
        for (const char* key : {"image", "gt"})
          if (rec.contains(key)) rebase(&rec[key]);
        if (rec["result"].contains("segmentation")) rebase(&rec["result"]["segmentation"]);
        out << rec.dump() << "\n";
      });
    }
    out.close();
    if (!out) throw Error(records_file.string() + ": cannot write");
  }
  fs::rename(tmp, records_file);
  WriteJsonFile(out_dir / "run.json", RunInfoToJson(run));
  return summary;
}

}  // namespace lineseg::eval
