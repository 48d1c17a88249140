// Procedural corridors. The ranges are documented in scenes/README.md ("Random corridors");
// keep the two in step.
#include <cmath>
#include <random>

#include "scenegen/scene/scene.h"

namespace lineseg::scenegen {
namespace {

using Json = nlohmann::json;

// Own sampling on top of std::mt19937_64, whose output sequence the standard fixes; the
// std distributions are implementation-defined and would make scenes differ across
// standard libraries.
class Sampler {
 public:
  Sampler(uint64_t seed, int index) : rng_(Mix(seed, static_cast<uint64_t>(index))) {}
  double Uniform(double lo, double hi) {
    const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // [0, 1), 53 bits
    return lo + (hi - lo) * u;
  }
  bool Chance(double p) { return Uniform(0, 1) < p; }
  int Int(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(std::floor(Uniform(0, 1) * (hi - lo + 1)));
  }
  // Rounded to 3 decimals so that the written scene.json reads well and re-parses exactly.
  double R(double lo, double hi) { return std::round(Uniform(lo, hi) * 1000) / 1000; }
  Json Color(const Json& base, double jitter) {
    Json c = Json::array();
    for (const Json& v : base) {
      c.push_back(std::round(std::clamp(v.get<double>() + Uniform(-jitter, jitter), 0.0, 1.0) * 1000) / 1000);
    }
    return c;
  }

 private:
  // SplitMix64 finalizer over (seed, index): neighbouring indices get unrelated streams.
  static uint64_t Mix(uint64_t seed, uint64_t index) {
    uint64_t z = seed + 0x9E3779B97F4A7C15ull * (index + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::mt19937_64 rng_;
};

// One random corridor, drawn part by part. The order of the draws is fixed by the order of
// the calls in RandomSceneJson (and, within a part, by the order of its statements; braced
// lists evaluate left to right): changing it changes every random scene.
class RandomCorridor {
 public:
  RandomCorridor(Sampler* r, Json* j) : r_(*r), j_(*j), g_((*j)["geometry"]) {}

  // Width, height, length, the end, baseboards and lamps.
  void DrawStructure() {
    W_ = r_.R(1.6, 3.2), H_ = r_.R(2.4, 3.2), L_ = r_.R(10, 30);
    g_["width_m"] = W_;
    g_["height_m"] = H_;
    g_["length_m"] = L_;
    end_wall_ = r_.Chance(0.75);
    g_["end"] = end_wall_ ? "wall" : "open";
    baseboard_ = r_.Chance(0.8);
    g_["baseboard"] = {{"enabled", baseboard_}, {"height_m", r_.R(0.06, 0.15)},
                       {"depth_m", r_.R(0.01, 0.025)}};
    const double spacing = r_.R(2.5, 5.0);
    g_["lamps"] = {{"enabled", r_.Chance(0.9)}, {"spacing_m", spacing}, {"first_m", r_.R(1.0, 2.5)},
                   {"length_m", r_.R(0.3, 1.2)}, {"width_m", r_.R(0.2, std::min(0.8, W_ - 0.4))}};
    g_["openings"] = Json::array();
    g_["doors"] = Json::array();
    g_["windows"] = Json::array();
    g_["distractors"] = Json::array();
  }

  // Side branches: at most one, mid-corridor (T) or at the end (L-turn) when there is an
  // end wall.
  void DrawBranch() {
    if (!r_.Chance(0.35)) return;
    const double w = r_.R(1.2, 2.5);
    const bool at_end = end_wall_ && r_.Chance(0.5);
    const double pos = at_end ? L_ - w / 2 : r_.R(L_ * 0.4, L_ - w / 2 - 1.0);
    const std::string wall = r_.Chance(0.5) ? "left" : "right";
    g_["openings"].push_back(
        {{"wall", wall}, {"position_m", pos}, {"width_m", w}, {"depth_m", r_.R(2, 8)}});
    used_.push_back({wall, pos - w / 2, pos + w / 2});
  }

  // Doors along both side walls, one colour family, and perhaps one in the end wall.
  void DrawDoors() {
    static const Json kDoorColors =
        Json::array({Json::array({0.40, 0.26, 0.15}), Json::array({0.55, 0.42, 0.28}),
                     Json::array({0.25, 0.30, 0.45}), Json::array({0.60, 0.60, 0.58}),
                     Json::array({0.45, 0.12, 0.10})});
    const Json door_color = kDoorColors[r_.Int(0, 4)];
    const double door_h = r_.R(1.95, std::min(2.3, H_ - 0.2));
    for (const std::string wall : {"left", "right"}) {
      double s = r_.R(1.0, 3.0);
      while (true) {
        const double w = r_.R(0.8, 1.2), fw = r_.R(0.03, 0.1);
        const double pos = s + w / 2 + fw;
        if (pos + w / 2 + fw > L_ - 0.3) break;
        if (Free(wall, pos - w / 2 - fw, pos + w / 2 + fw, 0.2)) {
          Json d = {{"wall", wall}, {"position_m", pos}, {"width_m", w}, {"height_m", door_h},
                    {"recess_m", r_.R(0.03, 0.2)}, {"frame_width_m", fw},
                    {"color", r_.Color(door_color, 0.05)}};
          if (r_.Chance(0.25)) {
            d["open_angle_deg"] = r_.R(15, 85);
            d["hinge"] = r_.Chance(0.5) ? "near" : "far";
          }
          g_["doors"].push_back(d);
          used_.push_back({wall, pos - w / 2 - fw, pos + w / 2 + fw});
        }
        s = pos + w / 2 + fw + r_.R(1.0, 5.0);
      }
    }
    if (end_wall_ && r_.Chance(0.4)) {
      const double w = r_.R(0.8, std::min(1.4, W_ - 0.4));
      const double fw = 0.06, pos = r_.R(-(W_ / 2 - w / 2 - fw - 0.05), W_ / 2 - w / 2 - fw - 0.05);
      g_["doors"].push_back({{"wall", "end"}, {"position_m", pos}, {"width_m", w},
                             {"height_m", door_h}, {"frame_width_m", fw},
                             {"color", r_.Color(door_color, 0.05)}});
      used_.push_back({"end", pos - w / 2 - fw, pos + w / 2 + fw});
    }
  }

  // Sometimes the sun, through up to three windows in one side wall, and a sky.
  void DrawWindowsAndSun() {
    if (!r_.Chance(0.2)) return;
    const std::string wall = r_.Chance(0.5) ? "left" : "right";
    for (int k = 0; k < 3; ++k) {
      const double w = r_.R(0.8, 2.0), pos = r_.R(w / 2 + 0.3, L_ - w / 2 - 0.3);
      if (!Free(wall, pos - w / 2, pos + w / 2, 0.3)) continue;
      const double sill = r_.R(0.8, 1.2);
      g_["windows"].push_back({{"wall", wall}, {"position_m", pos}, {"width_m", w},
                               {"sill_m", sill}, {"height_m", r_.R(0.8, H_ - sill - 0.2)}});
      used_.push_back({wall, pos - w / 2, pos + w / 2});
    }
    j_["lighting"]["sun"] = {{"enabled", true},
                             {"azimuth_deg", (wall == "left" ? 1 : -1) * r_.R(30, 150)},
                             {"elevation_deg", r_.R(15, 55)}, {"intensity", r_.R(1.5, 5)}};
    j_["lighting"]["background"] = r_.Color(Json::array({0.55, 0.7, 0.9}), 0.1);
  }

  // Up to five boxes on the side walls: notice boards, posters, extinguisher boxes, vents.
  void DrawDistractors() {
    static const char* kTypes[] = {"notice_board", "poster", "extinguisher_box", "vent"};
    static const Json kColors[] = {Json::array({0.62, 0.45, 0.28}), Json::array({0.8, 0.75, 0.6}),
                                   Json::array({0.7, 0.08, 0.06}), Json::array({0.6, 0.6, 0.6})};
    const int n_distractors = r_.Int(0, 5);
    const double min_bottom = baseboard_ ? 0.3 : 0.1;
    for (int k = 0; k < n_distractors; ++k) {
      const int type = r_.Int(0, 3);
      const std::string wall = r_.Chance(0.5) ? "left" : "right";
      double w = 0.6, h = 0.8, depth = 0.02, bottom = 1.2;
      if (type == 0) w = r_.R(0.8, 1.5), h = r_.R(0.6, 1.0), depth = r_.R(0.015, 0.03), bottom = r_.R(1.0, 1.3);
      if (type == 1) w = r_.R(0.4, 0.7), h = r_.R(0.5, 0.9), depth = 0.004, bottom = r_.R(1.1, 1.4);
      if (type == 2) w = r_.R(0.3, 0.4), h = r_.R(0.5, 0.7), depth = r_.R(0.12, 0.2), bottom = r_.R(min_bottom, 0.9);
      if (type == 3) w = r_.R(0.3, 0.6), h = r_.R(0.15, 0.3), depth = 0.01, bottom = H_ - h - r_.R(0.1, 0.3);
      const double pos = r_.R(w / 2 + 0.2, L_ - w / 2 - 0.2);
      if (!Free(wall, pos - w / 2, pos + w / 2, 0.05) || bottom + h > H_ - 0.05) continue;
      g_["distractors"].push_back({{"type", kTypes[type]}, {"wall", wall}, {"position_m", pos},
                                   {"bottom_m", bottom}, {"width_m", w}, {"height_m", h},
                                   {"depth_m", depth}, {"color", r_.Color(kColors[type], 0.15)}});
      used_.push_back({wall, pos - w / 2, pos + w / 2});
    }
  }

  void DrawMaterials() {
    Json& m = j_["materials"];
    const bool tiles = r_.Chance(0.7);
    m["floor"] = {{"color", r_.Color(Json::array({0.45, 0.42, 0.38}), 0.15)},
                  {"texture", tiles ? "tiles" : "flat"}, {"tile_size_m", r_.R(0.3, 0.6)},
                  {"gloss", r_.R(0.0, 0.5)}, {"shininess", r_.R(10, 120)}};
    m["walls"] = {{"color", r_.Color(Json::array({0.75, 0.74, 0.70}), 0.12)},
                  {"noise", r_.R(0.0, 0.08)}};
    m["ceiling"] = {{"texture", r_.Chance(0.6) ? "tiles" : "flat"}};
    m["doors"] = {{"texture", r_.Chance(0.7) ? "wood" : "flat"}, {"gloss", r_.R(0.0, 0.4)}};
  }

  void DrawCamera() {
    Json& c = j_["camera"];
    c["x_m"] = r_.R(0.4, 2.0);
    c["y_m"] = r_.R(-0.3 * W_ / 2, 0.3 * W_ / 2);
    c["height_m"] = r_.R(0.3, std::min(1.6, H_ - 0.6));
    c["pitch_deg"] = r_.R(-12, 12);
    c["yaw_deg"] = r_.R(-20, 20);
    c["roll_deg"] = r_.R(-4, 4);
    c["hfov_deg"] = r_.R(60, 100);
  }

  void DrawLightingAndEffects() {
    Json& l = j_["lighting"];
    l["ambient"] = r_.R(0.03, 0.3);
    l["color_temperature_k"] = r_.R(2700, 6500);
    l["lamp_intensity"] = r_.R(0.5, 2.0);
    l["lamp_falloff_m"] = r_.R(1.5, 4.0);
    l["exposure"] = r_.R(0.5, 2.0);
    Json& e = j_["effects"];
    e["shot_noise"] = r_.R(0.0, 0.03);
    e["read_noise"] = r_.R(0.0, 0.01);
    e["vignetting"] = r_.R(0.0, 0.4);
    e["blur_sigma_px"] = r_.Chance(0.3) ? r_.R(0.3, 1.2) : 0.0;
    e["jpeg_quality"] = r_.Chance(0.3) ? r_.Int(60, 95) : 0;
    e["noise_seed"] = static_cast<int64_t>(r_.Int(0, 1000000));
  }

 private:
  // An s-interval of a wall already taken by a branch, door, window or distractor.
  struct Used {
    std::string wall;
    double s0, s1;
  };
  // True when [s0, s1] on `wall` keeps `gap` from everything placed there so far.
  bool Free(const std::string& wall, double s0, double s1, double gap) const {
    for (const Used& u : used_) {
      if (u.wall == wall && s0 < u.s1 + gap && u.s0 - gap < s1) return false;
    }
    return true;
  }

  Sampler& r_;
  Json& j_;
  Json& g_;
  double W_ = 0, H_ = 0, L_ = 0;
  bool end_wall_ = true, baseboard_ = true;
  std::vector<Used> used_;
};

}  // namespace

std::string RandomSceneName(uint64_t seed, int index) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "random-s%llu-%03d", static_cast<unsigned long long>(seed), index);
  return buf;
}

nlohmann::json RandomSceneJson(uint64_t seed, int index) {
  Sampler r(seed, index);
  Json j;
  j["description"] = "procedural corridor " + RandomSceneName(seed, index);
  RandomCorridor corridor(&r, &j);
  corridor.DrawStructure();
  corridor.DrawBranch();
  corridor.DrawDoors();
  corridor.DrawWindowsAndSun();
  corridor.DrawDistractors();
  corridor.DrawMaterials();
  corridor.DrawCamera();
  corridor.DrawLightingAndEffects();
  return j;
}

Scene RandomScene(uint64_t seed, int index) {
  const std::string name = RandomSceneName(seed, index);
  return SceneFromJson(RandomSceneJson(seed, index), name, name);
}

}  // namespace lineseg::scenegen
