#include "eval/speed/speed_comparison.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include "core/error.h"
#include "eval/metrics/timing.h"

namespace lineseg {

SpeedComparison CompareSpeed(const std::vector<BenchFrame>& frames,
                             const std::vector<BenchEntry>& entries, int runs) {
  if (runs < 1) throw Error("bench: runs = " + std::to_string(runs) + " must be >= 1");
  if (frames.empty()) throw Error("bench: no frames to run on");
  if (entries.empty()) throw Error("bench: no methods or line sources to run");
  for (const BenchEntry& e : entries) e.run(frames.front());  // warm-up

  const size_t n = entries.size();
  std::vector<std::vector<double>> totals(n);
  std::vector<std::vector<std::string>> stage_names(n);
  std::vector<std::map<std::string, std::vector<double>>> stages(n);
  std::vector<double> count_sum(n, 0.0);
  for (int r = 0; r < runs; ++r) {
    for (const BenchFrame& frame : frames) {
      for (size_t i = 0; i < n; ++i) {
        const TimedRun run = entries[i].run(frame);
        totals[i].push_back(run.total_ms);
        count_sum[i] += run.count;
        for (const auto& [stage, ms] : run.stages_ms) {
          if (!stages[i].count(stage)) stage_names[i].push_back(stage);
          stages[i][stage].push_back(ms);
        }
      }
    }
  }

  SpeedComparison out;
  out.frames = static_cast<int>(frames.size());
  out.runs = runs;
  out.width = frames.front().bgr.cols;
  out.height = frames.front().bgr.rows;
  for (size_t i = 0; i < n; ++i) {
    BenchRow row;
    row.group = entries[i].group;
    row.name = entries[i].name;
    row.samples = static_cast<int>(totals[i].size());
    row.median_ms = Median(totals[i]);
    row.p25_ms = Percentile(totals[i], 25.0);
    row.p75_ms = Percentile(totals[i], 75.0);
    row.min_ms = *std::min_element(totals[i].begin(), totals[i].end());
    row.max_ms = *std::max_element(totals[i].begin(), totals[i].end());
    std::vector<double> frame_medians;
    for (size_t f = 0; f < frames.size(); ++f) {
      std::vector<double> of_frame;
      for (int r = 0; r < runs; ++r) of_frame.push_back(totals[i][r * frames.size() + f]);
      frame_medians.push_back(Median(of_frame));
      if (frame_medians.back() >= row.frame_max_ms) {
        row.frame_max_ms = frame_medians.back();
        row.worst_frame = frames[f].name;
      }
    }
    row.frame_p90_ms = Percentile(frame_medians, 90.0);
    for (const std::string& stage : stage_names[i])
      row.stage_median_ms.emplace_back(stage, Median(stages[i][stage]));
    row.mean_count = count_sum[i] / row.samples;
    out.rows.push_back(std::move(row));
  }
  return out;
}

std::string FormatSpeedTable(const SpeedComparison& c, const std::string& reference) {
  std::string text;
  char line[512];
  std::snprintf(line, sizeof(line),
                "%d frames at %dx%d, %d runs each (%d samples per entry), interleaved\n",
                c.frames, c.width, c.height, c.runs, c.frames * c.runs);
  text += line;
  std::vector<std::string> groups;
  for (const BenchRow& r : c.rows)
    if (std::find(groups.begin(), groups.end(), r.group) == groups.end())
      groups.push_back(r.group);
  for (const std::string& group : groups) {
    const BenchRow* ref = nullptr;
    for (const BenchRow& r : c.rows)
      if (r.group == group && r.name == reference) ref = &r;
    std::snprintf(line, sizeof(line), "\n%-14s %10s %21s %9s %9s %8s %10s %9s   %s\n",
                  group.c_str(), "median ms", "IQR ms (p25-p75)", "frame p90", "worst",
                  "fps", ref ? ("x " + reference).c_str() : "", "count", "stage medians ms");
    text += line;
    for (const BenchRow& r : c.rows) {
      if (r.group != group) continue;
      std::string ratio;
      if (ref && ref->median_ms > 0) {
        char buf[32];
        std::snprintf(buf, sizeof(buf), "%.2f", r.median_ms / ref->median_ms);
        ratio = buf;
      }
      std::string stage_text;
      for (const auto& [stage, ms] : r.stage_median_ms) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "%s%s %.3f", stage_text.empty() ? "" : ", ",
                      stage.c_str(), ms);
        stage_text += buf;
      }
      std::snprintf(line, sizeof(line),
                    "  %-12s %10.3f %10.3f - %-8.3f %9.3f %9.3f %8.1f %10s %9.1f   %s\n",
                    r.name.c_str(), r.median_ms, r.p25_ms, r.p75_ms, r.frame_p90_ms,
                    r.frame_max_ms, FramesPerSecond(r.median_ms), ratio.c_str(),
                    r.mean_count, stage_text.c_str());
      text += line;
    }
  }
  return text;
}

Json ToJson(const SpeedComparison& c) {
  Json rows = Json::array();
  for (const BenchRow& r : c.rows) {
    Json stages = Json::object();
    for (const auto& [stage, ms] : r.stage_median_ms) stages[stage] = RoundTo(ms, 4);
    rows.push_back({{"group", r.group},
                    {"name", r.name},
                    {"samples", r.samples},
                    {"median_ms", RoundTo(r.median_ms, 4)},
                    {"p25_ms", RoundTo(r.p25_ms, 4)},
                    {"p75_ms", RoundTo(r.p75_ms, 4)},
                    {"min_ms", RoundTo(r.min_ms, 4)},
                    {"max_ms", RoundTo(r.max_ms, 4)},
                    {"frame_p90_ms", RoundTo(r.frame_p90_ms, 4)},
                    {"frame_max_ms", RoundTo(r.frame_max_ms, 4)},
                    {"worst_frame", r.worst_frame},
                    {"stage_median_ms", stages},
                    {"mean_count", RoundTo(r.mean_count, 3)}});
  }
  return {{"schema", "lineseg.bench/1"},
          {"frames", c.frames},
          {"runs", c.runs},
          {"width", c.width},
          {"height", c.height},
          {"rows", rows}};
}

std::string FormatSpeedRatios(const SpeedComparison& comparison,
                              const std::vector<SpeedRatio>& pairs) {
  const auto median_of = [&comparison](const std::string& group, const std::string& name) {
    for (const BenchRow& r : comparison.rows)
      if (r.group == group && r.name == name) return r.median_ms;
    return 0.0;
  };
  std::string out;
  char line[256];
  for (const SpeedRatio& p : pairs) {
    const double fast = median_of(p.group, p.faster), slow = median_of(p.group, p.slower);
    if (!(fast > 0 && slow > 0)) continue;
    std::snprintf(line, sizeof(line), "%s vs %s (%s): %.2fx %s\n", p.faster.c_str(),
                  p.slower.c_str(), p.group.c_str(), fast <= slow ? slow / fast : fast / slow,
                  fast <= slow ? "faster" : "slower");
    out += line;
  }
  return out.empty() ? out : "\n" + out;
}

}  // namespace lineseg
