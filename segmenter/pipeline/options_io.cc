#include "segmenter/pipeline/options_io.h"

#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/json_io.h"
#include "core/option_table.h"

namespace lineseg {
namespace {

using Json = nlohmann::json;

constexpr double kInf = kUnbounded;
constexpr bool kOpenBelow = true;  // the range excludes its minimum

BoundOption Number(const char* section, const char* key, auto* value, double min, double max,
                   const char* unit, const char* doc, bool min_exclusive = false) {
  return BindNumber(std::string(section) + "." + key, value, min, max, unit, doc, min_exclusive);
}
BoundOption Bool(const char* section, const char* key, bool* value, const char* doc) {
  return BindBool(std::string(section) + "." + key, value, doc);
}
template <typename E>
BoundOption Enum(const char* section, const char* key, E* value,
                 std::vector<std::pair<E, std::string>> names, const char* doc) {
  return BindEnum(std::string(section) + "." + key, value, std::move(names), doc);
}

std::string SectionOf(const OptionSpec& spec) { return spec.path.substr(0, spec.path.find('.')); }

// Every option of the pipeline, one function per section, in the order of the stages. The
// ranges are the stages' Check() ranges (a test holds both to each other); cross-field rules
// (high >= low, snap < merge distance, ...) stay in Check().

// The "preprocess" section.
std::vector<BoundOption> PreprocessFields(PreprocessOptions* pre) {
  return {
      Number("preprocess", "smoothing_sigma_px", &pre->smoothing_sigma_px, 0, 10, "px",
             "Gaussian smoothing of the grey image before Canny (0: none)"),
      Bool("preprocess", "smooth_yuv", &pre->smooth_yuv,
           "smooth the YUV image of the homogeneity test too"),
      Number("preprocess", "exposure_min_median", &pre->exposure_min_median, 0, 255, "levels",
             "exposure normalisation: a median luma below this is scaled up to it (0: off)"),
      Number("preprocess", "exposure_max_median", &pre->exposure_max_median, 0, 255, "levels",
             "exposure normalisation: a median luma above this is scaled down to it (255: off)"),
      Number("preprocess", "exposure_max_gain", &pre->exposure_max_gain, 1, 64, "",
             "exposure normalisation: largest gain either way"),
      Bool("preprocess", "exposure_for_lines", &pre->exposure_for_lines,
           "apply the exposure gain to the grey image of the lines too (else colour only)"),
  };
}

// The "edges" section.
std::vector<BoundOption> EdgesFields(EdgeOptions* ed) {
  return {
      Enum("edges", "mode", &ed->mode,
           {{CannyThresholdMode::kAbsolute, "absolute"},
            {CannyThresholdMode::kMedianRelative, "median_relative"}},
           "Canny thresholds: absolute levels, or ratios of the median gradient"),
      Number("edges", "low_threshold", &ed->low_threshold, 0, kInf, "",
             "absolute mode: Canny's low hysteresis threshold (gradient magnitude)"),
      Number("edges", "high_threshold", &ed->high_threshold, 0, kInf, "",
             "absolute mode: Canny's high threshold (>= low_threshold)"),
      Number("edges", "low_ratio", &ed->low_ratio, 0, kInf, "",
             "median_relative mode: low = max(min_low_threshold, low_ratio * median)",
             kOpenBelow),
      Number("edges", "high_ratio", &ed->high_ratio, 0, kInf, "",
             "median_relative mode: high = high_ratio * median (>= low_ratio)", kOpenBelow),
      Number("edges", "min_low_threshold", &ed->min_low_threshold, 0, kInf, "",
             "median_relative mode: floor of the low threshold"),
      Number("edges", "aperture_size", &ed->aperture_size, 3, 7, "",
             "Sobel aperture: 3, 5 or 7"),
      Bool("edges", "l2_gradient", &ed->l2_gradient,
           "gradient magnitude as the L2 norm (else L1)"),
      Number("edges", "noise_low_factor", &ed->noise_low_factor, 0, 1000, "",
             "low threshold at least this times the noise above noise_free_sigma (0: off)"),
      Number("edges", "noise_high_factor", &ed->noise_high_factor, 0, 1000, "",
             "high threshold at least this times the noise above noise_free_sigma (0: off)"),
      Number("edges", "noise_free_sigma", &ed->noise_free_sigma, 0, 255, "grey levels",
             "noise up to this leaves the thresholds alone"),
      Number("edges", "chroma_gain", &ed->chroma_gain, 0, 20, "",
             "also stages 2-4 on the chroma planes stretched by this (0: off)"),
      Number("edges", "chroma_noise_low_factor", &ed->chroma_noise_low_factor, 0, 1000, "",
             "chroma planes: low threshold at least this times their noise (0: off)"),
      Number("edges", "chroma_noise_high_factor", &ed->chroma_noise_high_factor, 0, 1000, "",
             "chroma planes: high threshold at least this times their noise (0: off)"),
  };
}

// The "thinning" section.
std::vector<BoundOption> ThinningFields(ThinningOptions* th) {
  return {
      Bool("thinning", "remove_staircase", &th->remove_staircase,
           "after Golay L, remove the 4-connected staircase pixels"),
      Number("thinning", "max_rounds", &th->max_rounds, 1, kInf, "",
             "upper bound on thinning rounds (each removes at least one pixel)"),
  };
}

// The "chains" section.
std::vector<BoundOption> ChainsFields(ChainOptions* ch) {
  return {
      Number("chains", "curvature_span_points", &ch->curvature_span_points, 3, 50, "points",
             "span s of the string-height curvature test"),
      Number("chains", "max_string_height_px", &ch->max_string_height_px, 0, 10, "px",
             "a chain ends before a point lifting the string height above this", kOpenBelow),
      Number("chains", "min_length_points", &ch->min_length_points, 2, 100000, "points",
             "shorter chains are dropped"),
  };
}

// The "fit" section.
std::vector<BoundOption> FitFields(LineFitOptions* fit) {
  return {
      Enum("fit", "method", &fit->method,
           {{LineFitMethod::kTotalLeastSquares, "total_least_squares"},
            {LineFitMethod::kTwoForm, "two_form"}},
           "line fit: total least squares, or the paper's two-form fit"),
      Bool("fit", "split_chains", &fit->split_chains,
           "trim and Douglas-Peucker-split chains whose fit is off"),
      Number("fit", "split_max_distance_px", &fit->split_max_distance_px, 0, 100, "px",
             "split while a point is farther than this from the chord", kOpenBelow),
      Number("fit", "min_points", &fit->min_points, 2, 100000, "points",
             "pieces with fewer points are dropped"),
      Bool("fit", "merge_collinear", &fit->merge_collinear, "merge collinear segments"),
      Number("fit", "merge_max_angle_deg", &fit->merge_max_angle_deg, 0, 45, "deg",
             "merge: directions differ by at most this"),
      Number("fit", "merge_max_offset_px", &fit->merge_max_offset_px, 0, 50, "px",
             "merge: every endpoint within this of the other's line"),
      Number("fit", "merge_max_gap_px", &fit->merge_max_gap_px, 0, 10000, "px",
             "merge: gap along the line at most this"),
      Number("fit", "merge_max_rms_px", &fit->merge_max_rms_px, 0, 50, "px",
             "merge: rms distance of the merged fit at most this", kOpenBelow),
      Number("fit", "merge_min_support", &fit->merge_min_support, 0, 1, "",
             "merge: points per pixel of merged length at least this"),
      Number("fit", "min_length_px", &fit->min_length_px, 0, 100000, "px",
             "segments shorter than this are dropped after merging"),
  };
}

// The "arrangement" section.
std::vector<BoundOption> ArrangementFields(ArrangementOptions* ar) {
  return {
      Number("arrangement", "merge_distance_px", &ar->merge_distance_px, 0, 10, "px",
             "lines this close everywhere in the image are one line", kOpenBelow),
      Number("arrangement", "snap_distance_px", &ar->snap_distance_px, 0, 10, "px",
             "crossings this close are one vertex (< merge_distance_px)", kOpenBelow),
      Number("arrangement", "min_support_fraction", &ar->min_support_fraction, 0, 1, "",
             "an edge is supported when this fraction of it lies on a detected segment",
             kOpenBelow),
      Number("arrangement", "min_segment_length_px", &ar->min_segment_length_px, 0, kInf, "px",
             "shorter segments are not extended (0: all are)"),
      Bool("arrangement", "split_crossings", &ar->split_crossings,
           "obsolete, no effect: every partition is snap rounded, planar (read for old files)"),
      Enum("arrangement", "partition", &ar->partition,
           {{PartitionKind::kFull, "full"}, {PartitionKind::kKinetic, "kinetic"}},
           "full: every line across the image (paper); kinetic: segments grow until their "
           "K-th hit (bounded)"),
      Number("arrangement", "kinetic_hits", &ar->kinetic_hits, 1, kMaxKineticHits, "hits",
             "kinetic: a growing end stops at its K-th hit of another segment or the border"),
      Number("arrangement", "full_max_segments", &ar->full_max_segments, 0, kInf, "segments",
             "full: past this many segments build the kinetic partition instead, K = 2 "
             "(0: never)"),
      Number("arrangement", "max_segments_per_megapixel", &ar->max_segments_per_megapixel, 0,
             1e7, "segments/MP",
             "at most max(2000, this x megapixels) segments, the longest, enter the partition "
             "(0: no cap)"),
  };
}

// The "homogeneity" section.
std::vector<BoundOption> HomogeneityFields(HomogeneityOptions* ho) {
  return {
      Number("homogeneity", "weight_y", &ho->weight_y, 0, kInf, "", "weight of Y in sigma_w"),
      Number("homogeneity", "weight_u", &ho->weight_u, 0, kInf, "", "weight of U in sigma_w"),
      Number("homogeneity", "weight_v", &ho->weight_v, 0, kInf, "", "weight of V in sigma_w"),
      Number("homogeneity", "k", &ho->k, 0, kInf, "", "H of a constant face", kOpenBelow),
      Number("homogeneity", "sigma_scale", &ho->sigma_scale, 0, 255, "grey levels",
             "sigma_0: the spread at which H falls to k / 2", kOpenBelow),
      Number("homogeneity", "min_homogeneity", &ho->min_homogeneity, 0, kInf, "",
             "a face is kept when H >= this (<= k)"),
      Number("homogeneity", "min_pixels", &ho->min_pixels, 1, kInf, "pixels",
             "faces with fewer pixels are never kept"),
      Number("homogeneity", "noise_factor", &ho->noise_factor, 0, 100, "",
             "sigma_0' = sqrt(sigma_0^2 + (noise_factor * sigma_n)^2) (0: off)"),
  };
}

// The "merge" section.
std::vector<BoundOption> MergeFields(MergeOptions* me) {
  return {
      Number("merge", "weight_y", &me->weight_y, 0, kInf, "", "weight of Y in the colour distance"),
      Number("merge", "weight_u", &me->weight_u, 0, kInf, "", "weight of U in the colour distance"),
      Number("merge", "weight_v", &me->weight_v, 0, kInf, "", "weight of V in the colour distance"),
      Number("merge", "max_colour_distance", &me->max_colour_distance, 0, 500, "grey levels",
             "adjacent faces merge when their colour distance is at most this"),
      Bool("merge", "compare_region_means", &me->compare_region_means,
           "compare the merged regions' means (else the two faces')"),
      Enum("merge", "rule", &me->rule,
           {{MergeRule::kPaper, "paper"}, {MergeRule::kEvidence, "evidence"}},
           "merge rule: the paper's colour distance, or edge evidence (merge.h)"),
      Number("merge", "step_offset_px", &me->step.offset_px, 0.5, 50, "px",
             "evidence: edge steps sampled this far on either side of the edge"),
      Number("merge", "step_spacing_px", &me->step.spacing_px, 0.25, 50, "px",
             "evidence: spacing of the step samples along the edge"),
      Bool("merge", "step_detrend", &me->step.detrend,
           "evidence: remove the linear shading from the step (two more samples at 3d)"),
      Number("merge", "min_step", &me->min_step, 0, 500, "grey levels",
             "evidence: steps up to this always pass the region test"),
      Number("merge", "region_scale", &me->region_scale, 0, 1e9, "levels x px",
             "evidence: FH's k, a region of |C| px accepts Int(C) + k / |C|"),
      Number("merge", "max_step", &me->max_step, 0, 500, "grey levels",
             "evidence: no edge with a larger step is merged across"),
      Number("merge", "max_supported_step", &me->max_supported_step, 0, 500, "grey levels",
             "evidence: a detected (supported) edge is merged across only up to this step"),
      Number("merge", "max_region_distance", &me->max_region_distance, 0, 500, "grey levels",
             "evidence: no merge of regions whose means differ by more (500: off)"),
      Number("merge", "noise_factor", &me->noise_factor, 0, 20, "",
             "evidence: subtract this times the step's noise sd from it (0: off)"),
      Bool("merge", "pool_boundaries", &me->pool_boundaries,
           "evidence: decide on the mean step of all edges between two regions (merge.h)"),
      Bool("merge", "include_failed_faces", &me->include_failed_faces,
           "evidence: faces failing stage 8 take part in the merge (else attached after)"),
      Bool("merge", "attach_small_faces", &me->attach_small_faces,
           "evidence: faces left out are attached to the closest-coloured neighbour"),
      Number("merge", "depth_split", &me->depth_split, 0, 10, "image widths",
             "evidence: no region reaches this far on both sides of the depth vanishing "
             "point along the horizon (the frame before stage 9; 0: off)"),
  };
}

// The "objects" section.
std::vector<BoundOption> ObjectsFields(ObjectsOptions* ob) {
  return {
      Number("objects", "min_region_pixels", &ob->min_region_pixels, 0, kInf, "pixels",
             "regions with fewer pixels are dropped"),
      Number("objects", "collinear_tolerance_px", &ob->collinear_tolerance_px, 0, 1, "px",
             "outline vertices this close to their neighbours' chord are dropped"),
  };
}

// The "manhattan" section: the Manhattan frame after the lines (segmenter/manhattan).
std::vector<BoundOption> ManhattanFields(ManhattanOptions* mh) {
  return {
      Bool("manhattan", "enabled", &mh->enabled,
           "estimate the Manhattan frame and each line's direction (never changes regions)"),
      Number("manhattan", "fx", &mh->fx, 0, kInf, "px",
             "focal length along x (0 with fy = 0: unknown; --camera fx,fy,cx,cy)"),
      Number("manhattan", "fy", &mh->fy, 0, kInf, "px", "focal length along y (0: unknown)"),
      Number("manhattan", "cx", &mh->cx, -1e6, 1e6, "px",
             "principal point x (within one image width of the image; with fx = fy = 0 and "
             "cx = cy = 0: the image centre)"),
      Number("manhattan", "cy", &mh->cy, -1e6, 1e6, "px", "principal point y"),
      Number("manhattan", "fallback_fov_deg", &mh->fallback_fov_deg, 1, 179, "deg",
             "horizontal field of view assumed when the focal length is unknown", kOpenBelow),
      Bool("manhattan", "estimate_focal", &mh->estimate_focal,
           "unknown focal: estimate it from orthogonal finite vanishing points"),
      Number("manhattan", "inlier_angle_deg", &mh->inlier_angle_deg, 0, 20, "deg",
             "a segment within this angle of the line to a vanishing point counts for it",
             kOpenBelow),
      Number("manhattan", "min_length_px", &mh->min_length_px, 0, kInf, "px",
             "shorter segments take no part"),
      Number("manhattan", "seed_segments", &mh->seed_segments, 3, 200, "segments",
             "pairs of this many longest segments seed the first direction"),
      Number("manhattan", "search_segments", &mh->search_segments, 10, 100000, "segments",
             "hypotheses are scored on this many longest segments (refinement: all)"),
      Number("manhattan", "max_first_directions", &mh->max_first_directions, 1, 100, "",
             "at most this many first directions are completed to frames"),
      Number("manhattan", "circle_bin_deg", &mh->circle_bin_deg, 0, 10, "deg",
             "bin of the second direction's vote on the circle", kOpenBelow),
      Number("manhattan", "refine_iterations", &mh->refine_iterations, 0, 20, "",
             "rounds of assignment + Gauss-Newton on the rotation"),
      Number("manhattan", "min_segments", &mh->min_segments, 3, 1000, "segments",
             "fewer segments give no frame (\"manhattan\": null, a warning)"),
  };
}

// The "semantics" section: a class per region from the Manhattan frame (segmenter/semantics).
std::vector<BoundOption> SemanticsFields(SemanticsOptions* se) {
  return {
      Number("semantics", "edge_angle_deg", &se->edge_angle_deg, 0, 30, "deg",
             "an outline edge within this angle of the line to a vanishing point points at it",
             kOpenBelow),
      Number("semantics", "plane_tolerance", &se->plane_tolerance, 0, 0.5, "",
             "floor/ceiling: at most this fraction of the area across the horizon"),
      Number("semantics", "outline_tolerance_px", &se->outline_tolerance_px, 0, 10, "px",
             "line methods' outlines are straightened at this distance first (0: as they are)"),
      Number("semantics", "pixel_outline_tolerance_px", &se->pixel_outline_tolerance_px, 0, 10,
             "px", "the same for the pixel methods' staircase outlines"),
      Number("semantics", "wall_min_vertical", &se->wall_min_vertical, 0, 1, "",
             "a region with at least this fraction of vertical inner outline is a wall"),
      Number("semantics", "front_floor_max_vertical", &se->front_floor_max_vertical, 0, 1, "",
             "a region on the floor side reaching the bottom row is floor up to this vertical "
             "fraction (at most wall_min_vertical: off)"),
      Number("semantics", "door_min_vertical", &se->door_min_vertical, 0, 1, "",
             "door: vertical fraction of the inner outline at least this"),
      Number("semantics", "door_min_aspect", &se->door_min_aspect, 0, kInf, "",
             "door: bounding-box height / width at least this", kOpenBelow),
      Number("semantics", "door_max_aspect", &se->door_max_aspect, 0, kInf, "",
             "door: bounding-box height / width at most this (>= door_min_aspect)", kOpenBelow),
      Number("semantics", "door_min_fill", &se->door_min_fill, 0, 1, "",
             "door: area / bounding-box area at least this"),
      Number("semantics", "door_max_area_fraction", &se->door_max_area_fraction, 0, 1, "",
             "door: area at most this fraction of the image"),
      Number("semantics", "door_min_plane_aspect", &se->door_min_plane_aspect, 0, kInf, "",
             "door: height / width in its wall's plane at least this (with a frame)",
             kOpenBelow),
      Number("semantics", "door_max_plane_aspect", &se->door_max_plane_aspect, 0, kInf, "",
             "door: height / width in its wall's plane at most this", kOpenBelow),
      Number("semantics", "door_min_plane_fill", &se->door_min_plane_fill, 0, 1, "",
             "door: area / (width x height) in its wall's plane at least this"),
      Number("semantics", "door_min_contrast", &se->door_min_contrast, 0, 442, "levels",
             "door: YUV distance from its wall neighbours' mean colour at least this (0: off)"),
      Number("semantics", "door_max_below", &se->door_max_below, 0, 1, "",
             "door: at most this fraction of its area below the horizon"),
  };
}

// The "pipeline" section: options of the whole pipeline.
std::vector<BoundOption> PipelineFields(PaperSegmenterOptions* o) {
  return {
      Bool("pipeline", "validate", &o->polygons.validate,
           "validate every arrangement (a failure is reported in the output)"),
      Number("pipeline", "max_megapixels", &o->max_megapixels, 0.01, 100, "MP",
             "larger images are downscaled first (output in input coordinates)"),
  };
}

}  // namespace

std::vector<BoundOption> BindSegmenterOptions(PaperSegmenterOptions* o) {
  std::vector<BoundOption> fields;
  auto append = [&fields](std::vector<BoundOption> section) {
    for (BoundOption& f : section) fields.push_back(std::move(f));
  };
  append(PreprocessFields(&o->lines.preprocess));
  append(EdgesFields(&o->lines.edges));
  append(ThinningFields(&o->lines.thinning));
  append(ChainsFields(&o->lines.chains));
  append(FitFields(&o->lines.fit));
  append(ArrangementFields(&o->polygons.arrangement));
  append(HomogeneityFields(&o->polygons.homogeneity));
  append(MergeFields(&o->polygons.merge));
  append(ObjectsFields(&o->polygons.objects));
  append(ManhattanFields(&o->manhattan));
  append(SemanticsFields(&o->semantics));
  append(PipelineFields(o));
  return fields;
}

namespace {

void SetField(PaperSegmenterOptions* options, const std::string& section, const std::string& key,
              const Json& value, const std::string& where) {
  const std::vector<BoundOption> fields = BindSegmenterOptions(options);
  std::string sections;
  for (const BoundOption& f : fields) {
    if (SectionOf(f.spec) == section) {
      SetBoundOption(fields, section + "." + key, value, where);
      return;
    }
    if (sections.find(SectionOf(f.spec)) == std::string::npos)
      sections += (sections.empty() ? "" : ", ") + SectionOf(f.spec);
  }
  throw Error(where + ": unknown section \"" + section + "\" (known: " + sections + ")");
}

void CheckOrThrow(const PaperSegmenterOptions& options, const std::string& where) {
  std::string error;
  if (!options.Check(&error)) throw Error(where + ": " + error);
}

}  // namespace

std::vector<OptionSpec> SegmenterOptionSpecs() {
  PaperSegmenterOptions defaults;
  return SpecsOf(BindSegmenterOptions(&defaults));
}

Json OptionsToJson(const PaperSegmenterOptions& options) {
  PaperSegmenterOptions copy = options;
  return BoundOptionsToJson(BindSegmenterOptions(&copy));
}

void ApplyOptionsJson(const Json& j, const std::string& where, PaperSegmenterOptions* options) {
  if (!j.is_object()) throw Error(where + " must be a JSON object of option sections");
  for (const auto& [section, values] : j.items()) {
    if (!values.is_object()) {
      throw Error(where + "." + section + " must be an object of options, got " + JsonExcerpt(values));
    }
    for (const auto& [key, value] : values.items()) {
      SetField(options, section, key, value, where);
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
  Json value;
  if (!TryParseJson(text, "--set " + section + "." + key, &value)) value = text;
  SetField(options, section, key, value, "--set");
  CheckOrThrow(*options, "--set " + assignment);
}

}  // namespace lineseg
