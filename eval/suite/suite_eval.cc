#include "eval/suite/suite_eval.h"

#include "core/strings.h"
#include "core/option_checks.h"

#include <opencv2/core/version.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/json_io.h"
#include "eval/metrics/timing.h"
#include "scenegen/scene/scene.h"
#include "scenegen/scene/scene_facts.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The stages of Segmentation::timing_ms, in pipeline order, as named in the schema.
const std::vector<std::string> kStages = {"preprocess", "edges", "lines", "intersections",
                                          "polygons", "homogeneity", "merge"};

std::map<std::string, double> TimingMap(const Timing& t) {
  return {{"preprocess", t.preprocess}, {"edges", t.edges},
          {"lines", t.lines},           {"intersections", t.intersections},
          {"polygons", t.polygons},     {"homogeneity", t.homogeneity},
          {"merge", t.merge},           {"total", t.total}};
}

std::string RelativeTo(const fs::path& p, const fs::path& base) {
  std::error_code ec;
  const fs::path r = fs::relative(fs::absolute(p), fs::absolute(base), ec);
  return ec || r.empty() ? fs::absolute(p).string() : r.string();
}

Json Number(double v) { return std::isfinite(v) ? Json(RoundTo(v, 6)) : Json(nullptr); }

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

// A frame's class scores as results.json holds them: areas [px^2] (RESULTS_SCHEMA.md).
Json SemanticJson(const SemanticScores& s) {
  Json confusion = Json::object(), gt = Json::object(), predicted = Json::object();
  for (size_t g = 0; g < kSemanticClasses.size(); ++g) {
    Json row = Json::object();
    for (int p = 0; p < kSemanticColumns; ++p) {
      row[p + 1 < kSemanticColumns ? kSemanticClasses[p] : "none"] = RoundTo(s.confusion[g][p], 3);
    }
    confusion[kSemanticClasses[g]] = row;
    gt[kSemanticClasses[g]] = RoundTo(s.gt_area[g], 3);
    predicted[kSemanticClasses[g]] = RoundTo(s.predicted_area[g], 3);
  }
  return {{"confusion", confusion}, {"gt_area", gt}, {"predicted_area", predicted},
          {"doors", {{"tp", s.door_tp}, {"fp", s.door_fp}, {"fn", s.door_fn}}}};
}

// The semantic columns of a results row: the class's intersection and union [px^2]
// (blank for "all" and without labels) and, on the door row, the door counts.
std::string SemanticCsv(const std::optional<SemanticScores>& s, const std::string& c) {
  const int k = SemanticClassIndex(c);
  if (!s || k < 0) return ",,,,";
  std::string out = Csv(s->Intersection(k), 3) + "," + Csv(s->Union(k), 3) + ",";
  if (c == "door") {
    out += std::to_string(s->door_tp) + "," + std::to_string(s->door_fp) + "," +
           std::to_string(s->door_fn);
  } else {
    out += ",,";
  }
  return out;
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

// gt.json's effective lighting plus the values the results rows carry that are scene
// fields rather than lighting: the lamp count (as scenegen builds them,
// scenegen/scene/scene_facts.h), the floor's gloss and the sensor noise.
Json FrameLighting(const PreparedFrame& frame) {
  Json l = frame.gt.lighting;
  const Json& s = frame.spec.scene_json;
  const scenegen::Scene scene = scenegen::SceneFromJson(s, frame.spec.scene, frame.spec.scene);
  l["lamp_count"] = static_cast<int>(scenegen::LampCentres(scene).size());
  // gt.json omits the sun's values when it is off; the rows carry the scene's setting.
  if (!l["sun"].contains("intensity")) l["sun"]["intensity"] = s["lighting"]["sun"]["intensity"];
  l["floor_gloss"] = s["materials"]["floor"]["gloss"];
  l["shot_noise"] = s["effects"]["shot_noise"];
  l["read_noise"] = s["effects"]["read_noise"];
  return l;
}

// Per method: semantic IoU per class over the frame set and door detection P / R / F1.
std::string FormatSemanticTable(const SuiteResult& result) {
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "\n%-18s %7s %7s %7s %7s %7s %7s %7s\n", "class IoU",
                "floor", "ceiling", "wall", "door", "door.P", "door.R", "door.F1");
  out << buf;
  for (const std::string& m : result.methods) {
    const std::optional<SemanticScores> s = SumSemantics(result, m);
    if (!s) {
      std::snprintf(buf, sizeof(buf), "%-18s (no region classes)\n", m.c_str());
    } else {
      auto v = [](double x) { return std::isfinite(x) ? Csv(x, 3) : std::string("-"); };
      std::snprintf(buf, sizeof(buf), "%-18s %7s %7s %7s %7s %7s %7s %7s\n", m.c_str(),
                    v(s->Iou(0)).c_str(), v(s->Iou(1)).c_str(), v(s->Iou(2)).c_str(),
                    v(s->Iou(3)).c_str(), v(s->DoorPrecision()).c_str(),
                    v(s->DoorRecall()).c_str(), v(s->DoorF1()).c_str());
    }
    out << buf;
  }
  out << "(class IoU: pixel IoU of each class, intersections and unions summed over frames; "
         "doors: one-to-one at IoU >= 0.5)\n";
  return out.str();
}

}  // namespace

bool EvalOptions::Check(std::string* error) const {
  auto fail = [&](const std::string& e) {
    if (error) *error = e;
    return false;
  };
  if (methods.empty()) return fail("no methods to evaluate");
  for (const std::string& m : methods) {
    if (!IsMethodName(m)) {
      return fail("unknown method '" + m + "' (valid: " + JoinStrings(EvalMethodNames(), ", ") + ")");
    }
  }
  if (repeats < 1) return fail("--repeats must be >= 1, got " + std::to_string(repeats));
  LINESEG_OPTION_NESTED(regions);
  LINESEG_OPTION_NESTED(semantic);
  LINESEG_OPTION_NESTED(lines);
  return true;
}

MethodFrameResult ScoreSegmentation(const scenegen::GroundTruth& gt, const Segmentation& s,
                                    bool has_lines, const EvalOptions& options) {
  MethodFrameResult out;
  const std::vector<GroundTruthObject> objects = MetricObjects(gt);
  out.regions = ScoreRegions(objects, s.regions, options.regions);
  const RegionScores& rs = out.regions;

  for (const std::string& c : kResultClasses) {
    ClassScore m;
    if (c == "all") {
      m = rs.all;
    } else {
      const auto it = rs.classes.find(c);
      if (it != rs.classes.end()) m = it->second;
    }
    if (m.objects == 0) {
      m.mean_iou = m.covering = m.recall = m.mean_over_segmentation =
          m.mean_under_segmentation = kNaN;
    }
    out.classes[c] = m;
  }
  out.has_lines = has_lines;
  if (has_lines) {
    std::vector<LineSegment> truth;
    for (const scenegen::GtLine& l : gt.lines) truth.push_back(l.segment);
    out.lines = ScoreLines(truth, s.lines, options.lines);
  }
  const bool labelled = std::any_of(s.regions.begin(), s.regions.end(),
                                    [](const Region& r) { return r.label.has_value(); });
  if (labelled) {
    SemanticMetricOptions semantic = options.semantic;
    semantic.min_object_area_px2 = options.regions.min_object_area_px2;
    out.semantics = ScoreSemantics(objects, s.regions, semantic);
  }
  out.n_regions = static_cast<int>(s.regions.size());
  out.n_lines = static_cast<int>(s.lines.size());
  out.timing_ms = TimingMap(s.timing_ms);
  return out;
}

SuiteResult EvaluateFrames(const std::vector<FrameSpec>& frames, const fs::path& frames_dir,
                           const fs::path& out_dir, const EvalOptions& options,
                           const std::function<void(int, int)>& progress) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (frames.empty()) throw Error("no frames to evaluate");
  SuiteResult result;
  result.methods = options.methods;
  result.oracle = options.oracle;
  for (const std::string& m : options.methods)
    result.params[m] = MethodParamsJson(m, options.params);  // bad parameters fail first
  FramePreparer preparer(frames_dir);
  for (size_t i = 0; i < frames.size(); ++i) {
    const PreparedFrame frame = preparer.Prepare(frames[i]);
    FrameResult fr;
    fr.spec = frame.spec;
    fr.image = RelativeTo(frame.dir / "image.png", out_dir);
    fr.gt = RelativeTo(frame.dir / "gt.json", out_dir);
    fr.lighting = FrameLighting(frame);
    for (const std::string& m : options.methods) {
      std::vector<std::map<std::string, double>> runs;
      Segmentation s;
      for (int r = 0; r < options.repeats; ++r) {
        s = RunMethod(m, frame.image, options.params);
        runs.push_back(TimingMap(s.timing_ms));
      }
      MethodFrameResult mr = ScoreSegmentation(frame.gt, s, MethodHasLines(m), options);
      if (options.oracle && (options.oracle_sweeps || frame.spec.sweep == SweepAxis::kNone)) {
        const MethodOptions method_options = MethodOptionsOf(m, options.params);
        mr.oracle = ComputeFrameOracle(frame.gt, frame.image, s, mr.regions,
                                       MethodHasLines(m) ? &method_options.paper : nullptr,
                                       options.regions);
      }
      for (auto& [stage, ms] : mr.timing_ms) {
        std::vector<double> samples;
        for (const auto& run : runs) samples.push_back(run.at(stage));
        ms = Median(samples);
      }
      if (options.write_segmentations) {
        std::string file_name = m;
        for (char& c : file_name)
          if (c == ':') c = '_';
        const fs::path file =
            out_dir / "segmentations" / FrameDirName(frame.spec) / (file_name + ".json");
        fs::create_directories(file.parent_path());
        s.image = fs::absolute(frame.dir / "image.png").string();
        WriteSegmentation(file, s);
        mr.segmentation_file = RelativeTo(file, out_dir);
      }
      fr.methods[m] = std::move(mr);
    }
    result.frames.push_back(std::move(fr));
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(frames.size()));
  }
  result.software = {{"opencv", CV_VERSION}, {"gl_renderer", preparer.GlRenderer()}};
  return result;
}

Json ResultsToJson(const SuiteResult& result) {
  Json frames = Json::array();
  for (const FrameResult& f : result.frames) {
    Json methods = Json::object();
    for (const auto& [name, m] : f.methods) {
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
      jm["semantic"] = m.semantics ? SemanticJson(*m.semantics) : Json(nullptr);
      methods[name] = jm;
    }
    frames.push_back({{"scene", f.spec.scene},
                      {"sweep", SweepAxisName(f.spec.sweep)},
                      {"sweep_value", f.spec.sweep_value},
                      {"lighting", f.lighting},
                      {"image", f.image},
                      {"gt", f.gt},
                      {"methods", methods}});
  }
  Json params = Json::object();
  for (const auto& [m, p] : result.params) params[m] = p;
  return {{"schema", kResultsSchema}, {"suite", result.suite},     {"methods", result.methods},
          {"params", params},         {"software", result.software}, {"oracle", result.oracle},
          {"frames", frames}};
}

std::string ResultsToCsv(const SuiteResult& result) {
  struct Row {
    std::string sweep;
    double sweep_value;
    std::string scene, method, cls, text;
  };
  std::vector<Row> rows;
  for (const FrameResult& f : result.frames) {
    const Json& L = f.lighting;
    const std::string lighting =
        Csv(LightingValue(L, {"exposure"})) + "," + Csv(LightingValue(L, {"color_temperature_k"})) +
        "," + Csv(LightingValue(L, {"lamp_count"}), 0) + "," +
        Csv(LightingValue(L, {"lamp_intensity"})) + "," +
        Csv(LightingValue(L, {"sun", "enabled"}), 0) + "," +
        Csv(LightingValue(L, {"sun", "intensity"})) + "," + Csv(LightingValue(L, {"floor_gloss"})) +
        "," + Csv(LightingValue(L, {"shot_noise"})) + "," + Csv(LightingValue(L, {"read_noise"}));
    for (const auto& [name, m] : f.methods) {
      const bool stages = MethodHasLines(name);
      std::string timing = Csv(m.timing_ms.at("total"), 3);
      for (const std::string& st : kStages)
        timing += "," + (stages || st == "preprocess" ? Csv(m.timing_ms.at(st), 3) : "");
      const std::string lines = m.has_lines ? Csv(m.lines.Recall()) + "," +
                                                  Csv(m.lines.Precision()) + "," + Csv(m.lines.F())
                                            : ",,";
      for (const std::string& c : kResultClasses) {
        const ClassScore& cm = m.classes.at(c);
        std::ostringstream t;
        t << SweepAxisName(f.spec.sweep) << "," << Csv(f.spec.sweep_value) << "," << f.spec.scene << "," << name
          << "," << c << "," << cm.objects << "," << cm.excluded_small << "," << Csv(cm.mean_iou)
          << "," << Csv(cm.covering) << "," << Csv(cm.recall) << "," << Csv(cm.mean_over_segmentation) << ","
          << Csv(cm.mean_under_segmentation) << "," << lines << "," << m.n_regions << "," << m.n_lines << ","
          << timing << "," << lighting;
        const OracleRow o = m.oracle ? OracleRowOf(*m.oracle, c) : OracleRow{};
        t << "," << Csv(o.gt_lines) << "," << Csv(o.detected_lines) << "," << Csv(o.kept_faces)
          << "," << Csv(o.loss.holes) << "," << Csv(o.loss.fragments) << ","
          << Csv(o.loss.absorbed) << "," << Csv(o.loss.spill) << ","
          << SemanticCsv(m.semantics, c);
        rows.push_back({SweepAxisName(f.spec.sweep), f.spec.sweep_value, f.spec.scene, name, c, t.str()});
      }
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return std::tie(a.sweep, a.sweep_value, a.scene, a.method, a.cls) <
           std::tie(b.sweep, b.sweep_value, b.scene, b.method, b.cls);
  });
  std::string out = std::string("# schema=") + kResultsSchema + "\n";
  out +=
      "sweep,sweep_value,scene,method,class,n_objects,n_excluded,mean_iou,covering,recall_50,"
      "over_seg,under_seg,line_recall,line_precision,line_f,n_regions,n_lines,ms_total,"
      "ms_preprocess,ms_edges,ms_lines,ms_intersections,ms_polygons,ms_homogeneity,ms_merge,"
      "exposure,color_temperature_k,lamp_count,lamp_intensity,sun_enabled,sun_intensity,"
      "floor_gloss,shot_noise,read_noise,";
  out += kOracleCsvColumns;
  out += ",sem_intersection,sem_union,door_tp,door_fp,door_fn\n";
  for (const Row& r : rows) out += r.text + "\n";
  return out;
}

std::string FormatSummaryTable(const SuiteResult& result) {
  std::ostringstream out;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%-18s %7s %7s %7s %7s %7s %7s %7s %8s\n", "method", "floor",
                "ceiling", "wall", "door", "all", "l.rec", "l.prec", "ms");
  out << buf;
  for (const std::string& m : result.methods) {
    std::map<std::string, std::pair<double, int>> iou;
    LineScores lines;
    std::vector<double> ms;
    for (const FrameResult& f : result.frames) {
      const MethodFrameResult& r = f.methods.at(m);
      for (const auto& [c, cm] : r.classes) {
        if (cm.objects == 0) continue;
        iou[c].first += cm.mean_iou;
        ++iou[c].second;
      }
      lines += r.lines;
      ms.push_back(r.timing_ms.at("total"));
    }
    auto mean = [&](const std::string& c) -> std::string {
      const auto it = iou.find(c);
      return it == iou.end() ? "-" : Csv(it->second.first / it->second.second, 3);
    };
    const bool has_lines = MethodHasLines(m);
    std::snprintf(buf, sizeof(buf), "%-18s %7s %7s %7s %7s %7s %7s %7s %8.1f\n", m.c_str(),
                  mean("floor").c_str(), mean("ceiling").c_str(), mean("wall").c_str(),
                  mean("door").c_str(), mean("all").c_str(),
                  has_lines ? Csv(lines.Recall(), 3).c_str() : "-",
                  has_lines ? Csv(lines.Precision(), 3).c_str() : "-", Median(ms));
    out << buf;
  }
  std::snprintf(buf, sizeof(buf),
                "(%zu frames; IoU: mean over frames of the per-frame class mean, Hungarian "
                "one-to-one; lines: length-weighted over frames, 2 px / 5 deg; ms: median "
                "total per frame)\n",
                result.frames.size());
  out << buf;
  out << FormatSemanticTable(result);
  return out.str();
}

std::optional<SemanticScores> SumSemantics(const SuiteResult& result, const std::string& method) {
  std::optional<SemanticScores> sum;
  for (const FrameResult& f : result.frames) {
    const auto it = f.methods.find(method);
    if (it == f.methods.end() || !it->second.semantics) continue;
    if (!sum) sum.emplace();
    sum->Add(*it->second.semantics);
  }
  return sum;
}

}  // namespace lineseg::eval
