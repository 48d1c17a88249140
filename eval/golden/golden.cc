#include "eval/golden/golden.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include "core/error.h"
#include "core/version.h"
#include "core/file_io.h"
#include "core/json_io.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
const char* kSuiteMean = "(suite mean)";

std::string Fixed(double v, int decimals = 4) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

// Mean of each metric over the scenes present in both.
std::map<std::string, double> SharedMeans(const Golden& a, const Golden& b, bool of_a) {
  std::map<std::string, std::pair<double, int>> sums;
  for (const auto& [scene, ma] : a.metrics) {
    const auto it = b.metrics.find(scene);
    if (it == b.metrics.end()) continue;
    for (const auto& [metric, va] : ma) {
      const auto jt = it->second.find(metric);
      if (jt == it->second.end()) continue;
      auto& s = sums[metric];
      s.first += of_a ? va : jt->second;
      ++s.second;
    }
  }
  std::map<std::string, double> out;
  for (const auto& [metric, s] : sums) out[metric] = s.first / s.second;
  return out;
}

}  // namespace

const std::vector<GoldenSuite>& GoldenSuites() {
  static const std::vector<GoldenSuite> suites = {
      {"default", "scenes", 0, 1},
      {"seeds", "", 6, 7},
  };
  return suites;
}

const GoldenSuite& FindGoldenSuite(const std::string& name) {
  std::string valid;
  for (const GoldenSuite& s : GoldenSuites()) {
    if (s.name == name) return s;
    valid += (valid.empty() ? "" : ", ") + s.name;
  }
  throw Error("unknown golden suite '" + name + "' (valid: " + valid + ")");
}

SuiteSpec SuiteSpecOf(const GoldenSuite& suite, const fs::path& source_dir) {
  SuiteSpec spec;
  if (!suite.scenes_subdir.empty()) spec.scenes_dir = source_dir / suite.scenes_subdir;
  spec.random_count = suite.random_count;
  spec.random_seed = suite.random_seed;
  return spec;
}

const std::vector<std::string>& GoldenMethods() {
  static const std::vector<std::string> methods = {"lineseg", "paper", "issa"};
  return methods;
}

std::map<std::string, double> GatedMetrics(const MethodFrameResult& r) {
  std::map<std::string, double> m;
  for (const auto& [c, cm] : r.classes) {
    if (cm.objects == 0) continue;
    m[c + ".mean_iou"] = cm.mean_iou;
    if (c == "all") {
      m["all.covering"] = cm.covering;
      m["all.recall_50"] = cm.recall;
    }
  }
  if (r.has_lines) {
    m["lines.recall"] = r.lines.Recall();
    m["lines.precision"] = r.lines.Precision();
  }
  // Region classes: the frame's class IoU for each structural class it shows.
  if (r.semantics) {
    for (int c = 0; c < 4; ++c) {
      if (r.semantics->gt_area[c] <= 0.0) continue;
      m[std::string("semantic.") + kSemanticClasses[c] + ".iou"] = r.semantics->Iou(c);
    }
  }
  for (auto& [k, v] : m) v = RoundTo(v, 4);
  return m;
}

Golden MakeGolden(const SuiteResult& result, const std::string& method, const GoldenSuite& suite,
                  const EvalOptions& options) {
  Golden g;
  g.producer_version = kVersion;
  g.suite = suite.name;
  g.method = method;
  g.suite_definition = {{"scenes", suite.scenes_subdir},
                        {"random_count", suite.random_count},
                        {"random_seed", suite.random_seed}};
  g.params = result.params.at(method);
  g.scoring = {{"min_object_area_px2", options.regions.min_object_area_px2},
               {"recall_min_iou", options.regions.recall_min_iou},
               {"line_max_distance_px", options.lines.max_distance_px},
               {"line_max_angle_deg", options.lines.max_angle_deg}};
  for (const FrameResult& f : result.frames) {
    const std::string name = FrameDirName(f.spec);
    const MethodFrameResult& r = f.methods.at(method);
    g.metrics[name] = GatedMetrics(r);
    g.ms_total[name] = RoundTo(r.timing_ms.at("total"), 1);
  }
  return g;
}

nlohmann::ordered_json GoldenToJson(const Golden& g) {
  // The top level in reading order (schema first); below it nlohmann::json's std::map keeps
  // keys sorted, so a diff of two goldens lines up. No timing: a regression file holds only
  // what the gate compares and what produced it.
  nlohmann::ordered_json scenes = nlohmann::ordered_json::object();
  for (const auto& [scene, metrics] : g.metrics) {
    Json m = Json::object();
    for (const auto& [k, v] : metrics) m[k] = v;
    scenes[scene] = {{"metrics", m}};
  }
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["schema"] = kGoldenSchema;
  j["producer"] = {{"program", "lineseg"}, {"version", g.producer_version}};
  j["suite"] = g.suite;
  j["method"] = g.method;
  j["suite_definition"] = g.suite_definition;
  j["params"] = g.params;
  j["scoring"] = g.scoring;
  j["scenes"] = scenes;
  return j;
}

Golden GoldenFromJson(const Json& j, const std::string& where, bool read_v1) {
  if (!j.is_object() || !j.contains("schema"))
    throw Error(where + ": not a golden file (no \"schema\"; expected " + kGoldenSchema + ")");
  const bool v1 = j.at("schema") == "lineseg.golden/1";
  if (v1 && !read_v1) {
    throw Error(where + ": lineseg.golden/1 (with timings, without the producing version and "
                "with an incomplete parameter set) is no longer read; expected " +
                std::string(kGoldenSchema) + ": re-earn it with `lineseg golden update`");
  }
  if (!v1) RequireSchema(j, kGoldenSchema, where);
  Golden g;
  try {
    if (!v1) g.producer_version = j.at("producer").at("version").get<std::string>();
    g.suite = j.at("suite").get<std::string>();
    g.method = j.at("method").get<std::string>();
    g.suite_definition = j.at("suite_definition");
    g.params = j.at("params");
    g.scoring = j.at("scoring");
    for (const auto& [scene, s] : j.at("scenes").items()) {
      for (const auto& [metric, v] : s.at("metrics").items()) {
        if (!v.is_number())
          throw Error(where + ": scenes." + scene + ".metrics." + metric + " is not a number");
        g.metrics[scene][metric] = v.get<double>();
      }
      g.metrics[scene];  // a scene with no metric still counts as seen
    }
  } catch (const Json::exception& e) {
    throw Error(where + ": malformed golden file: " + e.what());
  }
  // A golden of no scene would pass every check without comparing anything.
  if (g.metrics.empty()) throw Error(where + ": \"scenes\" is empty; a golden needs scenes");
  return g;
}

Golden ReadGolden(const fs::path& path, bool read_v1) {
  if (!fs::exists(path)) throw Error(path.string() + ": no golden file (run lineseg golden update --allow-new)");
  Golden g = GoldenFromJson(ReadJsonFile(path), path.string(), read_v1);
  // golden/<suite>/<method>.json: a golden copied to another place would be compared
  // against another method's or suite's results.
  const std::string suite = path.parent_path().filename().string();
  const std::string method = path.stem().string();
  if (g.suite != suite || g.method != method) {
    throw Error(path.string() + ": the golden of suite '" + g.suite +
                "' method '" + g.method + "' is filed as suite '" + suite + "' method '" +
                method + "' (golden/<suite>/<method>.json)");
  }
  return g;
}

fs::path GoldenPath(const fs::path& golden_dir, const std::string& suite, const std::string& method) {
  return golden_dir / suite / (method + ".json");
}

// The dotted paths where two option trees differ (a key in one only, or another value).
std::vector<std::string> DifferingOptions(const Json& a, const Json& b, const std::string& path) {
  if (a.is_object() && b.is_object()) {
    std::vector<std::string> out;
    std::set<std::string> keys;
    for (const auto& [k, v] : a.items()) keys.insert(k);
    for (const auto& [k, v] : b.items()) keys.insert(k);
    for (const std::string& k : keys) {
      const std::string p = path + "." + k;
      if (!a.contains(k) || !b.contains(k)) {
        out.push_back(p + (a.contains(k) ? " (only in the golden)" : " (not in the golden)"));
        continue;
      }
      for (const std::string& d : DifferingOptions(a.at(k), b.at(k), p)) out.push_back(d);
    }
    return out;
  }
  if (a == b) return {};
  return {path + ": " + JsonExcerpt(a) + " -> " + JsonExcerpt(b)};
}

GoldenCheck CheckGolden(const Golden& golden, const Golden& fresh, const GoldenTolerance& tol) {
  GoldenCheck c;
  c.params_differ = golden.params != fresh.params || golden.scoring != fresh.scoring;
  c.differing_params = DifferingOptions(golden.params, fresh.params, "params");
  for (const std::string& s : DifferingOptions(golden.scoring, fresh.scoring, "scoring"))
    c.differing_params.push_back(s);
  for (const auto& [scene, metrics] : golden.metrics) {
    const auto it = fresh.metrics.find(scene);
    if (it == fresh.metrics.end()) {
      c.missing.push_back(scene);
      continue;
    }
    for (const auto& [metric, g] : metrics) {
      const auto jt = it->second.find(metric);
      if (jt == it->second.end()) {
        c.missing.push_back(scene + " " + metric);
        continue;
      }
      const double f = jt->second;
      if (f < g - tol.per_scene) c.fell.push_back({scene, metric, g, f, tol.per_scene});
      if (f > g + tol.per_scene) c.improved.push_back({scene, metric, g, f, tol.per_scene});
    }
  }
  for (const auto& [scene, m] : fresh.metrics)
    if (!golden.metrics.count(scene)) c.new_scenes.push_back(scene);
  const auto old_means = SharedMeans(golden, fresh, true);
  const auto new_means = SharedMeans(golden, fresh, false);
  for (const auto& [metric, g] : old_means) {
    const double f = new_means.at(metric);
    if (f < g - tol.suite_mean) c.fell.push_back({kSuiteMean, metric, g, f, tol.suite_mean});
    if (f > g + tol.suite_mean) c.improved.push_back({kSuiteMean, metric, g, f, tol.suite_mean});
  }
  return c;
}

std::string FormatGoldenCheck(const Golden& golden, const GoldenCheck& c) {
  std::string out;
  char buf[256];
  const std::string what = "golden " + golden.suite + "/" + golden.method;
  auto table = [&](const std::vector<MetricChange>& rows, const char* change) {
    std::snprintf(buf, sizeof(buf), "  %-34s %-18s %8s %8s %8s %8s\n", "scene", "metric", "golden",
                  "now", change, "tol");
    out += buf;
    for (const MetricChange& r : rows) {
      std::snprintf(buf, sizeof(buf), "  %-34s %-18s %8.4f %8.4f %+8.4f %8.4f\n", r.scene.c_str(),
                    r.metric.c_str(), r.golden, r.fresh, r.fresh - r.golden, r.tolerance);
      out += buf;
    }
  };
  if (!c.fell.empty()) {
    out += what + ": FAILED, " + std::to_string(c.fell.size()) +
           " metric(s) fell below golden by more than the tolerance:\n";
    table(c.fell, "change");
  }
  if (!c.missing.empty()) {
    out += what + ": FAILED, no longer evaluated:";
    for (const std::string& m : c.missing) out += " [" + m + "]";
    out += "\n";
  }
  if (!c.improved.empty()) {
    out += what + ": " + std::to_string(c.improved.size()) +
           " metric(s) improved beyond the tolerance; the golden is stale (lineseg golden "
           "update --suite " + golden.suite + " --methods " + golden.method + "):\n";
    table(c.improved, "change");
  }
  if (!c.new_scenes.empty()) {
    out += what + ": not gated, scenes without golden values (lineseg golden update --allow-new):";
    for (const std::string& s : c.new_scenes) out += " " + s;
    out += "\n";
  }
  if (c.params_differ) {
    out += what + ": note: the parameters or scoring differ from those that produced the golden:\n";
    constexpr size_t kShown = 8;
    for (size_t i = 0; i < c.differing_params.size() && i < kShown; ++i)
      out += "  " + c.differing_params[i] + "\n";
    if (c.differing_params.size() > kShown)
      out += "  ... and " + std::to_string(c.differing_params.size() - kShown) + " more\n";
  }
  if (c.Passed()) out += what + ": passed (" + std::to_string(golden.metrics.size()) + " scenes)\n";
  return out;
}

std::string DiffGoldens(const Golden* old_golden, const Golden& fresh) {
  std::string out;
  char buf[256];
  const Golden empty;
  const Golden& old = old_golden ? *old_golden : empty;
  std::set<std::string> scenes;
  for (const auto& [s, m] : old.metrics) scenes.insert(s);
  for (const auto& [s, m] : fresh.metrics) scenes.insert(s);
  for (const std::string& scene : scenes) {
    const auto o = old.metrics.find(scene);
    const auto n = fresh.metrics.find(scene);
    if (o == old.metrics.end()) {
      out += "  + " + scene + " (new scene)\n";
      continue;
    }
    if (n == fresh.metrics.end()) {
      out += "  - " + scene + " (removed)\n";
      continue;
    }
    std::set<std::string> keys;
    for (const auto& [k, v] : o->second) keys.insert(k);
    for (const auto& [k, v] : n->second) keys.insert(k);
    for (const std::string& k : keys) {
      const bool ho = o->second.count(k), hn = n->second.count(k);
      const double vo = ho ? o->second.at(k) : NAN, vn = hn ? n->second.at(k) : NAN;
      if (ho && hn && vo == vn) continue;
      std::snprintf(buf, sizeof(buf), "  %s %s: %s -> %s", scene.c_str(), k.c_str(),
                    ho ? Fixed(vo).c_str() : "(none)", hn ? Fixed(vn).c_str() : "(none)");
      out += buf;
      if (ho && hn) out += " (" + std::string(vn >= vo ? "+" : "") + Fixed(vn - vo) + ")";
      out += "\n";
    }
  }
  if (old_golden && old_golden->params != fresh.params) out += "  (parameters changed)\n";
  return out;
}

std::vector<std::string> NewScenes(const Golden* old_golden, const Golden& fresh) {
  std::vector<std::string> out;
  for (const auto& [s, m] : fresh.metrics)
    if (!old_golden || !old_golden->metrics.count(s)) out.push_back(s);
  return out;
}

void WriteGoldensAtomically(const std::vector<std::pair<fs::path, Golden>>& files) {
  std::vector<std::pair<fs::path, fs::path>> written;  // temporary -> final
  try {
    for (const auto& [path, golden] : files) {
      fs::create_directories(path.parent_path());
      const fs::path tmp = TemporarySibling(path);
      std::ofstream out(tmp);
      out << GoldenToJson(golden).dump(2) << "\n";
      out.close();
      if (!out) throw Error(tmp.string() + ": cannot write");
      written.emplace_back(tmp, path);
    }
  } catch (...) {
    for (const auto& [tmp, path] : written) fs::remove(tmp);
    throw;
  }
  for (const auto& [tmp, path] : written) fs::rename(tmp, path);
}

}  // namespace lineseg::eval
