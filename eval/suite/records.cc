#include "eval/suite/records.h"

#include <fcntl.h>
#include <unistd.h>

#include <opencv2/core/version.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>
#include <tuple>

#include "core/error.h"
#include "core/file_io.h"
#include "core/json_io.h"
#include "eval/metrics/timing.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The stages of Segmentation::timing_ms, in pipeline order, as named in the schema.
const std::vector<std::string> kStages = {"preprocess", "edges", "lines", "intersections",
                                          "polygons", "homogeneity", "merge"};

Json Number(double v) { return std::isfinite(v) ? Json(RoundTo(v, 6)) : Json(nullptr); }

// A number of a JSON value, NaN for null or absent.
double D(const Json& j, const char* key) {
  if (!j.is_object()) return kNaN;
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : kNaN;
}

Json ClassJson(const ClassScore& c) {
  return {{"n_objects", c.objects}, {"n_excluded", c.excluded_small},
          {"mean_iou", Number(c.mean_iou)}, {"covering", Number(c.covering)},
          {"recall_50", Number(c.recall)}, {"over_seg", Number(c.mean_over_segmentation)},
          {"under_seg", Number(c.mean_under_segmentation)}};
}

std::string Csv(double v, int decimals = 6) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

// The oracle's values of one results row (eval/RESULTS_SCHEMA.md, "Oracle"): the three
// ceilings (NaN for a method without an arrangement) and the mean loss shares of the
// class's objects (NaN without objects).
struct OracleRow {
  double gt_lines = kNaN, detected_lines = kNaN, kept_faces = kNaN;
  LossShares loss{kNaN, kNaN, kNaN, kNaN};
};

double ClassMeanIou(const RegionScores& s, const std::string& c) {
  return c == "all" ? s.all.mean_iou : s.classes.at(c).mean_iou;
}

OracleRow OracleRowOf(const FrameOracle& oracle, const std::string& c) {
  OracleRow row;
  if (oracle.ceilings) {
    row.gt_lines = ClassMeanIou(oracle.ceilings->gt_lines, c);
    row.detected_lines = ClassMeanIou(oracle.ceilings->detected_lines, c);
    row.kept_faces = ClassMeanIou(oracle.ceilings->kept_faces, c);
  }
  const std::map<std::string, LossShares> loss = MeanLossByClass(oracle.loss);
  const auto it = loss.find(c);
  if (it != loss.end()) row.loss = it->second;
  return row;
}

Json LossJson(const LossShares& l) {
  if (!std::isfinite(l.holes)) return nullptr;
  return {{"holes", Number(l.holes)}, {"fragments", Number(l.fragments)},
          {"absorbed", Number(l.absorbed)}, {"spill", Number(l.spill)}};
}

// Adds the oracle's fields to a method's JSON (its "classes", its "objects", and
// "oracle_faces").
void AddOracleJson(const MethodFrameResult& m, Json* jm) {
  const FrameOracle& oracle = *m.oracle;
  for (auto& [c, jc] : (*jm)["classes"].items()) {
    const OracleRow row = OracleRowOf(oracle, c);
    jc["oracle"] = oracle.ceilings ? Json{{"gt_lines", Number(row.gt_lines)},
                                          {"detected_lines", Number(row.detected_lines)},
                                          {"kept_faces", Number(row.kept_faces)}}
                                   : Json(nullptr);
    jc["loss"] = LossJson(row.loss);
  }
  std::map<int, LossShares> loss_of;
  for (const ObjectLoss& l : oracle.loss) loss_of[l.id] = l.shares;
  Json& objects = (*jm)["objects"];
  for (size_t k = 0; k < objects.size(); ++k) {
    const auto it = loss_of.find(objects[k]["id"].get<int>());
    if (it == loss_of.end()) continue;  // not scored
    objects[k]["loss"] = LossJson(it->second);
    if (oracle.ceilings)
      objects[k]["oracle"] = {
          {"gt_lines", RoundTo(oracle.ceilings->gt_lines.objects[k].matched_iou, 6)},
          {"detected_lines", RoundTo(oracle.ceilings->detected_lines.objects[k].matched_iou, 6)},
          {"kept_faces", RoundTo(oracle.ceilings->kept_faces.objects[k].matched_iou, 6)}};
  }
  (*jm)["oracle_faces"] = oracle.ceilings ? Json{{"gt_lines", oracle.ceilings->n_gt_faces},
                                                 {"detected_lines", oracle.ceilings->n_detected_faces},
                                                 {"kept", oracle.ceilings->n_kept_faces}}
                                          : Json(nullptr);
}

const char* const kOracleCsvColumns =
    "oracle_gt_lines,oracle_detected_lines,oracle_kept_faces,loss_holes,loss_fragments,"
    "loss_absorbed,loss_spill";

double LightingValue(const Json& lighting, const std::vector<std::string>& path) {
  const Json* j = &lighting;
  for (const std::string& k : path) {
    if (!j->is_object() || !j->contains(k)) return kNaN;
    j = &(*j)[k];
  }
  if (j->is_boolean()) return j->get<bool>() ? 1.0 : 0.0;
  return j->is_number() ? j->get<double>() : kNaN;
}

// A frame's (or a frame set's) class scores as JSON (RESULTS_SCHEMA.md, "Semantic"):
// areas rounded to 1/1000 px^2 in results.json (`round`), at full precision in the sums.
Json SemanticJson(const SemanticScores& s, bool round) {
  auto v = [&](double x) { return round ? RoundTo(x, 3) : x; };
  Json confusion = Json::object(), gt = Json::object(), predicted = Json::object();
  for (size_t g = 0; g < kSemanticClasses.size(); ++g) {
    Json row = Json::object();
    for (int p = 0; p < kSemanticColumns; ++p)
      row[p + 1 < kSemanticColumns ? kSemanticClasses[p] : "none"] = v(s.confusion[g][p]);
    confusion[kSemanticClasses[g]] = row;
    gt[kSemanticClasses[g]] = v(s.gt_area[g]);
    predicted[kSemanticClasses[g]] = v(s.predicted_area[g]);
  }
  return {{"confusion", confusion}, {"gt_area", gt}, {"predicted_area", predicted},
          {"doors", {{"tp", s.door_tp}, {"fp", s.door_fp}, {"fn", s.door_fn}}}};
}

// The inverse of SemanticJson (for summed records).
SemanticScores SemanticFromJson(const Json& j) {
  SemanticScores s;
  for (size_t g = 0; g < kSemanticClasses.size(); ++g) {
    const Json& row = j.at("confusion").at(kSemanticClasses[g]);
    for (int p = 0; p < kSemanticColumns; ++p)
      s.confusion[g][p] = row.at(p + 1 < kSemanticColumns ? kSemanticClasses[p] : "none").get<double>();
    s.gt_area[g] = j.at("gt_area").at(kSemanticClasses[g]).get<double>();
    s.predicted_area[g] = j.at("predicted_area").at(kSemanticClasses[g]).get<double>();
  }
  s.door_tp = static_cast<int>(j.at("doors").at("tp").get<double>());
  s.door_fp = static_cast<int>(j.at("doors").at("fp").get<double>());
  s.door_fn = static_cast<int>(j.at("doors").at("fn").get<double>());
  return s;
}

Json NumberOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// The semantic columns of a results row from a record's "semantic" (null without classes):
// the class's intersection and union [px^2] (blank for "all"), on the door row the counts.
std::string SemanticCsv(const Json& semantic, const std::string& c) {
  const int k = SemanticClassIndex(c);
  if (!semantic.is_object() || k < 0) return ",,,,";
  const SemanticScores s = SemanticFromJson(semantic);
  std::string out = Csv(s.Intersection(k), 3) + "," + Csv(s.Union(k), 3) + ",";
  if (c == "door") {
    out += std::to_string(s.door_tp) + "," + std::to_string(s.door_fp) + "," +
           std::to_string(s.door_fn);
  } else {
    out += ",,";
  }
  return out;
}

// Adds `from` into `*into`: numbers add, objects and arrays element-wise (recursively);
// a key or element `into` lacks is copied.
void AddSums(const Json& from, Json* into) {
  if (into->is_null()) {
    *into = from;
  } else if (from.is_number() && into->is_number()) {
    *into = into->get<double>() + from.get<double>();
  } else if (from.is_object() && into->is_object()) {
    for (const auto& [k, v] : from.items()) AddSums(v, &(*into)[k]);
  } else if (from.is_array() && into->is_array()) {
    for (size_t i = 0; i < from.size(); ++i) {
      if (i < into->size()) AddSums(from[i], &(*into)[i]);
      else into->push_back(from[i]);
    }
  } else {
    throw Error("records: cannot add " + JsonExcerpt(from) + " to " + JsonExcerpt(*into) +
                " (a summed field changed its shape)");
  }
}

std::string RelativeTo(const fs::path& p, const fs::path& base) {
  std::error_code ec;
  const fs::path r = fs::relative(fs::absolute(p), fs::absolute(base), ec);
  return ec || r.empty() ? fs::absolute(p).string() : r.string();
}

// A path of a record, relative to `from`, made relative to `to`.
std::string Rebase(const std::string& p, const fs::path& from, const fs::path& to) {
  if (p.empty() || fs::path(p).is_absolute() || fs::absolute(from) == fs::absolute(to)) return p;
  return RelativeTo(from / p, to);
}

}  // namespace

std::string SceneHash(const Json& scene_json) {
  uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : scene_json.dump()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Json AdditiveSums(const MethodFrameResult& m) {
  Json class_iou = Json::object();
  for (const auto& [c, cm] : m.classes) {
    const bool has = cm.objects > 0 && std::isfinite(cm.mean_iou);
    class_iou[c] = {{"sum", has ? cm.mean_iou : 0.0}, {"frames", has ? 1 : 0}};
  }
  const LineScores& l = m.lines;  // zeros for a method without lines
  Json sums = {{"frames", 1},
          {"class_iou", class_iou},
          {"lines",
           {{"gt_length", l.gt_length},
            {"gt_covered_length", l.gt_covered_length},
            {"detected_length", l.detected_length},
            {"detected_covered_length", l.detected_covered_length},
            {"gt_segments", l.gt_segments},
            {"detected_segments", l.detected_segments}}},
          {"ms_total", m.timing_ms.count("total") ? m.timing_ms.at("total") : 0.0},
          {"cpu_ms_total", m.timing_ms.count("cpu_total") ? m.timing_ms.at("cpu_total") : 0.0}};
  if (m.semantics) sums["semantic"] = SemanticJson(*m.semantics, false);
  return sums;
}

Json MethodResultJson(const MethodFrameResult& m) {
  Json objects = Json::array();
  for (const ObjectScore& o : m.regions.objects) {
    Json jo = {{"id", o.id}, {"class", o.class_name}, {"area", RoundTo(o.area, 3)},
               {"iou", RoundTo(o.matched_iou, 6)}, {"matched_region", o.matched_region_id},
               {"best_iou", RoundTo(o.best_iou, 6)}, {"over_seg", o.over_segmentation}};
    if (!o.excluded.empty()) jo["excluded"] = o.excluded;
    objects.push_back(jo);
  }
  Json classes = Json::object();
  for (const auto& [c, cm] : m.classes) classes[c] = ClassJson(cm);
  Json timing = Json::object();
  for (const auto& [stage, ms] : m.timing_ms) timing[stage] = RoundTo(ms, 3);
  Json jm = {{"objects", objects},
             {"classes", classes},
             {"n_regions", m.n_regions},
             {"n_lines", m.n_lines},
             {"timing_ms", timing}};
  jm["lines"] = m.has_lines ? Json{{"recall", RoundTo(m.lines.Recall(), 6)},
                                   {"precision", RoundTo(m.lines.Precision(), 6)},
                                   {"f", RoundTo(m.lines.F(), 6)}}
                            : Json(nullptr);
  if (!m.segmentation_file.empty()) jm["segmentation"] = m.segmentation_file;
  if (m.oracle) AddOracleJson(m, &jm);
  jm["semantic"] = m.semantics ? SemanticJson(*m.semantics, true) : Json(nullptr);
  return jm;
}

Json MakeRecord(const FrameResult& f, size_t index, const std::string& method) {
  const MethodFrameResult& m = f.methods.at(method);
  Json r = {{"schema", kRecordSchema},
            {"index", index},
            {"frame", FrameDirName(f.spec)},
            {"scene_hash", SceneHash(f.spec.SceneJson())},
            {"scene", f.spec.scene},
            {"sweep", SweepAxisName(f.spec.sweep)},
            {"sweep_value", f.spec.sweep_value},
            {"lighting", f.lighting},
            {"method", method},
            {"result", MethodResultJson(m)},
            {"sums", AdditiveSums(m)}};
  if (!f.image.empty()) r["image"] = f.image;
  if (!f.gt.empty()) r["gt"] = f.gt;
  return r;
}

// ---- RecordWriter / ForEachRecord ----------------------------------------------------------

RecordWriter::RecordWriter(const fs::path& path, bool truncate) : path_(path) {
  if (!path.parent_path().empty()) fs::create_directories(path.parent_path());
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (truncate ? O_TRUNC : 0),
               0644);
  if (fd_ < 0) throw Error(path.string() + ": cannot open for appending: " + std::strerror(errno));
}

RecordWriter::~RecordWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void RecordWriter::Write(const Json& record) {
  const std::string line = record.dump() + "\n";
  // One write(2) of the whole line; a short write (disk full) is continued, and a process
  // killed in between leaves a torn last line, which readers ignore.
  size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(path_.string() + ": cannot write a record: " + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
}

RecordFileReport ForEachRecord(const fs::path& path,
                               const std::function<void(const Json&, uint64_t, uint64_t)>& visit) {
  RecordFileReport report;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (fs::exists(path)) throw Error(path.string() + ": cannot read the records");
    return report;
  }
  std::string line, next;
  uint64_t offset = 0;
  size_t number = 0;
  bool have = static_cast<bool>(std::getline(in, line));
  while (have) {
    ++number;
    const bool complete = !in.eof();  // getline stopped at a '\n'
    const bool has_next = complete && static_cast<bool>(std::getline(in, next));
    const bool last = !has_next;
    Json record;
    bool parsed = false;
    std::string why;
    try {
      record = ParseJson(line, path.string() + ":" + std::to_string(number));
      parsed = record.is_object();
      if (!parsed) why = "not a JSON object";
    } catch (const std::exception& e) {
      why = e.what();
    }
    if (last && (!complete || !parsed)) {
      if (!line.empty() || !complete) report.torn_tail = true;
      break;
    }
    if (!parsed) throw Error(path.string() + ":" + std::to_string(number) + ": bad record: " + why);
    if (record.value("schema", "") != kRecordSchema)
      throw Error(path.string() + ":" + std::to_string(number) + ": schema '" +
                  record.value("schema", std::string("(none)")) + "', expected '" +
                  kRecordSchema + "'");
    visit(record, offset, line.size());
    ++report.records;
    offset += line.size() + 1;
    report.good_bytes = offset;
    if (!has_next) break;
    line.swap(next);
  }
  return report;
}

// ---- RunInfo ----------------------------------------------------------------------------

RunInfo MakeRunInfo(const std::string& suite, const std::vector<FrameSpec>& frames,
                    const EvalOptions& options) {
  RunInfo run;
  run.suite = suite;
  for (const FrameSpec& f : frames) {
    run.frames.push_back(FrameDirName(f));
    run.scene_hashes.push_back(SceneHash(f.SceneJson()));
  }
  run.methods = options.methods;
  for (const std::string& m : options.methods) run.params[m] = MethodParamsJson(m, options.params);
  run.scoring = {{"min_object_area_px2", options.regions.min_object_area_px2},
                 {"recall_min_iou", options.regions.recall_min_iou},
                 {"line_max_distance_px", options.lines.max_distance_px},
                 {"line_max_angle_deg", options.lines.max_angle_deg},
                 {"camera", options.ground_truth_camera ? "ground_truth" : "estimated"}};
  run.oracle = options.oracle;
  run.oracle_sweeps = options.oracle_sweeps;
  run.repeats = options.repeats;
  run.software = {{"opencv", CV_VERSION}};
  return run;
}

Json RunInfoToJson(const RunInfo& r) {
  return {{"schema", kRunSchema},
          {"suite", r.suite},
          {"frames", r.frames},
          {"scene_hashes", r.scene_hashes},
          {"methods", r.methods},
          {"params", r.params},
          {"scoring", r.scoring},
          {"oracle", r.oracle},
          {"oracle_sweeps", r.oracle_sweeps},
          {"repeats", r.repeats},
          {"shard", std::to_string(r.shard) + "/" + std::to_string(r.shards)},
          {"software", r.software}};
}

RunInfo ReadRunInfo(const fs::path& path) {
  const Json j = ReadJsonFile(path);
  RequireSchema(j, kRunSchema, path);
  RunInfo r;
  try {
    r.suite = j.at("suite").get<std::string>();
    r.frames = j.at("frames").get<std::vector<std::string>>();
    r.scene_hashes = j.at("scene_hashes").get<std::vector<std::string>>();
    r.methods = j.at("methods").get<std::vector<std::string>>();
    r.params = j.at("params");
    r.scoring = j.at("scoring");
    r.oracle = j.at("oracle").get<bool>();
    r.oracle_sweeps = j.at("oracle_sweeps").get<bool>();
    r.repeats = j.at("repeats").get<int>();
    std::tie(r.shard, r.shards) = ParseShard(j.at("shard").get<std::string>());
    r.software = j.value("software", Json::object());
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path.string() + ": not a " + kRunSchema + " file: " + e.what());
  }
  if (r.frames.size() != r.scene_hashes.size())
    throw Error(path.string() + ": \"frames\" and \"scene_hashes\" differ in length");
  return r;
}

std::string RunDifference(const RunInfo& a, const RunInfo& b) {
  if (a.suite != b.suite) return "suite ('" + a.suite + "' vs '" + b.suite + "')";
  if (a.frames.size() != b.frames.size())
    return "number of frames (" + std::to_string(a.frames.size()) + " vs " +
           std::to_string(b.frames.size()) + ")";
  for (size_t i = 0; i < a.frames.size(); ++i) {
    if (a.frames[i] != b.frames[i]) return "frame " + std::to_string(i) + " (" + a.frames[i] + " vs " + b.frames[i] + ")";
    if (a.scene_hashes[i] != b.scene_hashes[i])
      return "the scene of frame " + a.frames[i] + " (other scene fields or --set overrides)";
  }
  if (a.methods != b.methods) return "methods";
  if (a.params != b.params) return "method parameters";
  if (a.scoring != b.scoring) return "scoring options";
  if (a.oracle != b.oracle || a.oracle_sweeps != b.oracle_sweeps) return "--oracle";
  return "";
}

std::vector<size_t> ShardIndices(size_t n, int shard, int shards) {
  std::vector<size_t> out;
  for (size_t i = static_cast<size_t>(shard); i < n; i += static_cast<size_t>(shards)) out.push_back(i);
  return out;
}

std::pair<int, int> ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  int i = -1, n = -1;
  try {
    size_t used_i = 0, used_n = 0;
    if (slash != std::string::npos) {
      i = std::stoi(text.substr(0, slash), &used_i);
      n = std::stoi(text.substr(slash + 1), &used_n);
      if (used_i != slash || used_n != text.size() - slash - 1) i = n = -1;
    }
  } catch (const std::exception&) {
    i = n = -1;
  }
  if (i < 0 || n < 1 || i >= n)
    throw Error("--shard " + text.substr(0, 40) + ": expected i/N with 0 <= i < N (e.g. 0/2)");
  return {i, n};
}

// ---- SummaryReducer ---------------------------------------------------------------------

SummaryReducer::SummaryReducer(std::vector<std::string> methods) : methods_(std::move(methods)) {}

void SummaryReducer::Add(const Json& record) {
  const std::string m = record.at("method").get<std::string>();
  const Json& sums = record.at("sums");
  AddSums(sums, &sums_[m]);
  ms_[m].push_back(sums.value("ms_total", 0.0));
  cpu_ms_[m].push_back(sums.value("cpu_ms_total", 0.0));
}

namespace {

double LinesRatio(const Json& lines, const char* covered, const char* total) {
  const double t = D(lines, total);
  return std::isfinite(t) && t > 0 ? D(lines, covered) / t : 0.0;
}

}  // namespace

Json SummaryReducer::ToJson() const {
  Json out = Json::object();
  for (const std::string& m : methods_) {
    const auto it = sums_.find(m);
    if (it == sums_.end()) continue;
    const Json& s = it->second;
    Json iou = Json::object();
    const Json class_iou = s.value("class_iou", Json::object());
    for (const auto& [c, v] : class_iou.items()) {
      const double frames = D(v, "frames");
      iou[c] = frames > 0 ? Json(D(v, "sum") / frames) : Json(nullptr);
    }
    const bool lines = MethodHasLines(m) && s.contains("lines");
    Json classes = nullptr, doors = nullptr;
    if (s.contains("semantic")) {
      const SemanticScores sem = SemanticFromJson(s.at("semantic"));
      classes = Json::object();
      for (int c = 0; c < 4; ++c) classes[kSemanticClasses[c]] = NumberOrNull(sem.Iou(c));
      doors = {{"precision", NumberOrNull(sem.DoorPrecision())},
               {"recall", NumberOrNull(sem.DoorRecall())},
               {"f1", NumberOrNull(sem.DoorF1())}};
    }
    out[m] = {{"frames", s.at("frames")},
              {"class_iou", classes},
              {"doors", doors},
              {"sums", s},
              {"mean_iou", iou},
              {"line_recall", lines ? Json(LinesRatio(s.at("lines"), "gt_covered_length", "gt_length")) : Json(nullptr)},
              {"line_precision", lines ? Json(LinesRatio(s.at("lines"), "detected_covered_length", "detected_length")) : Json(nullptr)},
              {"ms_total_median", Median(ms_.at(m))},
              {"cpu_ms_total_median", Median(cpu_ms_.at(m))}};
  }
  return out;
}

std::string SummaryReducer::FormatTable() const {
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%-18s %7s %7s %7s %7s %7s %7s %7s %8s\n", "method", "floor",
                "ceiling", "wall", "door", "all", "l.rec", "l.prec", "ms");
  out << buf;
  const Json summary = ToJson();
  size_t frames = 0;
  for (const std::string& m : methods_) {
    if (!summary.contains(m)) continue;
    const Json& s = summary[m];
    frames = std::max(frames, s["frames"].get<size_t>());
    auto mean = [&](const char* c) -> std::string {
      const double v = D(s["mean_iou"], c);
      return std::isfinite(v) ? Csv(v, 3) : "-";
    };
    const bool has_lines = MethodHasLines(m);
    std::snprintf(buf, sizeof(buf), "%-18s %7s %7s %7s %7s %7s %7s %7s %8.1f\n", m.c_str(),
                  mean("floor").c_str(), mean("ceiling").c_str(), mean("wall").c_str(),
                  mean("door").c_str(), mean("all").c_str(),
                  has_lines ? Csv(D(s, "line_recall"), 3).c_str() : "-",
                  has_lines ? Csv(D(s, "line_precision"), 3).c_str() : "-",
                  D(s, "ms_total_median"));
    out << buf;
  }
  std::snprintf(buf, sizeof(buf),
                "(%zu frames; IoU: mean over frames of the per-frame class mean, Hungarian "
                "one-to-one; lines: length-weighted over frames, 2 px / 5 deg; ms: median "
                "total per frame)\n",
                frames);
  out << buf;
  std::snprintf(buf, sizeof(buf), "\n%-18s %7s %7s %7s %7s %7s %7s %7s\n", "class IoU",
                "floor", "ceiling", "wall", "door", "door.P", "door.R", "door.F1");
  out << buf;
  for (const std::string& m : methods_) {
    if (!summary.contains(m)) continue;
    const Json& s = summary[m];
    if (s["class_iou"].is_null()) {
      std::snprintf(buf, sizeof(buf), "%-18s (no region classes)\n", m.c_str());
    } else {
      auto v = [](const Json& j, const char* k) {
        const double x = D(j, k);
        return std::isfinite(x) ? Csv(x, 3) : std::string("-");
      };
      const Json& c = s["class_iou"];
      const Json& d = s["doors"];
      std::snprintf(buf, sizeof(buf), "%-18s %7s %7s %7s %7s %7s %7s %7s\n", m.c_str(),
                    v(c, "floor").c_str(), v(c, "ceiling").c_str(), v(c, "wall").c_str(),
                    v(c, "door").c_str(), v(d, "precision").c_str(), v(d, "recall").c_str(),
                    v(d, "f1").c_str());
    }
    out << buf;
  }
  out << "(class IoU: pixel IoU of each class, intersections and unions summed over frames; "
         "doors: one-to-one at IoU >= 0.5)\n";
  return out.str();
}

// ---- CSV ----------------------------------------------------------------------------------

std::string CsvHeader() {
  std::string out = std::string("# schema=") + kResultsSchema + "\n";
  out +=
      "sweep,sweep_value,scene,method,class,n_objects,n_excluded,mean_iou,covering,recall_50,"
      "over_seg,under_seg,line_recall,line_precision,line_f,n_regions,n_lines,ms_total,"
      "ms_preprocess,ms_edges,ms_lines,ms_intersections,ms_polygons,ms_homogeneity,ms_merge,"
      "exposure,color_temperature_k,lamp_count,lamp_intensity,sun_enabled,sun_intensity,"
      "floor_gloss,shot_noise,read_noise,";
  out += kOracleCsvColumns;
  out += ",sem_intersection,sem_union,door_tp,door_fp,door_fn\n";
  return out;
}

std::string CsvRowsOfRecord(const Json& rec) {
  const Json& L = rec.at("lighting");
  const std::string lighting =
      Csv(LightingValue(L, {"exposure"})) + "," + Csv(LightingValue(L, {"color_temperature_k"})) +
      "," + Csv(LightingValue(L, {"lamp_count"}), 0) + "," +
      Csv(LightingValue(L, {"lamp_intensity"})) + "," +
      Csv(LightingValue(L, {"sun", "enabled"}), 0) + "," +
      Csv(LightingValue(L, {"sun", "intensity"})) + "," + Csv(LightingValue(L, {"floor_gloss"})) +
      "," + Csv(LightingValue(L, {"shot_noise"})) + "," + Csv(LightingValue(L, {"read_noise"}));
  const std::string name = rec.at("method").get<std::string>();
  const Json& m = rec.at("result");
  const Json& t = m.at("timing_ms");
  const bool stages = MethodHasLines(name);
  std::string timing = Csv(D(t, "total"), 3);
  for (const std::string& st : kStages)
    timing += "," + (stages || st == "preprocess" ? Csv(D(t, st.c_str()), 3) : "");
  const Json& l = m.at("lines");
  const std::string lines = l.is_object() ? Csv(D(l, "recall")) + "," + Csv(D(l, "precision")) +
                                                "," + Csv(D(l, "f"))
                                          : ",,";
  std::vector<std::string> classes = kResultClasses;
  std::sort(classes.begin(), classes.end());  // the CSV's row order
  std::string out;
  for (const std::string& c : classes) {
    const Json& cm = m.at("classes").at(c);
    std::ostringstream row;
    row << rec.at("sweep").get<std::string>() << "," << Csv(rec.at("sweep_value").get<double>())
        << "," << rec.at("scene").get<std::string>() << "," << name << "," << c << ","
        << cm.at("n_objects").get<int>() << "," << cm.at("n_excluded").get<int>() << ","
        << Csv(D(cm, "mean_iou")) << "," << Csv(D(cm, "covering")) << ","
        << Csv(D(cm, "recall_50")) << "," << Csv(D(cm, "over_seg")) << ","
        << Csv(D(cm, "under_seg")) << "," << lines << "," << m.at("n_regions").get<int>() << ","
        << m.at("n_lines").get<int>() << "," << timing << "," << lighting;
    const Json o = cm.value("oracle", Json(nullptr));
    const Json loss = cm.value("loss", Json(nullptr));
    row << "," << Csv(D(o, "gt_lines")) << "," << Csv(D(o, "detected_lines")) << ","
        << Csv(D(o, "kept_faces")) << "," << Csv(D(loss, "holes")) << ","
        << Csv(D(loss, "fragments")) << "," << Csv(D(loss, "absorbed")) << ","
        << Csv(D(loss, "spill")) << "," << SemanticCsv(m.value("semantic", Json(nullptr)), c);
    out += row.str() + "\n";
  }
  return out;
}

// ---- results files from records -----------------------------------------------------------

namespace {

struct Entry {
  uint32_t index;
  uint16_t method;
  uint16_t source;
  uint64_t offset;
  uint64_t length;
  uint32_t key;  // the record's CsvKey in IndexRecords' `keys`
};

// A record's place in results.csv's row order.
struct CsvKey {
  std::string sweep;
  double sweep_value;
  std::string scene, method;
  size_t entry;
};

// The header of results.json (everything but "frames").
Json ResultsHeader(const RunInfo& run, const Json& summary) {
  return {{"schema", kResultsSchema}, {"suite", run.suite},       {"methods", run.methods},
          {"params", run.params},     {"software", run.software}, {"oracle", run.oracle},
          {"summary", summary}};
}

// A results.json frame from the records of its methods.
Json FrameJson(const std::vector<Json>& records) {
  const Json& r = records.front();
  Json methods = Json::object();
  for (const Json& rec : records) methods[rec["method"].get<std::string>()] = rec["result"];
  Json f = {{"scene", r["scene"]},       {"sweep", r["sweep"]},
            {"sweep_value", r["sweep_value"]}, {"lighting", r["lighting"]},
            {"methods", methods}};
  if (r.contains("image")) f["image"] = r["image"];
  if (r.contains("gt")) f["gt"] = r["gt"];
  return f;
}

// Writes the frames one per line inside the header's JSON object.
class StreamedResultsJson {
 public:
  explicit StreamedResultsJson(const fs::path& path) : path_(path), tmp_(TemporarySibling(path)) {
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw Error(path.string() + ": cannot write");
    out_ << "{\n \"frames\": [";
  }
  ~StreamedResultsJson() {
    if (!done_) {
      out_.close();
      std::error_code ec;
      fs::remove(tmp_, ec);
    }
  }
  void AddFrame(const Json& frame) {
    out_ << (first_ ? "\n  " : ",\n  ") << frame.dump();
    first_ = false;
  }
  void Finish(const Json& header) {
    std::string rest = header.dump(1);  // "{\n \"methods\": ...\n}"
    out_ << (first_ ? "],\n" : "\n ],\n") << rest.substr(2) << "\n";
    out_.close();
    if (!out_) throw Error(path_.string() + ": cannot write");
    fs::rename(tmp_, path_);
    done_ = true;
  }

 private:
  fs::path path_, tmp_;
  std::ofstream out_;
  bool first_ = true, done_ = false;
};

}  // namespace

namespace {

// Where every record of `sources` lies, checked against the run: its frame index, name and
// scene hash, its method, and the share; sorted by (frame, method). Notes a torn last line.
// `keys` gets each record's CSV key, in the order of the sorted entries (their `entry`).
std::vector<Entry> IndexRecords(const RunInfo& run, const std::vector<size_t>& indices,
                                const std::vector<RecordSource>& sources,
                                std::vector<CsvKey>* keys) {
  std::vector<CsvKey> file_order;
  const size_t n = run.frames.size();
  std::vector<char> wanted(n, 0);
  for (size_t i : indices) wanted.at(i) = 1;
  std::map<std::string, uint16_t> method_pos;
  for (size_t k = 0; k < run.methods.size(); ++k) method_pos[run.methods[k]] = static_cast<uint16_t>(k);
  std::vector<Entry> entries;
  for (size_t s = 0; s < sources.size(); ++s) {
    const fs::path& file = sources[s].file;
    const RecordFileReport report = ForEachRecord(file, [&](const Json& r, uint64_t off, uint64_t len) {
      const size_t index = r.at("index").get<size_t>();
      const std::string frame = r.at("frame").get<std::string>();
      const std::string method = r.at("method").get<std::string>();
      const std::string where = file.string() + ": record of frame " + frame + ", " + method;
      if (index >= n || run.frames[index] != frame)
        throw Error(where + ": not frame " + std::to_string(index) + " of this run");
      if (r.at("scene_hash").get<std::string>() != run.scene_hashes[index])
        throw Error(where + ": made from another scene (scene_hash differs from run.json's)");
      const auto mp = method_pos.find(method);
      if (mp == method_pos.end()) throw Error(where + ": method not in this run's methods");
      if (!wanted[index]) throw Error(where + ": frame not in this run's share (--shard)");
      entries.push_back({static_cast<uint32_t>(index), mp->second, static_cast<uint16_t>(s), off, len,
                         static_cast<uint32_t>(file_order.size())});
      file_order.push_back({r.at("sweep").get<std::string>(), r.at("sweep_value").get<double>(),
                            r.at("scene").get<std::string>(), method, 0});
    });
    if (report.torn_tail)
      std::fprintf(stderr, "lineseg eval: note: %s: ignoring a torn last record (a run was killed while writing it)\n",
                   file.c_str());
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.index, a.method) < std::tie(b.index, b.method);
  });
  keys->clear();
  keys->reserve(entries.size());
  for (size_t k = 0; k < entries.size(); ++k) {
    keys->push_back(std::move(file_order[entries[k].key]));
    keys->back().entry = k;
  }
  return entries;
}

// Throws Error unless the sorted `entries` hold every (frame of `indices`, method) exactly
// once, naming the first pair that repeats or is missing.
void RequireEveryPairOnce(const RunInfo& run, const std::vector<size_t>& indices,
                          const std::vector<RecordSource>& sources,
                          const std::vector<Entry>& entries) {
  for (size_t k = 1; k < entries.size(); ++k)
    if (entries[k].index == entries[k - 1].index && entries[k].method == entries[k - 1].method)
      throw Error("two records of frame " + run.frames[entries[k].index] + ", method " +
                  run.methods[entries[k].method] + " (in " + sources[entries[k - 1].source].file.string() +
                  " and " + sources[entries[k].source].file.string() + "): shards overlap");
  const size_t expected = indices.size() * run.methods.size();
  if (entries.size() == expected) return;
  std::vector<size_t> sorted = indices;
  std::sort(sorted.begin(), sorted.end());
  std::string first;
  size_t e = 0;
  for (size_t i : sorted) {
    for (uint16_t m = 0; m < run.methods.size() && first.empty(); ++m) {
      while (e < entries.size() && std::tie(entries[e].index, entries[e].method) < std::tie(i, m)) ++e;
      if (e >= entries.size() || entries[e].index != i || entries[e].method != m)
        first = run.frames[i] + ", " + run.methods[m];
    }
    if (!first.empty()) break;
  }
  throw Error(std::to_string(expected - entries.size()) + " of " + std::to_string(expected) +
              " (frame, method) records are missing (first: " + first +
              "); run the missing shards or --resume the run");
}

// Reads one indexed record back, its file paths rebased from its source's folder to
// `out_dir` and overridden by `extra_files` (the frames a report re-rendered).
class RecordReader {
 public:
  RecordReader(const std::vector<RecordSource>& sources, const fs::path& out_dir,
               const std::map<size_t, FrameFiles>& extra_files)
      : sources_(sources), out_dir_(out_dir), extra_files_(extra_files) {
    for (const RecordSource& s : sources) files_.emplace_back(s.file, std::ios::binary);
  }

  Json Read(const Entry& e) {
    std::ifstream& in = files_[e.source];
    in.clear();
    in.seekg(static_cast<std::streamoff>(e.offset));
    std::string line(e.length, '\0');
    in.read(line.data(), static_cast<std::streamsize>(e.length));
    Json r = ParseJson(line, sources_[e.source].file.string());
    const fs::path& base = sources_[e.source].base_dir;
    for (const char* key : {"image", "gt"})
      if (r.contains(key)) r[key] = Rebase(r[key].get<std::string>(), base, out_dir_);
    if (r["result"].contains("segmentation"))
      r["result"]["segmentation"] = Rebase(r["result"]["segmentation"].get<std::string>(), base, out_dir_);
    const auto extra = extra_files_.find(e.index);
    if (extra != extra_files_.end()) {
      if (!extra->second.image.empty()) r["image"] = extra->second.image;
      if (!extra->second.gt.empty()) r["gt"] = extra->second.gt;
      const auto seg = extra->second.segmentations.find(r["method"].get<std::string>());
      if (seg != extra->second.segmentations.end()) r["result"]["segmentation"] = seg->second;
    }
    return r;
  }

 private:
  const std::vector<RecordSource>& sources_;
  const fs::path& out_dir_;
  const std::map<size_t, FrameFiles>& extra_files_;
  std::vector<std::ifstream> files_;
};

// Writes out_dir/results.json, frames in run order, summing the summary in the same pass
// (in run order, so its floating-point sums do not depend on the order the records were
// written in).
SummaryReducer WriteResultsJson(const RunInfo& run, const std::vector<Entry>& entries,
                                RecordReader* reader, const fs::path& out_dir) {
  SummaryReducer reducer(run.methods);
  StreamedResultsJson json(out_dir / "results.json");
  for (size_t k = 0; k < entries.size();) {
    std::vector<Json> records;
    size_t j = k;
    for (; j < entries.size() && entries[j].index == entries[k].index; ++j) {
      records.push_back(reader->Read(entries[j]));
      const Json& r = records.back();
      reducer.Add(r);
    }
    json.AddFrame(FrameJson(records));
    k = j;
  }
  json.Finish(ResultsHeader(run, reducer.ToJson()));
  return reducer;
}

// Writes out_dir/results.csv atomically, rows in the schema's order (sweep, value, scene,
// method), reading each record again.
void WriteResultsCsv(std::vector<CsvKey> keys, const std::vector<Entry>& entries,
                     RecordReader* reader, const fs::path& out_dir) {
  std::stable_sort(keys.begin(), keys.end(), [](const CsvKey& a, const CsvKey& b) {
    return std::tie(a.sweep, a.sweep_value, a.scene, a.method) <
           std::tie(b.sweep, b.sweep_value, b.scene, b.method);
  });
  const fs::path csv = out_dir / "results.csv";
  const fs::path tmp = TemporarySibling(csv);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << CsvHeader();
    for (const CsvKey& key : keys) out << CsvRowsOfRecord(reader->Read(entries[key.entry]));
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Error(csv.string() + ": cannot write");
    }
  }
  fs::rename(tmp, csv);
}

}  // namespace

SummaryReducer WriteResultsFromRecords(const RunInfo& run, const std::vector<size_t>& indices,
                                       const std::vector<RecordSource>& sources,
                                       const fs::path& out_dir,
                                       const std::map<size_t, FrameFiles>& extra_files) {
  std::vector<CsvKey> keys;
  const std::vector<Entry> entries = IndexRecords(run, indices, sources, &keys);
  RequireEveryPairOnce(run, indices, sources, entries);
  // results.csv on a second thread while this one writes results.json: each pass reads and
  // parses every record, so on two cores the results take about half the wall time (the
  // part of a run that --jobs does not spread, issue 15). Each pass has its own reader.
  std::exception_ptr csv_error;
  std::thread csv([&] {
    try {
      RecordReader reader(sources, out_dir, extra_files);
      WriteResultsCsv(std::move(keys), entries, &reader, out_dir);
    } catch (...) {
      csv_error = std::current_exception();
    }
  });
  SummaryReducer reducer(run.methods);
  try {
    RecordReader reader(sources, out_dir, extra_files);
    reducer = WriteResultsJson(run, entries, &reader, out_dir);
  } catch (...) {
    csv.join();
    throw;
  }
  csv.join();
  if (csv_error) std::rethrow_exception(csv_error);
  return reducer;
}

// ---- in-memory results (EvaluateFrames), through the same records -------------------------

namespace {

std::vector<Json> RecordsOf(const SuiteResult& result) {
  std::vector<Json> out;
  for (size_t i = 0; i < result.frames.size(); ++i)
    for (const auto& [m, unused] : result.frames[i].methods)
      out.push_back(MakeRecord(result.frames[i], i, m));
  return out;
}

SummaryReducer ReduceRecords(const SuiteResult& result, const std::vector<Json>& records) {
  SummaryReducer reducer(result.methods);
  for (const Json& r : records) reducer.Add(r);
  return reducer;
}

}  // namespace

Json ResultsToJson(const SuiteResult& result) {
  const std::vector<Json> records = RecordsOf(result);
  Json frames = Json::array();
  for (size_t k = 0; k < records.size();) {
    std::vector<Json> group;
    size_t j = k;
    for (; j < records.size() && records[j]["index"] == records[k]["index"]; ++j)
      group.push_back(records[j]);
    frames.push_back(FrameJson(group));
    k = j;
  }
  Json params = Json::object();
  for (const auto& [m, p] : result.params) params[m] = p;
  RunInfo run;
  run.suite = result.suite;
  run.methods = result.methods;
  run.params = params;
  run.software = result.software;
  run.oracle = result.oracle;
  Json j = ResultsHeader(run, ReduceRecords(result, records).ToJson());
  j["frames"] = frames;
  return j;
}

std::string ResultsToCsv(const SuiteResult& result) {
  std::vector<Json> records = RecordsOf(result);
  std::stable_sort(records.begin(), records.end(), [](const Json& a, const Json& b) {
    return std::make_tuple(a["sweep"].get<std::string>(), a["sweep_value"].get<double>(),
                           a["scene"].get<std::string>(), a["method"].get<std::string>()) <
           std::make_tuple(b["sweep"].get<std::string>(), b["sweep_value"].get<double>(),
                           b["scene"].get<std::string>(), b["method"].get<std::string>());
  });
  std::string out = CsvHeader();
  for (const Json& r : records) out += CsvRowsOfRecord(r);
  return out;
}

std::string FormatSummaryTable(const SuiteResult& result) {
  return ReduceRecords(result, RecordsOf(result)).FormatTable();
}

}  // namespace lineseg::eval
