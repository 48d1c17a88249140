#include "segmenter/baselines/baseline_params.h"

#include <functional>
#include <map>

#include "core/error.h"

namespace lineseg {
namespace {

// One setter per accepted key; an unknown key is refused with the list of known ones.
using Setters = std::map<std::string, std::function<void(const Json&, const std::string&)>>;

void Apply(const Json& j, const std::string& where, const Setters& setters) {
  if (!j.is_object()) throw Error(where + ": expected an object of options");
  for (const auto& [key, value] : j.items()) {
    const auto it = setters.find(key);
    if (it == setters.end()) {
      std::string known;
      for (const auto& [name, _] : setters) known += (known.empty() ? "" : ", ") + name;
      throw Error(where + "." + key + ": unknown option (known: " + known + ")");
    }
    it->second(value, where + "." + key);
  }
}

std::function<void(const Json&, const std::string&)> Number(double* field) {
  return [field](const Json& v, const std::string& where) {
    if (!v.is_number()) throw Error(where + ": expected a number, found " + v.dump());
    *field = v.get<double>();
  };
}

std::function<void(const Json&, const std::string&)> Integer(int* field) {
  return [field](const Json& v, const std::string& where) {
    if (!v.is_number_integer())
      throw Error(where + ": expected an integer, found " + v.dump());
    *field = v.get<int>();
  };
}

std::function<void(const Json&, const std::string&)> Boolean(bool* field) {
  return [field](const Json& v, const std::string& where) {
    if (!v.is_boolean()) throw Error(where + ": expected true or false, found " + v.dump());
    *field = v.get<bool>();
  };
}

std::vector<AngleBand> BandsFromJson(const Json& v, const std::string& where) {
  if (!v.is_array()) throw Error(where + ": expected an array of [min_deg, max_deg]");
  std::vector<AngleBand> bands;
  for (size_t i = 0; i < v.size(); ++i) {
    const Json& b = v[i];
    if (!b.is_array() || b.size() != 2 || !b[0].is_number() || !b[1].is_number())
      throw Error(where + "[" + std::to_string(i) + "]: expected [min_deg, max_deg], found " +
                  b.dump());
    bands.push_back({b[0].get<double>(), b[1].get<double>()});
  }
  return bands;
}

}  // namespace

Json ToJson(const IssaLineOptions& o) {
  Json bands = Json::array();
  for (const AngleBand& b : o.bands) bands.push_back({b.min_deg, b.max_deg});
  return {{"rho_step_px", o.rho_step_px},
          {"theta_step_deg", o.theta_step_deg},
          {"min_votes", o.min_votes},
          {"bands", bands},
          {"nms_rho_px", o.nms_rho_px},
          {"nms_theta_deg", o.nms_theta_deg},
          {"max_lines", o.max_lines},
          {"support_distance_px", o.support_distance_px},
          {"max_gap_px", o.max_gap_px},
          {"min_segment_length_px", o.min_segment_length_px}};
}

Json ToJson(const FelzenszwalbOptions& o) {
  return {{"sigma_px", o.sigma_px}, {"k", o.k}, {"min_size_px", o.min_size_px}};
}

Json ToJson(const MeanShiftOptions& o) {
  return {{"spatial_radius_px", o.spatial_radius_px},
          {"colour_radius", o.colour_radius},
          {"max_pyramid_level", o.max_pyramid_level},
          {"max_iterations", o.max_iterations},
          {"join_distance", o.join_distance},
          {"min_region_px", o.min_region_px}};
}

void UpdateFromJson(const Json& j, const std::string& where, IssaLineOptions* o) {
  Apply(j, where,
        {{"rho_step_px", Number(&o->rho_step_px)},
         {"theta_step_deg", Number(&o->theta_step_deg)},
         {"min_votes", Integer(&o->min_votes)},
         {"bands", [o](const Json& v, const std::string& w) { o->bands = BandsFromJson(v, w); }},
         {"nms_rho_px", Number(&o->nms_rho_px)},
         {"nms_theta_deg", Number(&o->nms_theta_deg)},
         {"max_lines", Integer(&o->max_lines)},
         {"support_distance_px", Number(&o->support_distance_px)},
         {"max_gap_px", Number(&o->max_gap_px)},
         {"min_segment_length_px", Number(&o->min_segment_length_px)}});
}

void UpdateFromJson(const Json& j, const std::string& where, FelzenszwalbOptions* o) {
  Apply(j, where,
        {{"sigma_px", Number(&o->sigma_px)},
         {"k", Number(&o->k)},
         {"min_size_px", Integer(&o->min_size_px)}});
}

void UpdateFromJson(const Json& j, const std::string& where, MeanShiftOptions* o) {
  Apply(j, where,
        {{"spatial_radius_px", Number(&o->spatial_radius_px)},
         {"colour_radius", Number(&o->colour_radius)},
         {"max_pyramid_level", Integer(&o->max_pyramid_level)},
         {"max_iterations", Integer(&o->max_iterations)},
         {"join_distance", Number(&o->join_distance)},
         {"min_region_px", Integer(&o->min_region_px)}});
}

void UpdateFromJson(const Json& j, const std::string& where, const std::string& section,
                    LineSourceOptions* o) {
  if (section == "lsd") {
    LsdSourceOptions& l = o->lsd;
    Apply(j, where,
          {{"refine", Integer(&l.refine)},
           {"scale", Number(&l.scale)},
           {"sigma_scale", Number(&l.sigma_scale)},
           {"quant", Number(&l.quant)},
           {"angle_tolerance_deg", Number(&l.angle_tolerance_deg)},
           {"log_eps", Number(&l.log_eps)},
           {"density_threshold", Number(&l.density_threshold)},
           {"n_bins", Integer(&l.n_bins)}});
  } else if (section == "edlines") {
    EdLinesSourceOptions& e = o->edlines;
    Apply(j, where,
          {{"gradient_operator", Integer(&e.gradient_operator)},
           {"gradient_threshold", Integer(&e.gradient_threshold)},
           {"anchor_threshold", Integer(&e.anchor_threshold)},
           {"scan_interval", Integer(&e.scan_interval)},
           {"min_path_length", Integer(&e.min_path_length)},
           {"sigma", Number(&e.sigma)},
           {"nfa_validation", Boolean(&e.nfa_validation)},
           {"min_line_length", Integer(&e.min_line_length)},
           {"line_fit_error_threshold", Number(&e.line_fit_error_threshold)}});
  } else if (section == "fld") {
    FldSourceOptions& f = o->fld;
    Apply(j, where,
          {{"length_threshold", Integer(&f.length_threshold)},
           {"distance_threshold", Number(&f.distance_threshold)},
           {"canny_low", Number(&f.canny_low)},
           {"canny_high", Number(&f.canny_high)},
           {"canny_aperture", Integer(&f.canny_aperture)},
           {"merge", Boolean(&f.merge)}});
  } else if (section == "houghp") {
    HoughPSourceOptions& h = o->houghp;
    Apply(j, where,
          {{"canny_low", Number(&h.canny_low)},
           {"canny_high", Number(&h.canny_high)},
           {"canny_aperture", Integer(&h.canny_aperture)},
           {"rho_px", Number(&h.rho_px)},
           {"theta_deg", Number(&h.theta_deg)},
           {"votes", Integer(&h.votes)},
           {"min_length_px", Number(&h.min_length_px)},
           {"max_gap_px", Number(&h.max_gap_px)}});
  } else {
    throw Error(where + ": unknown line source section '" + section + "'");
  }
}

}  // namespace lineseg
