#include "baselines/registry/baseline_params.h"


#include "core/error.h"
#include "core/json_io.h"
#include "core/option_table.h"

namespace lineseg {
namespace {

constexpr double kInf = kUnbounded;
constexpr bool kOpen = true;  // the range excludes its minimum

// The tables of the baselines' options (core/option_table.h), paths "<section>.<key>". The
// ranges are those of each options struct's Check(); ISSA's bands (a list of
// [min_deg, max_deg]) are read by BandsFromJson.
std::vector<BoundOption> IssaTable(IssaLineOptions* o) {
  return {
      BindNumber("issa.rho_step_px", &o->rho_step_px, 0, 10, "px", "Hough distance resolution",
                 kOpen),
      BindNumber("issa.theta_step_deg", &o->theta_step_deg, 0, 10, "deg",
                 "Hough angle resolution", kOpen),
      BindNumber("issa.min_votes", &o->min_votes, 2, kInf, "edge pixels",
                 "a Hough cell needs this many votes"),
      BindNumber("issa.nms_rho_px", &o->nms_rho_px, 0, kInf, "px",
                 "suppress weaker lines this close in rho (and nms_theta_deg)"),
      BindNumber("issa.nms_theta_deg", &o->nms_theta_deg, 0, 90, "deg",
                 "suppress weaker lines this close in angle (below 90)"),
      BindNumber("issa.max_lines", &o->max_lines, 1, kInf, "", "at most this many lines"),
      BindNumber("issa.support_distance_px", &o->support_distance_px, 0.5, 10, "px",
                 "edge pixels this close to a line support it"),
      BindNumber("issa.max_gap_px", &o->max_gap_px, 1, kInf, "px",
                 "a supported run may have gaps up to this"),
      BindNumber("issa.min_segment_length_px", &o->min_segment_length_px, 0, kInf, "px",
                 "shorter supported runs are no segment"),
      BindBool("issa.refine", &o->refine,
               "refit each line to its supported pixels by total least squares (ours, in the "
               "baseline's favour); false: the raw Hough lines"),
  };
}

std::vector<BoundOption> FelzenszwalbTable(FelzenszwalbOptions* o) {
  return {
      BindNumber("felzenszwalb.sigma_px", &o->sigma_px, 0, 20, "px", "Gaussian pre-smoothing"),
      BindNumber("felzenszwalb.k", &o->k, 0, kInf, "", "scale of the merge criterion k / |C|",
                 kOpen),
      BindNumber("felzenszwalb.min_size_px", &o->min_size_px, 1, kInf, "pixels",
                 "smaller regions are merged into a neighbour"),
  };
}

std::vector<BoundOption> MeanShiftTable(MeanShiftOptions* o) {
  return {
      BindNumber("meanshift.spatial_radius_px", &o->spatial_radius_px, 1, 100, "px",
                 "spatial window radius"),
      BindNumber("meanshift.colour_radius", &o->colour_radius, 1, 255, "levels",
                 "colour window radius"),
      BindNumber("meanshift.max_pyramid_level", &o->max_pyramid_level, 0, 4, "",
                 "pyramid levels of cv::pyrMeanShiftFiltering"),
      BindNumber("meanshift.max_iterations", &o->max_iterations, 1, 100, "",
                 "mean-shift iterations per pixel"),
      BindNumber("meanshift.join_distance", &o->join_distance, 0, 255, "levels",
                 "neighbours closer in filtered colour join one region"),
      BindNumber("meanshift.min_region_px", &o->min_region_px, 1, kInf, "pixels",
                 "smaller regions are merged into a neighbour"),
  };
}

std::vector<BoundOption> LineSourceTable(LineSourceOptions* o) {
  LsdSourceOptions& l = o->lsd;
  EdLinesSourceOptions& e = o->edlines;
  FldSourceOptions& f = o->fld;
  HoughPSourceOptions& h = o->houghp;
  return {
      BindNumber("lsd.refine", &l.refine, 0, 2, "", "0 none, 1 standard, 2 advanced refinement"),
      BindNumber("lsd.scale", &l.scale, 0, 1, "", "image scale before detection", kOpen),
      BindNumber("lsd.sigma_scale", &l.sigma_scale, 0, kInf, "", "Gaussian sigma = this / scale",
                 kOpen),
      BindNumber("lsd.quant", &l.quant, 0, kInf, "", "gradient quantization error bound", kOpen),
      BindNumber("lsd.angle_tolerance_deg", &l.angle_tolerance_deg, 0, 180, "deg",
                 "region-growing angle tolerance (below 180)", kOpen),
      BindNumber("lsd.log_eps", &l.log_eps, -kInf, kInf, "", "detection threshold -log10(NFA)"),
      BindNumber("lsd.density_threshold", &l.density_threshold, 0, 1, "",
                 "minimal density of aligned points in the rectangle", kOpen),
      BindNumber("lsd.n_bins", &l.n_bins, 1, kInf, "", "bins of the gradient pseudo-ordering"),
      BindNumber("edlines.gradient_operator", &e.gradient_operator, 0, 3, "",
                 "0 Prewitt, 1 Sobel, 2 Scharr, 3 LSD"),
      BindNumber("edlines.gradient_threshold", &e.gradient_threshold, 0, kInf, "",
                 "minimal gradient of an edge pixel"),
      BindNumber("edlines.anchor_threshold", &e.anchor_threshold, 0, kInf, "",
                 "anchor: gradient above its neighbours by this"),
      BindNumber("edlines.scan_interval", &e.scan_interval, 1, kInf, "px", "anchor scan step"),
      BindNumber("edlines.min_path_length", &e.min_path_length, 2, kInf, "px",
                 "shorter edge paths are dropped"),
      BindNumber("edlines.sigma", &e.sigma, 0, kInf, "px", "Gaussian smoothing", kOpen),
      BindBool("edlines.nfa_validation", &e.nfa_validation, "validate lines by their NFA"),
      BindNumber("edlines.min_line_length", &e.min_line_length, -1, kInf, "px",
                 "-1 automatic, else >= 2"),
      BindNumber("edlines.line_fit_error_threshold", &e.line_fit_error_threshold, 0, kInf, "px",
                 "maximal line-fit error", kOpen),
      BindNumber("fld.length_threshold", &f.length_threshold, 0, kInf, "px",
                 "shorter segments are dropped"),
      BindNumber("fld.distance_threshold", &f.distance_threshold, 0, kInf, "px",
                 "points farther from the hypothesis line are outliers", kOpen),
      BindNumber("fld.canny_low", &f.canny_low, 0, kInf, "", "Canny low threshold"),
      BindNumber("fld.canny_high", &f.canny_high, 0, kInf, "", "Canny high (>= canny_low)"),
      BindNumber("fld.canny_aperture", &f.canny_aperture, 0, 7, "",
                 "Sobel aperture 3, 5 or 7 (0: no Canny)"),
      BindBool("fld.merge", &f.merge, "merge collinear segments"),
      BindNumber("houghp.canny_low", &h.canny_low, 0, kInf, "", "Canny low threshold"),
      BindNumber("houghp.canny_high", &h.canny_high, 0, kInf, "", "Canny high (>= canny_low)"),
      BindNumber("houghp.canny_aperture", &h.canny_aperture, 3, 7, "", "Sobel aperture 3, 5 or 7"),
      BindNumber("houghp.rho_px", &h.rho_px, 0, kInf, "px", "accumulator distance resolution",
                 kOpen),
      BindNumber("houghp.theta_deg", &h.theta_deg, 0, 90, "deg",
                 "accumulator angle resolution", kOpen),
      BindNumber("houghp.votes", &h.votes, 1, kInf, "", "minimal votes of a line"),
      BindNumber("houghp.min_length_px", &h.min_length_px, 0, kInf, "px",
                 "shorter segments are dropped"),
      BindNumber("houghp.max_gap_px", &h.max_gap_px, 0, kInf, "px",
                 "collinear runs this close are joined"),
  };
}

// Applies every key of `j` (one section's object) through `table`.
void Apply(const Json& j, const std::string& where, const std::string& section,
           const std::vector<BoundOption>& table) {
  if (!j.is_object()) throw Error(where + ": expected an object of options");
  for (const auto& [key, value] : j.items()) SetBoundOption(table, section + "." + key, value, where);
}

std::vector<AngleBand> BandsFromJson(const Json& v, const std::string& where) {
  if (!v.is_array()) throw Error(where + ": expected an array of [min_deg, max_deg]");
  std::vector<AngleBand> bands;
  for (size_t i = 0; i < v.size(); ++i) {
    const Json& b = v[i];
    if (!b.is_array() || b.size() != 2 || !b[0].is_number() || !b[1].is_number())
      throw Error(where + "[" + std::to_string(i) + "]: expected [min_deg, max_deg], found " +
                  JsonExcerpt(b));
    bands.push_back({b[0].get<double>(), b[1].get<double>()});
  }
  return bands;
}

}  // namespace

// Every option of the table, from the table itself (so that none can be left out).
Json ToJson(const IssaLineOptions& o) {
  IssaLineOptions copy = o;
  Json j = BoundOptionsToJson(IssaTable(&copy))["issa"];
  Json bands = Json::array();
  for (const AngleBand& b : o.bands) bands.push_back({b.min_deg, b.max_deg});
  j["bands"] = bands;
  return j;
}

Json ToJson(const FelzenszwalbOptions& o) {
  FelzenszwalbOptions copy = o;
  return BoundOptionsToJson(FelzenszwalbTable(&copy))["felzenszwalb"];
}

Json ToJson(const MeanShiftOptions& o) {
  MeanShiftOptions copy = o;
  return BoundOptionsToJson(MeanShiftTable(&copy))["meanshift"];
}

void UpdateFromJson(const Json& j, const std::string& where, IssaLineOptions* o) {
  if (!j.is_object()) throw Error(where + ": expected an object of options");
  Json rest = j;
  if (rest.contains("bands")) {
    o->bands = BandsFromJson(rest["bands"], where + ".bands");
    rest.erase("bands");
  }
  Apply(rest, where, "issa", IssaTable(o));
}

void UpdateFromJson(const Json& j, const std::string& where, FelzenszwalbOptions* o) {
  Apply(j, where, "felzenszwalb", FelzenszwalbTable(o));
}

void UpdateFromJson(const Json& j, const std::string& where, MeanShiftOptions* o) {
  Apply(j, where, "meanshift", MeanShiftTable(o));
}

void UpdateFromJson(const Json& j, const std::string& where, const std::string& section,
                    LineSourceOptions* o) {
  if (section != "lsd" && section != "edlines" && section != "fld" && section != "houghp")
    throw Error(where + ": unknown line source section '" + section + "'");
  Apply(j, where, section, LineSourceTable(o));
}

std::vector<OptionSpec> BaselineOptionSpecs() {
  IssaLineOptions issa;
  FelzenszwalbOptions felzenszwalb;
  MeanShiftOptions meanshift;
  LineSourceOptions sources;
  std::vector<OptionSpec> specs = SpecsOf(IssaTable(&issa));
  Json bands = ToJson(issa)["bands"];
  specs.push_back({"issa.bands", OptionType::kList, bands, 0, 180, {}, "deg",
                   "direction bands [min_deg, max_deg] the Hough transform accumulates"});
  for (const OptionSpec& s : SpecsOf(FelzenszwalbTable(&felzenszwalb))) specs.push_back(s);
  for (const OptionSpec& s : SpecsOf(MeanShiftTable(&meanshift))) specs.push_back(s);
  for (const OptionSpec& s : SpecsOf(LineSourceTable(&sources))) specs.push_back(s);
  return specs;
}

}  // namespace lineseg
