#pragma once
// Streamed evaluation results (issue 15): one JSON Lines record per (frame, method), written
// as soon as the pair is scored, and everything else (results.json, results.csv, the
// summary table) computed from those records. Schemas: eval/RESULTS_SCHEMA.md
// ("records.jsonl", "run.json").
//
// Layout of an evaluation folder OUT:
//   run.json       lineseg.run/1: what the run is (suite, frame count, methods, params,
//                  scoring, shard); --resume and `lineseg eval merge` refuse records of a
//                  different run
//   records.jsonl  lineseg.record/1, one line per (frame, method), in completion order
//   results.json, results.csv   lineseg.results/3, written from the records at the end
//
// Crash safety: a record is one write(2) of one whole line to a file opened O_APPEND, so a
// killed process (even kill -9) leaves whole lines plus at most one torn last line (a line
// without its '\n' or that does not parse); readers ignore a torn LAST line with a message
// (RecordFileReport), and --resume cuts it off before appending. A bad line anywhere else is
// an Error naming the file and line.
//
// ADDING A SUMMED QUANTITY (e.g. issue 12's per-class intersection/union pixel sums, a
// confusion matrix, door TP/FP/FN): add it in AdditiveSums (records.cc), the one place.
// The record then carries it under "sums", and SummaryReducer adds it over frames per
// method (numbers add; arrays and objects add element-wise, recursively), so results.json's
// "summary" holds its totals with no other change. Only a new printed column or a derived
// ratio needs code in FormatTable / DerivedSummary.

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "eval/suite/suite_eval.h"

namespace lineseg::eval {

inline constexpr const char* kRecordSchema = "lineseg.record/1";
inline constexpr const char* kRunSchema = "lineseg.run/1";

// FNV-1a 64 of the normalized scene JSON's compact dump, as 16 hex digits: a record is of
// the frame it names only when the hashes agree.
std::string SceneHash(const nlohmann::json& scene_json);

// The additive quantities of one (frame, method) result that the summary sums over frames
// (full precision): "frames" (1), "class_iou" (per class of kResultClasses: "sum" of the
// frame's class mean IoU and "frames" 1 where the class has objects, else 0 and 0),
// "lines" (gt_length, gt_covered_length, detected_length, detected_covered_length; zeros for
// a method without lines), "ms_total" and "cpu_ms_total". THE place to add a summed field.
nlohmann::json AdditiveSums(const MethodFrameResult& m);

// The JSON of one method on one frame as results.json holds it under frames[i].methods[m]
// (objects, classes, lines, n_regions, n_lines, timing_ms, segmentation, oracle fields).
nlohmann::json MethodResultJson(const MethodFrameResult& m);

// One record (lineseg.record/1) of method `method` of `frame`, frame `index` of the run's
// frame list: {"schema", "index", "frame" (FrameDirName), "scene_hash", "scene", "sweep",
// "sweep_value", "lighting", "image"/"gt" (when the frame is kept), "method",
// "result" (MethodResultJson), "sums" (AdditiveSums)}.
nlohmann::json MakeRecord(const FrameResult& frame, size_t index, const std::string& method);

// Appends whole records to a JSON Lines file: one write(2) per line on an O_APPEND file
// descriptor (flushed to the kernel at once; no user-space buffer to lose). Thread-safe.
class RecordWriter {
 public:
  // Opens `path` for appending (created when absent); `truncate` empties it first.
  RecordWriter(const std::filesystem::path& path, bool truncate);
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;
  void Write(const nlohmann::json& record);

 private:
  int fd_ = -1;
  std::filesystem::path path_;
};

struct RecordFileReport {
  size_t records = 0;
  bool torn_tail = false;     // a torn last line was found (and ignored)
  uint64_t good_bytes = 0;    // length of the file up to the end of its last whole line
};

// Calls `visit(record, byte offset, byte length)` for each whole record of `path` in file
// order. A torn last line is ignored and reported (report->torn_tail); a bad line before
// the last, or a record of another schema, throws Error naming the file and line number.
// A missing file has no records.
RecordFileReport ForEachRecord(
    const std::filesystem::path& path,
    const std::function<void(const nlohmann::json&, uint64_t, uint64_t)>& visit);

// What an evaluation run is: the identity --resume and merge compare, plus the software.
struct RunInfo {
  std::string suite;                       // label, as results.json's "suite"
  std::vector<std::string> frames;         // FrameDirName of every frame, in order
  std::vector<std::string> scene_hashes;   // SceneHash of every frame
  std::vector<std::string> methods;
  nlohmann::json params = nlohmann::json::object();   // method -> options in effect
  nlohmann::json scoring = nlohmann::json::object();  // region / line scoring options
  bool oracle = false, oracle_sweeps = true;
  int repeats = 1;
  int shard = 0, shards = 1;               // this run's share: index % shards == shard
  nlohmann::json software = nlohmann::json::object();
};
RunInfo MakeRunInfo(const std::string& suite, const std::vector<FrameSpec>& frames,
                    const EvalOptions& options);
nlohmann::json RunInfoToJson(const RunInfo& run);
RunInfo ReadRunInfo(const std::filesystem::path& path);
// "" when `a` and `b` are the same run up to the shard and the software; else which field
// differs (for the messages of --resume and merge).
std::string RunDifference(const RunInfo& a, const RunInfo& b);
// The frame indices of shard `shard` of `shards` of n frames: index % shards == shard.
std::vector<size_t> ShardIndices(size_t n, int shard, int shards);
// Parses "i/N" (0 <= i < N); throws Error naming the flag.
std::pair<int, int> ParseShard(const std::string& text);

// Sums over frames per method: SummaryReducer adds records (in any order).
class SummaryReducer {
 public:
  explicit SummaryReducer(std::vector<std::string> methods);
  void Add(const nlohmann::json& record);
  // {method: {"frames", "sums": {...totals...}, "ms_total_median", "cpu_ms_total_median",
  //           "mean_iou": {class: mean over frames with objects or null},
  //           "line_recall", "line_precision" (length-weighted; null without lines)}}.
  nlohmann::json ToJson() const;
  // The table `lineseg eval` prints.
  std::string FormatTable() const;

 private:
  std::vector<std::string> methods_;
  std::map<std::string, nlohmann::json> sums_;
  std::map<std::string, std::vector<double>> ms_, cpu_ms_;
  size_t frames_ = 0;
};

// Files of a frame to name in results.json though its records do not (the report's gallery
// frames, re-rendered after the evaluation): paths relative to the results folder.
struct FrameFiles {
  std::string image, gt;
  std::map<std::string, std::string> segmentations;  // method -> file
};

// A record file and the folder its relative paths are relative to.
struct RecordSource {
  std::filesystem::path file, base_dir;
};

// Writes out_dir/results.json and results.csv (lineseg.results/3) from the records of
// `sources`, frames in run order, methods in run.methods order, and returns the summary.
// Exactly the frames `indices` must have a record of every method (else Error naming how
// many are missing and the first one); a record of another frame, a duplicate or a record
// whose scene hash differs from the run's is an Error. Memory: an index of 32 bytes and a
// CSV sort key per record; each record is read three times from its file (the index, then
// the results.json and CSV passes, those two at once on two threads).
SummaryReducer WriteResultsFromRecords(const RunInfo& run, const std::vector<size_t>& indices,
                                       const std::vector<RecordSource>& sources,
                                       const std::filesystem::path& out_dir,
                                       const std::map<size_t, FrameFiles>& extra_files = {});

// The CSV rows (without schema and header lines) of one record, classes in the CSV's sort
// order; and the header (schema comment + column names).
std::string CsvRowsOfRecord(const nlohmann::json& record);
std::string CsvHeader();

}  // namespace lineseg::eval
