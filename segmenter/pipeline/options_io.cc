#include "segmenter/pipeline/options_io.h"

#include <functional>
#include <map>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace lineseg {
namespace {

using Json = nlohmann::json;

struct Field {
  std::string section, key;
  std::function<Json()> get;
  std::function<void(const Json&, const std::string&)> set;
};

template <typename T>
Field Number(const char* section, const char* key, T* value) {
  return {section, key, [value] { return Json(*value); },
          [value](const Json& j, const std::string& where) {
            if (!j.is_number()) throw Error(where + " must be a number, got " + j.dump());
            if constexpr (std::is_integral_v<T>) {
              if (!j.is_number_integer() && j.get<double>() != static_cast<T>(j.get<double>())) {
                throw Error(where + " must be an integer, got " + j.dump());
              }
              *value = static_cast<T>(j.get<double>());
            } else {
              *value = j.get<T>();
            }
          }};
}

Field Bool(const char* section, const char* key, bool* value) {
  return {section, key, [value] { return Json(*value); },
          [value](const Json& j, const std::string& where) {
            if (!j.is_boolean()) throw Error(where + " must be true or false, got " + j.dump());
            *value = j.get<bool>();
          }};
}

template <typename E>
Field Enum(const char* section, const char* key, E* value,
           std::vector<std::pair<E, std::string>> names) {
  return {section, key,
          [value, names] {
            for (const auto& [e, n] : names) {
              if (e == *value) return Json(n);
            }
            return Json("?");
          },
          [value, names](const Json& j, const std::string& where) {
            std::string allowed;
            for (const auto& [e, n] : names) {
              if (j.is_string() && j.get<std::string>() == n) {
                *value = e;
                return;
              }
              allowed += (allowed.empty() ? "\"" : ", \"") + n + "\"";
            }
            throw Error(where + " must be one of " + allowed + ", got " + j.dump());
          }};
}

std::vector<Field> Fields(PaperSegmenterOptions* o) {
  PreprocessOptions& pre = o->lines.preprocess;
  EdgeOptions& ed = o->lines.edges;
  ThinningOptions& th = o->lines.thinning;
  ChainOptions& ch = o->lines.chains;
  LineFitOptions& fit = o->lines.fit;
  ArrangementOptions& ar = o->polygons.arrangement;
  HomogeneityOptions& ho = o->polygons.homogeneity;
  MergeOptions& me = o->polygons.merge;
  ObjectsOptions& ob = o->polygons.objects;
  return {
      Number("preprocess", "smoothing_sigma_px", &pre.smoothing_sigma_px),
      Bool("preprocess", "smooth_yuv", &pre.smooth_yuv),
      Number("preprocess", "exposure_min_median", &pre.exposure_min_median),
      Number("preprocess", "exposure_max_median", &pre.exposure_max_median),
      Number("preprocess", "exposure_max_gain", &pre.exposure_max_gain),
      Bool("preprocess", "exposure_for_lines", &pre.exposure_for_lines),
      Enum("edges", "mode", &ed.mode,
           {{CannyThresholdMode::kAbsolute, "absolute"},
            {CannyThresholdMode::kMedianRelative, "median_relative"}}),
      Number("edges", "low_threshold", &ed.low_threshold),
      Number("edges", "high_threshold", &ed.high_threshold),
      Number("edges", "low_ratio", &ed.low_ratio),
      Number("edges", "high_ratio", &ed.high_ratio),
      Number("edges", "min_low_threshold", &ed.min_low_threshold),
      Number("edges", "aperture_size", &ed.aperture_size),
      Bool("edges", "l2_gradient", &ed.l2_gradient),
      Number("edges", "noise_low_factor", &ed.noise_low_factor),
      Number("edges", "noise_high_factor", &ed.noise_high_factor),
      Number("edges", "noise_free_sigma", &ed.noise_free_sigma),
      Bool("thinning", "remove_staircase", &th.remove_staircase),
      Number("thinning", "max_rounds", &th.max_rounds),
      Number("chains", "curvature_span_points", &ch.curvature_span_points),
      Number("chains", "max_string_height_px", &ch.max_string_height_px),
      Number("chains", "min_length_points", &ch.min_length_points),
      Enum("fit", "method", &fit.method,
           {{LineFitMethod::kTotalLeastSquares, "total_least_squares"},
            {LineFitMethod::kTwoForm, "two_form"}}),
      Bool("fit", "split_chains", &fit.split_chains),
      Number("fit", "split_max_distance_px", &fit.split_max_distance_px),
      Number("fit", "min_points", &fit.min_points),
      Bool("fit", "merge_collinear", &fit.merge_collinear),
      Number("fit", "merge_max_angle_deg", &fit.merge_max_angle_deg),
      Number("fit", "merge_max_offset_px", &fit.merge_max_offset_px),
      Number("fit", "merge_max_gap_px", &fit.merge_max_gap_px),
      Number("fit", "merge_max_rms_px", &fit.merge_max_rms_px),
      Number("fit", "merge_min_support", &fit.merge_min_support),
      Number("fit", "min_length_px", &fit.min_length_px),
      Number("arrangement", "merge_distance_px", &ar.merge_distance_px),
      Number("arrangement", "snap_distance_px", &ar.snap_distance_px),
      Number("arrangement", "min_support_fraction", &ar.min_support_fraction),
      Number("arrangement", "min_segment_length_px", &ar.min_segment_length_px),
      Bool("arrangement", "split_crossings", &ar.split_crossings),
      Number("homogeneity", "weight_y", &ho.weight_y),
      Number("homogeneity", "weight_u", &ho.weight_u),
      Number("homogeneity", "weight_v", &ho.weight_v),
      Number("homogeneity", "k", &ho.k),
      Number("homogeneity", "sigma_scale", &ho.sigma_scale),
      Number("homogeneity", "min_homogeneity", &ho.min_homogeneity),
      Number("homogeneity", "min_pixels", &ho.min_pixels),
      Number("homogeneity", "noise_factor", &ho.noise_factor),
      Number("merge", "weight_y", &me.weight_y),
      Number("merge", "weight_u", &me.weight_u),
      Number("merge", "weight_v", &me.weight_v),
      Number("merge", "max_colour_distance", &me.max_colour_distance),
      Bool("merge", "compare_region_means", &me.compare_region_means),
      Enum("merge", "rule", &me.rule,
           {{MergeRule::kPaper, "paper"}, {MergeRule::kEvidence, "evidence"}}),
      Number("merge", "step_offset_px", &me.step.offset_px),
      Number("merge", "step_spacing_px", &me.step.spacing_px),
      Bool("merge", "step_detrend", &me.step.detrend),
      Number("merge", "min_step", &me.min_step),
      Number("merge", "region_scale", &me.region_scale),
      Number("merge", "max_step", &me.max_step),
      Number("merge", "max_supported_step", &me.max_supported_step),
      Number("merge", "max_region_distance", &me.max_region_distance),
      Number("merge", "noise_factor", &me.noise_factor),
      Bool("merge", "include_failed_faces", &me.include_failed_faces),
      Bool("merge", "attach_small_faces", &me.attach_small_faces),
      Number("objects", "min_region_pixels", &ob.min_region_pixels),
      Number("objects", "collinear_tolerance_px", &ob.collinear_tolerance_px),
      Bool("pipeline", "validate", &o->polygons.validate),
      Number("pipeline", "max_megapixels", &o->max_megapixels),
  };
}

void SetField(PaperSegmenterOptions* options, const std::string& section, const std::string& key,
              const Json& value, const std::string& where) {
  std::vector<Field> fields = Fields(options);
  bool section_known = false;
  std::string keys;
  for (Field& f : fields) {
    if (f.section != section) continue;
    section_known = true;
    if (f.key == key) {
      f.set(value, where);
      return;
    }
    keys += (keys.empty() ? "" : ", ") + f.key;
  }
  if (!section_known) {
    std::string sections;
    for (const Field& f : fields) {
      if (sections.find(f.section) == std::string::npos) {
        sections += (sections.empty() ? "" : ", ") + f.section;
      }
    }
    throw Error(where + ": unknown section \"" + section + "\" (known: " + sections + ")");
  }
  throw Error(where + ": unknown option \"" + section + "." + key + "\" (known in " + section +
              ": " + keys + ")");
}

void CheckOrThrow(const PaperSegmenterOptions& options, const std::string& where) {
  std::string error;
  if (!options.Check(&error)) throw Error(where + ": " + error);
}

}  // namespace

Json OptionsToJson(const PaperSegmenterOptions& options) {
  PaperSegmenterOptions copy = options;
  Json j = Json::object();
  for (const Field& f : Fields(&copy)) j[f.section][f.key] = f.get();
  return j;
}

void ApplyOptionsJson(const Json& j, const std::string& where, PaperSegmenterOptions* options) {
  if (!j.is_object()) throw Error(where + " must be a JSON object of option sections");
  for (const auto& [section, values] : j.items()) {
    if (!values.is_object()) {
      throw Error(where + "." + section + " must be an object of options, got " + values.dump());
    }
    for (const auto& [key, value] : values.items()) {
      SetField(options, section, key, value, where + "." + section + "." + key);
    }
  }
  CheckOrThrow(*options, where);
}

void ApplyOptionAssignment(const std::string& assignment, PaperSegmenterOptions* options) {
  const size_t eq = assignment.find('=');
  const size_t dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
    throw Error("--set \"" + assignment + "\": expected section.option=value");
  }
  const std::string section = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string text = assignment.substr(eq + 1);
  Json value = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) value = text;
  SetField(options, section, key, value, "--set " + section + "." + key);
  CheckOrThrow(*options, "--set " + assignment);
}

}  // namespace lineseg
