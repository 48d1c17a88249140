#pragma once
// The streamed evaluation run behind `lineseg eval --suite` and `lineseg report` (issue 15):
// frames in parallel (--jobs), a deterministic share of them (--shard), records appended as
// each (frame, method) is scored, --resume, and `lineseg eval merge`. Files and schemas:
// eval/suite/records.h and eval/RESULTS_SCHEMA.md.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "eval/suite/records.h"
#include "eval/suite/suite_eval.h"

namespace lineseg::eval {

// One frame to evaluate (index into the run's frame list) with the methods still to run.
struct FrameTask {
  size_t index = 0;
  std::vector<std::string> methods;
};

// Evaluates the tasks on `jobs` worker threads. Each worker has its own FramePreparer and so
// its own OSMesa context (created in, and made current by, that worker's thread; see
// scenegen/render/renderer.h), and takes the next task when it is done with one. `sink` is
// called with each record under one lock, in completion order; `progress(done, total)` after
// each task, under the same lock. The first error stops the workers and is rethrown.
// Results do not depend on `jobs` (every method is deterministic on a frame, each frame is
// rendered by one thread); timings are per thread: "cpu_total" is the method's thread CPU
// time, comparable across --jobs; the wall times ("total", stages) include waiting for a
// core when the workers outnumber the free cores.
void EvaluateTasks(const std::vector<FrameSpec>& frames, const std::vector<FrameTask>& tasks,
                   const EvalOptions& options, const std::filesystem::path& frames_dir,
                   const std::filesystem::path& out_dir, int jobs,
                   const std::function<void(const nlohmann::json&)>& sink,
                   const std::function<void(int, int)>& progress = {});

struct StreamedRunOptions {
  std::filesystem::path out_dir;     // run.json, records.jsonl, results.*, segmentations/
  std::filesystem::path frames_dir;  // store / reuse frames here; empty: in memory only
  std::string suite;                 // label for results.json
  int jobs = 1;                      // 1..64
  int shard = 0, shards = 1;         // --shard shard/shards
  bool resume = false;               // skip the (frame, method) pairs already recorded
  std::function<void(int, int)> progress;
  bool Check(std::string* error) const;
};

struct StreamedRun {
  RunInfo run;
  std::vector<size_t> indices;  // this run's share of the frames
  size_t recorded_before = 0;   // records kept from an earlier run (--resume)
  size_t evaluated = 0;         // (frame, method) pairs evaluated now
};

// Writes out_dir/run.json (unless resuming the same run), then evaluates every (frame,
// method) of the share that has no record yet into out_dir/records.jsonl. With
// resume=false an earlier records.jsonl is replaced. With resume=true the earlier run.json
// must describe the same run (RunDifference, same shard), else Error naming the field; a
// torn last record is cut off with a note on stderr. Does not write the results files
// (WriteResultsFromRecords).
StreamedRun RunStreamedEvaluation(const std::vector<FrameSpec>& frames, const EvalOptions& options,
                                  const StreamedRunOptions& run_options);

// `lineseg eval merge DIR... --out OUT`: the runs in `dirs` (shards of one evaluation, each
// with run.json and records.jsonl) must be the same run (RunDifference) and together hold
// every (frame, method) exactly once. Writes OUT/run.json (shard 0/1), OUT/records.jsonl
// (the records in frame order, paths made relative to OUT) and the results files, and
// returns the summary. Throws Error naming the folder or the missing/duplicate record.
SummaryReducer MergeRuns(const std::vector<std::filesystem::path>& dirs,
                         const std::filesystem::path& out_dir);

}  // namespace lineseg::eval
