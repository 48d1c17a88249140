#include "scenegen/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/json_io.h"
#include "scenegen/scene/scene_facts.h"

namespace lineseg::scenegen {
namespace {

using Json = nlohmann::json;

// ---- Registry construction ----------------------------------------------------------------

class Registry {
 public:
  void Num(const std::string& path, Json def, double min, double max, const std::string& unit,
           const std::string& doc) {
    Add({path, FieldType::kNumber, def, min, max, {}, unit, doc});
  }
  void Int(const std::string& path, Json def, double min, double max, const std::string& unit,
           const std::string& doc) {
    Add({path, FieldType::kInteger, def, min, max, {}, unit, doc});
  }
  void Bool(const std::string& path, bool def, const std::string& doc) {
    Add({path, FieldType::kBool, def, 0, 1, {}, "", doc});
  }
  void Str(const std::string& path, const std::string& def, const std::string& doc) {
    Add({path, FieldType::kString, def, 0, 0, {}, "", doc});
  }
  void Enum(const std::string& path, Json def, std::vector<std::string> choices,
            const std::string& doc) {
    Add({path, FieldType::kEnum, def, 0, 0, std::move(choices), "", doc});
  }
  void Color(const std::string& path, glm::vec3 def, const std::string& doc) {
    auto r3 = [](float v) { return std::round(static_cast<double>(v) * 1000) / 1000; };
    Add({path, FieldType::kColor, Json::array({r3(def.r), r3(def.g), r3(def.b)}), 0, 1, {},
         "linear RGB", doc});
  }
  void List(const std::string& path, const std::string& doc) {
    Add({path, FieldType::kList, Json::array(), 0, 0, {}, "", doc});
  }
  void Material(const std::string& prefix, bool with_color, glm::vec3 color,
                const std::string& texture, double noise, double tile, double grout,
                glm::vec3 grout_color, double gloss, double shininess) {
    if (with_color) Color(prefix + ".color", color, "albedo (reflectance)");
    Enum(prefix + ".texture", texture, {"flat", "tiles", "wood"},
         "procedural texture: flat (+noise), tiles with grout lines, wood grain");
    Num(prefix + ".noise", noise, 0, 0.5, "", "relative albedo variation (paint noise, grain)");
    Num(prefix + ".tile_size_m", tile, 0.05, 3, "m", "tiles: tile edge length");
    Num(prefix + ".grout_width_m", grout, 0, 0.05, "m", "tiles: grout line width");
    Color(prefix + ".grout_color", grout_color, "tiles: grout albedo");
    Num(prefix + ".gloss", gloss, 0, 1, "", "specular reflectance (0 = matte)");
    Num(prefix + ".shininess", shininess, 1, 1000, "", "Blinn-Phong exponent");
  }
  std::vector<FieldSpec> fields;

 private:
  void Add(FieldSpec f) { fields.push_back(std::move(f)); }
};

// The walls a door, window or distractor may be in.
std::vector<std::string> SideOrEnd() { return {"left", "right", "end"}; }

// The corridor box and the doors in its walls.
void AddShapeFields(Registry& r) {
  r.Str("description", "", "free text, ignored by the renderer");

  r.Num("geometry.width_m", 2.0, 1.0, 8.0, "m", "corridor width (wall to wall)");
  r.Num("geometry.height_m", 2.6, 2.0, 6.0, "m", "corridor height (floor to ceiling)");
  r.Num("geometry.length_m", 20.0, 2.0, 100.0, "m", "corridor length along +x");
  r.Enum("geometry.end", "wall", {"wall", "open"},
         "far end: a wall, or open (the corridor ends in the background)");

  r.List("geometry.doors", "doors on the side or end walls");
  r.Enum("geometry.doors[].wall", "left", SideOrEnd(), "wall the door is in");
  r.Num("geometry.doors[].position_m", nullptr, -100, 100, "m",
        "REQUIRED. s of the door centre (see Wall coordinates); frame must fit in the wall");
  r.Num("geometry.doors[].width_m", 0.9, 0.4, 3.0, "m", "clear opening width (leaf width)");
  r.Num("geometry.doors[].height_m", 2.05, 1.0, 5.0, "m", "clear opening height");
  r.Num("geometry.doors[].recess_m", 0.1, 0.0, 0.5, "m",
        "depth of the leaf behind the wall plane (reveal depth)");
  r.Num("geometry.doors[].frame_width_m", 0.06, 0.0, 0.3, "m",
        "width of the frame trim around the opening, on the wall");
  r.Color("geometry.doors[].color", {0.40f, 0.26f, 0.15f}, "leaf albedo");
  r.Num("geometry.doors[].open_angle_deg", 0.0, 0.0, 90.0, "deg",
        "0 = closed; else the leaf swings this far into the room behind the wall");
  r.Enum("geometry.doors[].hinge", "near", {"near", "far"},
         "hinge side: near = smaller s, far = larger s");
}

// Gaps in the walls: side branches and windows.
void AddOpeningFields(Registry& r) {
  r.List("geometry.openings", "side branches (T-junction, L-turn): full-height gaps in a side "
                              "wall with a branch corridor behind");
  r.Enum("geometry.openings[].wall", "left", {"left", "right"}, "side wall of the branch");
  r.Num("geometry.openings[].position_m", nullptr, 0, 100, "m",
        "REQUIRED. x of the gap centre; the gap may reach the end of the corridor (L-turn)");
  r.Num("geometry.openings[].width_m", 2.0, 0.6, 10.0, "m", "gap width = branch width");
  r.Num("geometry.openings[].depth_m", 4.0, 0.5, 40.0, "m", "branch corridor length");

  r.List("geometry.windows", "windows: holes with sky (the background) behind; sunlight "
                             "enters through them");
  r.Enum("geometry.windows[].wall", "left", SideOrEnd(), "wall the window is in");
  r.Num("geometry.windows[].position_m", nullptr, -100, 100, "m", "REQUIRED. s of the centre");
  r.Num("geometry.windows[].width_m", 1.2, 0.2, 10.0, "m", "window width");
  r.Num("geometry.windows[].sill_m", 0.9, 0.0, 5.0, "m", "height of the sill above the floor");
  r.Num("geometry.windows[].height_m", 1.2, 0.2, 5.0, "m", "window height");
  r.Num("geometry.windows[].depth_m", 0.2, 0.01, 1.0, "m", "reveal depth (wall thickness)");
}

// Baseboards, lamps and distractors.
void AddFixtureFields(Registry& r) {
  r.Bool("geometry.baseboard.enabled", true, "baseboards along every wall");
  r.Num("geometry.baseboard.height_m", 0.1, 0.02, 0.3, "m", "baseboard height");
  r.Num("geometry.baseboard.depth_m", 0.015, 0.005, 0.05, "m", "how far it stands off the wall");

  r.Bool("geometry.lamps.enabled", true, "ceiling lamp panels (and their point lights)");
  r.Num("geometry.lamps.spacing_m", 3.0, 0.5, 100.0, "m",
        "distance between lamp centres (at most 64 lamps: about length_m / spacing_m)");
  r.Num("geometry.lamps.first_m", 1.5, 0.0, 100.0, "m", "x of the first lamp centre");
  r.Num("geometry.lamps.length_m", 0.6, 0.1, 3.0, "m", "panel size along the corridor");
  r.Num("geometry.lamps.width_m", 0.6, 0.1, 3.0, "m", "panel size across the corridor");
  r.Num("geometry.lamps.thickness_m", 0.04, 0.005, 0.2, "m", "how far the panel hangs down");

  r.List("geometry.distractors", "boxes on walls that are not structure");
  r.Enum("geometry.distractors[].type", nullptr,
         {"notice_board", "poster", "extinguisher_box", "vent"},
         "REQUIRED. kind (sets the texture: cork noise, flat print, glossy, grille)");
  r.Enum("geometry.distractors[].wall", "left", SideOrEnd(), "wall it hangs on");
  r.Num("geometry.distractors[].position_m", nullptr, -100, 100, "m", "REQUIRED. s of the centre");
  r.Num("geometry.distractors[].bottom_m", 1.2, 0.0, 5.0, "m", "height of its lower edge");
  r.Num("geometry.distractors[].width_m", 0.6, 0.05, 3.0, "m", "width");
  r.Num("geometry.distractors[].height_m", 0.8, 0.05, 3.0, "m", "height");
  r.Num("geometry.distractors[].depth_m", 0.02, 0.003, 0.5, "m", "how far it stands off the wall");
  r.Color("geometry.distractors[].color", {0.70f, 0.55f, 0.35f}, "albedo");
}

// One material per surface kind.
void AddMaterialFields(Registry& r) {
  r.Material("materials.floor", true, {0.42f, 0.40f, 0.37f}, "tiles", 0.05, 0.5, 0.008,
             {0.22f, 0.21f, 0.20f}, 0.1, 40);
  r.Material("materials.walls", true, {0.78f, 0.77f, 0.72f}, "flat", 0.04, 0.5, 0.0,
             {0.5f, 0.5f, 0.5f}, 0.02, 8);
  r.Material("materials.ceiling", true, {0.85f, 0.85f, 0.83f}, "tiles", 0.02, 0.6, 0.01,
             {0.6f, 0.6f, 0.6f}, 0.0, 8);
  r.Material("materials.doors", false, {}, "wood", 0.15, 0.5, 0.0, {0.3f, 0.3f, 0.3f}, 0.15, 30);
  r.Material("materials.frames", true, {0.55f, 0.55f, 0.56f}, "flat", 0.02, 0.5, 0.0,
             {0.3f, 0.3f, 0.3f}, 0.2, 30);
  r.Material("materials.baseboards", true, {0.25f, 0.22f, 0.20f}, "flat", 0.02, 0.5, 0.0,
             {0.3f, 0.3f, 0.3f}, 0.1, 20);
  r.Material("materials.rooms", true, {0.45f, 0.45f, 0.43f}, "flat", 0.03, 0.5, 0.0,
             {0.3f, 0.3f, 0.3f}, 0.0, 8);
}

// The pinhole camera.
void AddCameraFields(Registry& r) {
  r.Num("camera.x_m", 0.5, 0.0, 100.0, "m", "camera position along the corridor");
  r.Num("camera.y_m", 0.0, -4.0, 4.0, "m", "lateral offset from the axis, positive = left");
  r.Num("camera.height_m", 1.0, 0.05, 6.0, "m", "height of the optical centre above the floor");
  r.Num("camera.pitch_deg", 0.0, -60.0, 60.0, "deg", "positive = looking up");
  r.Num("camera.yaw_deg", 0.0, -180.0, 180.0, "deg", "0 = looking down +x, positive = left");
  r.Num("camera.roll_deg", 0.0, -45.0, 45.0, "deg",
        "positive = camera rolled clockwise as seen from behind (scene turns anticlockwise)");
  r.Num("camera.hfov_deg", 70.0, 20.0, 150.0, "deg", "horizontal field of view");
  r.Int("camera.width", 384, 16, 4096, "px", "image width");
  r.Int("camera.height", 288, 16, 4096, "px", "image height");
  r.Num("camera.near_m", 0.05, 0.001, 1.0, "m", "near clipping plane");
}

// Ambient light, ceiling lamps, sun, exposure.
void AddLightingFields(Registry& r) {
  r.Num("lighting.ambient", 0.15, 0.0, 2.0, "", "ambient radiance (white, times the albedo)");
  r.Num("lighting.color_temperature_k", 4000, 1700, 12000, "K",
        "colour temperature of the ceiling lamps (camera white-balanced for 5500 K)");
  r.Num("lighting.lamp_intensity", 1.0, 0.0, 20.0, "", "radiance scale of each lamp at 1 m");
  r.Num("lighting.lamp_falloff_m", 2.0, 0.1, 20.0, "m",
        "attenuation 1/(1+(d/falloff)^2): flat within falloff, inverse-square beyond");
  r.Num("lighting.exposure", 1.0, 0.01, 20.0, "", "linear gain on radiance before gamma");
  r.Color("lighting.background", {0.0f, 0.0f, 0.0f},
          "colour where no surface is hit (open end, windows): the sky");
  r.Bool("lighting.sun.enabled", false, "directional sunlight with hard shadows");
  r.Num("lighting.sun.azimuth_deg", 90.0, -180.0, 180.0, "deg",
        "direction towards the sun, from +x towards +y (90 = from the left)");
  r.Num("lighting.sun.elevation_deg", 35.0, 1.0, 89.0, "deg", "sun height above the horizon");
  r.Num("lighting.sun.intensity", 3.0, 0.0, 50.0, "", "sun radiance scale");
  r.Num("lighting.sun.color_temperature_k", 5500, 1700, 12000, "K", "sun colour temperature");
}

// Camera effects applied after rendering.
void AddEffectsFields(Registry& r) {
  r.Num("effects.shot_noise", 0.01, 0.0, 0.5, "", "sigma = shot_noise * sqrt(value), value in [0,1]");
  r.Num("effects.read_noise", 0.003, 0.0, 0.2, "", "Gaussian sigma in [0,1] units");
  r.Num("effects.gamma", 2.2, 1.0, 3.0, "", "display gamma (encode with 1/gamma)");
  r.Num("effects.vignetting", 0.2, 0.0, 1.0, "", "relative fall-off at the image corners");
  r.Num("effects.blur_sigma_px", 0.0, 0.0, 5.0, "px", "Gaussian blur sigma (0 = none)");
  r.Int("effects.jpeg_quality", 0, 0, 100, "", "0 = no JPEG round trip, else its quality");
  r.Int("effects.noise_seed", 1, 0, 2147483647, "", "seed of the noise");
}

std::vector<FieldSpec> MakeFields() {
  Registry r;
  AddShapeFields(r);
  AddOpeningFields(r);
  AddFixtureFields(r);
  AddMaterialFields(r);
  AddCameraFields(r);
  AddLightingFields(r);
  AddEffectsFields(r);
  return r.fields;
}

// ---- Schema tree over the registry --------------------------------------------------------

struct Node {
  const FieldSpec* spec = nullptr;      // leaf or list
  std::map<std::string, Node> children;  // object group, or a list's item fields
};

const Node& SchemaRoot() {
  static const Node root = [] {
    Node r;
    for (const FieldSpec& f : SceneFields()) {
      Node* node = &r;
      std::string part;
      std::istringstream in(f.path);
      while (std::getline(in, part, '.')) {
        if (part.size() > 2 && part.substr(part.size() - 2) == "[]") {
          part = part.substr(0, part.size() - 2);
        }
        node = &node->children[part];
      }
      node->spec = &f;
    }
    return r;
  }();
  return root;
}

// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
// adjacent characters cost 1 each (so the typo "lenght_m" is 1 from "length_m", 2 from
// "height_m").
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[a.size()][b.size()];
}

std::string Join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

[[noreturn]] void ThrowUnknown(const std::string& where, const std::string& prefix,
                               const std::string& key, const Node& parent) {
  std::string best;
  size_t best_d = std::string::npos;
  std::string known;
  for (const auto& [name, child] : parent.children) {
    const size_t d = EditDistance(key, name);
    if (d < best_d) best_d = d, best = name;
    known += (known.empty() ? "" : ", ") + name;
  }
  throw Error(where + ": unknown field '" + Join(prefix, key) + "'; did you mean '" +
              Join(prefix, best) + "'? (known here: " + known + ")");
}

std::string Num2Str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Json NormalizeNode(const Json* in, const Node& node, const std::string& path,
                   const std::string& where);

Json NormalizeLeaf(const Json* in, const FieldSpec& f, const std::string& path,
                   const std::string& where) {
  if (in == nullptr) {
    if (f.default_value.is_null()) throw Error(where + ": missing required field '" + path + "'");
    return f.default_value;
  }
  return CheckOptionValue(f, *in, path, where);
}

Json NormalizeNode(const Json* in, const Node& node, const std::string& path,
                   const std::string& where) {
  if (node.spec != nullptr && node.spec->type == FieldType::kList) {
    if (in == nullptr) return Json::array();
    if (!in->is_array()) throw Error(where + ": " + path + " must be a list [ {...}, ... ]");
    Json out = Json::array();
    Node item;
    item.children = node.children;
    for (size_t i = 0; i < in->size(); ++i) {
      out.push_back(NormalizeNode(&(*in)[i], item, path + "[" + std::to_string(i) + "]", where));
    }
    return out;
  }
  if (node.spec != nullptr) return NormalizeLeaf(in, *node.spec, path, where);
  Json empty = Json::object();
  if (in == nullptr) in = &empty;
  if (!in->is_object()) {
    throw Error(where + ": " + (path.empty() ? std::string("the scene") : path) +
                " must be a JSON object { ... }, got " + JsonExcerpt(*in));
  }
  for (const auto& [key, value] : in->items()) {
    if (!node.children.count(key)) ThrowUnknown(where, path, key, node);
  }
  Json out = Json::object();
  for (const auto& [key, child] : node.children) {
    const auto it = in->find(key);
    out[key] = NormalizeNode(it == in->end() ? nullptr : &*it, child, Join(path, key), where);
  }
  return out;
}

// ---- Conversion ---------------------------------------------------------------------------

glm::vec3 Vec3(const Json& j) { return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()}; }

WallSide Side(const Json& j) {
  const std::string s = j.get<std::string>();
  return s == "left" ? WallSide::kLeft : s == "right" ? WallSide::kRight : WallSide::kEnd;
}

MaterialSpec MaterialFrom(const Json& j) {
  MaterialSpec m;
  if (j.contains("color")) m.color = Vec3(j["color"]);
  m.texture = j["texture"].get<std::string>();
  m.noise = j["noise"];
  m.tile_size_m = j["tile_size_m"];
  m.grout_width_m = j["grout_width_m"];
  m.grout_color = Vec3(j["grout_color"]);
  m.gloss = j["gloss"];
  m.shininess = j["shininess"];
  return m;
}

const char* SideName(WallSide s) {
  return s == WallSide::kLeft ? "left" : s == WallSide::kRight ? "right" : "end";
}

// An axis-aligned rectangle on one wall, in (s, z), with the field path it came from.
struct WallItem {
  WallSide wall;
  double s0, s1, z0, z1;
  std::string path;
};

std::string Interval(double a, double b) { return "[" + Num2Str(a) + ", " + Num2Str(b) + "]"; }

}  // namespace

const std::vector<FieldSpec>& SceneFields() {
  static const std::vector<FieldSpec> fields = MakeFields();
  return fields;
}

std::string FieldTableMarkdown() { return OptionTableMarkdown(SceneFields()); }

nlohmann::json NormalizeSceneJson(const nlohmann::json& raw, const std::string& where) {
  return NormalizeNode(&raw, SchemaRoot(), "", where);
}

Scene SceneFromJson(const nlohmann::json& raw, const std::string& name, const std::string& where) {
  const Json j = NormalizeSceneJson(raw, where);
  Scene s;
  s.name = name;
  s.description = j["description"].get<std::string>();
  const Json& g = j["geometry"];
  s.geometry.width_m = g["width_m"];
  s.geometry.height_m = g["height_m"];
  s.geometry.length_m = g["length_m"];
  s.geometry.end_wall = g["end"] == "wall";
  for (const Json& d : g["doors"]) {
    DoorSpec door;
    door.wall = Side(d["wall"]);
    door.position_m = d["position_m"];
    door.width_m = d["width_m"];
    door.height_m = d["height_m"];
    door.recess_m = d["recess_m"];
    door.frame_width_m = d["frame_width_m"];
    door.color = Vec3(d["color"]);
    door.open_angle_deg = d["open_angle_deg"];
    door.hinge_far = d["hinge"] == "far";
    s.geometry.doors.push_back(door);
  }
  for (const Json& o : g["openings"]) {
    s.geometry.openings.push_back({Side(o["wall"]), o["position_m"], o["width_m"], o["depth_m"]});
  }
  for (const Json& w : g["windows"]) {
    s.geometry.windows.push_back({Side(w["wall"]), w["position_m"], w["width_m"], w["sill_m"],
                                  w["height_m"], w["depth_m"]});
  }
  for (const Json& d : g["distractors"]) {
    s.geometry.distractors.push_back({d["type"].get<std::string>(), Side(d["wall"]), d["position_m"], d["bottom_m"],
                                      d["width_m"], d["height_m"], d["depth_m"],
                                      Vec3(d["color"])});
  }
  s.geometry.baseboard = g["baseboard"]["enabled"];
  s.geometry.baseboard_height_m = g["baseboard"]["height_m"];
  s.geometry.baseboard_depth_m = g["baseboard"]["depth_m"];
  const Json& l = g["lamps"];
  s.geometry.lamps = l["enabled"];
  s.geometry.lamp_spacing_m = l["spacing_m"];
  s.geometry.lamp_first_m = l["first_m"];
  s.geometry.lamp_length_m = l["length_m"];
  s.geometry.lamp_width_m = l["width_m"];
  s.geometry.lamp_thickness_m = l["thickness_m"];

  const Json& m = j["materials"];
  s.materials.floor = MaterialFrom(m["floor"]);
  s.materials.walls = MaterialFrom(m["walls"]);
  s.materials.ceiling = MaterialFrom(m["ceiling"]);
  s.materials.doors = MaterialFrom(m["doors"]);
  s.materials.frames = MaterialFrom(m["frames"]);
  s.materials.baseboards = MaterialFrom(m["baseboards"]);
  s.materials.rooms = MaterialFrom(m["rooms"]);

  const Json& c = j["camera"];
  s.camera = {c["x_m"], c["y_m"], c["height_m"], c["pitch_deg"], c["yaw_deg"], c["roll_deg"],
              c["hfov_deg"], c["near_m"], c["width"], c["height"]};

  const Json& li = j["lighting"];
  s.lighting.ambient = li["ambient"];
  s.lighting.color_temperature_k = li["color_temperature_k"];
  s.lighting.lamp_intensity = li["lamp_intensity"];
  s.lighting.lamp_falloff_m = li["lamp_falloff_m"];
  s.lighting.exposure = li["exposure"];
  s.lighting.background = Vec3(li["background"]);
  s.lighting.sun = li["sun"]["enabled"];
  s.lighting.sun_azimuth_deg = li["sun"]["azimuth_deg"];
  s.lighting.sun_elevation_deg = li["sun"]["elevation_deg"];
  s.lighting.sun_intensity = li["sun"]["intensity"];
  s.lighting.sun_color_temperature_k = li["sun"]["color_temperature_k"];

  const Json& e = j["effects"];
  s.effects = {e["shot_noise"], e["read_noise"], e["gamma"], e["vignetting"], e["blur_sigma_px"],
               e["jpeg_quality"], e["noise_seed"].get<uint64_t>()};
  CheckSceneGeometry(s, where);
  return s;
}

namespace {

// The checks of CheckSceneGeometry, in its order; each throws Error("<where>: impossible
// geometry: <what>") at the first violation.
class GeometryChecker {
 public:
  GeometryChecker(const Scene& scene, const std::string& where)
      : scene_(scene), g_(scene.geometry), where_(where), half_w_(g_.width_m / 2) {}

  // Doors (with frames) fit their wall and the corridor height.
  void CheckDoors() {
    for (size_t i = 0; i < g_.doors.size(); ++i) {
      const DoorSpec& d = g_.doors[i];
      const std::string p = "geometry.doors[" + std::to_string(i) + "]";
      RequireWall(d.wall, p);
      const double half = d.width_m / 2 + d.frame_width_m;
      const auto [lo, hi] = WallSpan(d.wall);
      if (2 * half > hi - lo) {
        Fail(p + " is " + Num2Str(2 * half) + " m wide with its frame (width_m + 2 frame_width_m) "
             "but the " + SideName(d.wall) + " wall is only " + Num2Str(hi - lo) + " m wide");
      }
      if (d.position_m - half < lo || d.position_m + half > hi) {
        Fail(p + " spans s in " + Interval(d.position_m - half, d.position_m + half) +
             " (with its frame) but the " + SideName(d.wall) + " wall spans " + Interval(lo, hi));
      }
      if (d.height_m + d.frame_width_m > g_.height_m) {
        Fail(p + " is " + Num2Str(d.height_m + d.frame_width_m) +
             " m tall with its frame (height_m + frame_width_m) but the corridor is only " +
             Num2Str(g_.height_m) + " m tall (geometry.height_m)");
      }
      items_.push_back({d.wall, d.position_m - half, d.position_m + half, 0,
                        d.height_m + d.frame_width_m, p});
    }
  }

  // Openings (side branches) fit the corridor's length.
  void CheckOpenings() {
    for (size_t i = 0; i < g_.openings.size(); ++i) {
      const OpeningSpec& o = g_.openings[i];
      const std::string p = "geometry.openings[" + std::to_string(i) + "]";
      const double a = o.position_m - o.width_m / 2, b = o.position_m + o.width_m / 2;
      if (a < 0 || b > g_.length_m + 1e-9) {
        Fail(p + " spans x in " + Interval(a, b) + " but the " + SideName(o.wall) +
             " wall spans " + Interval(0, g_.length_m));
      }
      items_.push_back({o.wall, a, b, 0, g_.height_m, p});
    }
  }

  // Windows fit their wall, below the ceiling and above the baseboard.
  void CheckWindows() {
    for (size_t i = 0; i < g_.windows.size(); ++i) {
      const WindowSpec& w = g_.windows[i];
      const std::string p = "geometry.windows[" + std::to_string(i) + "]";
      RequireWall(w.wall, p);
      const auto [lo, hi] = WallSpan(w.wall);
      const double a = w.position_m - w.width_m / 2, b = w.position_m + w.width_m / 2;
      if (a < lo || b > hi) {
        Fail(p + " spans s in " + Interval(a, b) + " but the " + SideName(w.wall) +
             " wall spans " + Interval(lo, hi));
      }
      if (w.sill_m + w.height_m > g_.height_m) {
        Fail(p + " top at " + Num2Str(w.sill_m + w.height_m) + " m (sill_m + height_m) is above "
             "the ceiling at " + Num2Str(g_.height_m) + " m");
      }
      if (g_.baseboard && w.sill_m < g_.baseboard_height_m) {
        Fail(p + ".sill_m = " + Num2Str(w.sill_m) + " is below the baseboard top at " +
             Num2Str(g_.baseboard_height_m) + " m");
      }
      items_.push_back({w.wall, a, b, w.sill_m, w.sill_m + w.height_m, p});
    }
  }

  // Doors, openings and windows may not share any s on a wall, whatever their heights: the
  // rooms behind open doors and the window reveals would intersect.
  void CheckItemsApart() const {
    for (size_t i = 0; i < items_.size(); ++i) {
      for (size_t k = i + 1; k < items_.size(); ++k) {
        const WallItem& x = items_[i];
        const WallItem& y = items_[k];
        if (x.wall == y.wall && x.s0 < y.s1 && y.s0 < x.s1) {
          Fail(x.path + " (s in " + Interval(x.s0, x.s1) + ") overlaps " + y.path + " (s in " +
               Interval(y.s0, y.s1) + ") on the " + SideName(x.wall) + " wall");
        }
      }
    }
  }

  // Distractor boxes fit their wall, clear of the baseboards, the corridor axis and every
  // item (and earlier distractor) they would overlap in s and z.
  void CheckDistractors() {
    for (size_t i = 0; i < g_.distractors.size(); ++i) {
      const DistractorSpec& d = g_.distractors[i];
      const std::string p = "geometry.distractors[" + std::to_string(i) + "]";
      RequireWall(d.wall, p);
      const auto [lo, hi] = WallSpan(d.wall);
      const WallItem it{d.wall, d.position_m - d.width_m / 2, d.position_m + d.width_m / 2,
                        d.bottom_m, d.bottom_m + d.height_m, p};
      // Keep boxes clear of the perpendicular walls' baseboards and of each other.
      const double margin = g_.baseboard ? g_.baseboard_depth_m : 0.0;
      if (it.s0 < lo + margin || it.s1 > hi - margin) {
        Fail(p + " spans s in " + Interval(it.s0, it.s1) + " but the " + SideName(d.wall) +
             " wall spans " + Interval(lo, hi));
      }
      if (it.z1 > g_.height_m) {
        Fail(p + " top at " + Num2Str(it.z1) + " m is above the ceiling at " +
             Num2Str(g_.height_m) + " m");
      }
      if (g_.baseboard && it.z0 < g_.baseboard_height_m) {
        Fail(p + ".bottom_m = " + Num2Str(it.z0) + " is below the baseboard top at " +
             Num2Str(g_.baseboard_height_m) + " m");
      }
      if (d.depth_m > (d.wall == WallSide::kEnd ? g_.length_m : g_.width_m) / 2) {
        Fail(p + ".depth_m = " + Num2Str(d.depth_m) + " reaches past the corridor axis");
      }
      for (const WallItem& other : items_) {
        if (other.wall == it.wall && it.s0 < other.s1 && other.s0 < it.s1 &&
            it.z0 < other.z1 && other.z0 < it.z1) {
          Fail(p + " (s in " + Interval(it.s0, it.s1) + ", z in " + Interval(it.z0, it.z1) +
               ") overlaps " + other.path + " on the " + SideName(d.wall) + " wall");
        }
      }
      items_.push_back(it);
    }
  }

  // Lamps fit across the corridor and leave room below them.
  void CheckLamps() const {
    if (g_.lamps && g_.lamp_width_m > g_.width_m) {
      Fail("geometry.lamps.width_m = " + Num2Str(g_.lamp_width_m) +
           " is wider than the corridor (geometry.width_m = " + Num2Str(g_.width_m) + ")");
    }
    if (g_.lamps && g_.lamp_thickness_m >= g_.height_m - 0.5) {
      Fail("geometry.lamps.thickness_m hangs too low");
    }
    const size_t lamps = LampCentres(scene_).size();
    if (lamps > static_cast<size_t>(kMaxLamps)) {
      Fail("geometry.lamps.spacing_m = " + Num2Str(g_.lamp_spacing_m) + " puts " +
           std::to_string(lamps) + " lamps along geometry.length_m = " + Num2Str(g_.length_m) +
           "; at most " + std::to_string(kMaxLamps) + " (the renderer's light limit): use " +
           "spacing_m >= " + Num2Str(std::ceil(100.0 * g_.length_m / kMaxLamps) / 100.0));
    }
  }

  // The camera (with its near plane) is inside the corridor, off the walls, the floor, the
  // ceiling and the lamps.
  void CheckCamera() const {
    const auto& c = scene_.camera;
    const double wall_clearance = c.near_m + (g_.baseboard ? g_.baseboard_depth_m : 0.0);
    if (c.x_m <= wall_clearance || c.x_m >= g_.length_m - (g_.end_wall ? wall_clearance : 0.0)) {
      Fail("camera.x_m = " + Num2Str(c.x_m) + " is outside the corridor (x in " +
           Interval(0, g_.length_m) + ", keeping camera.near_m off the walls)");
    }
    if (std::abs(c.y_m) >= half_w_ - wall_clearance) {
      Fail("camera.y_m = " + Num2Str(c.y_m) + " is outside the corridor (|y| < " +
           Num2Str(half_w_ - wall_clearance) + ")");
    }
    const double ceiling_clearance = g_.lamps ? g_.lamp_thickness_m + c.near_m : c.near_m;
    if (c.height_m >= g_.height_m - ceiling_clearance) {
      Fail("camera.height_m = " + Num2Str(c.height_m) + " is at or above the ceiling (" +
           Num2Str(g_.height_m) + " m, less the near plane and lamps)");
    }
    if (c.height_m <= c.near_m + 1e-3 ||
        (g_.baseboard && c.height_m <= g_.baseboard_height_m + 1e-3 &&
         half_w_ - std::abs(c.y_m) < g_.baseboard_depth_m + c.near_m)) {
      Fail("camera.height_m = " + Num2Str(c.height_m) + " is too close to the floor");
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& msg) const {
    throw Error(where_ + ": impossible geometry: " + msg);
  }
  void RequireWall(WallSide wall, const std::string& path) const {
    if (wall == WallSide::kEnd && !g_.end_wall) {
      Fail(path + ".wall = end but geometry.end = open (there is no end wall)");
    }
  }
  std::pair<double, double> WallSpan(WallSide w) const {
    return w == WallSide::kEnd ? std::make_pair(-half_w_, half_w_)
                               : std::make_pair(0.0, g_.length_m);
  }

  const Scene& scene_;
  const Scene::Geometry& g_;
  const std::string& where_;
  const double half_w_;
  std::vector<WallItem> items_;  // doors (with frames), openings, windows, distractors
};

}  // namespace

void CheckSceneGeometry(const Scene& scene, const std::string& where) {
  GeometryChecker check(scene, where);
  check.CheckDoors();
  check.CheckOpenings();
  check.CheckWindows();
  check.CheckItemsApart();
  check.CheckDistractors();
  check.CheckLamps();
  check.CheckCamera();
}

void ApplyOverride(nlohmann::json* normalized, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw Error("--set '" + assignment + "': expected key=value, e.g. lighting.exposure=0.3");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  Json value;
  if (!TryParseJson(text, "--set " + key, &value)) value = text;

  Json* node = normalized;
  std::string done;
  std::istringstream in(key);
  std::string part;
  while (std::getline(in, part, '.')) {
    // "doors[2]" -> name "doors", index 2.
    std::string name = part;
    int index = -1;
    const size_t br = part.find('[');
    if (br != std::string::npos) {
      name = part.substr(0, br);
      const size_t close = part.find(']', br);
      try {
        index = std::stoi(part.substr(br + 1, close - br - 1));
      } catch (const std::exception&) {
        throw Error("--set " + key + ": bad list index in '" + part + "'");
      }
    }
    if (!node->is_object()) throw Error("--set " + key + ": '" + done + "' is not an object");
    if (!node->contains(name)) {
      std::string best;
      size_t best_d = std::string::npos;
      for (const auto& [k, v] : node->items()) {
        const size_t d = EditDistance(name, k);
        if (d < best_d) best_d = d, best = k;
      }
      throw Error("--set " + key + ": unknown field '" + Join(done, name) + "'; did you mean '" +
                  Join(done, best) + "'?");
    }
    node = &(*node)[name];
    done = Join(done, name);
    if (index >= 0) {
      if (!node->is_array() || index >= static_cast<int>(node->size())) {
        throw Error("--set " + key + ": " + done + " has " +
                    std::to_string(node->is_array() ? node->size() : 0) + " entries, no [" +
                    std::to_string(index) + "]");
      }
      node = &(*node)[index];
      done += "[" + std::to_string(index) + "]";
    }
  }
  *node = value;
}

glm::vec3 ColorTemperatureToRgb(double kelvin) {
  // Chromaticity of the Planckian locus by the cubic-spline fit of Kim, Kang et al.,
  // "Design of advanced color temperature control system for HDTV applications",
  // J. Korean Physical Society 41(6), 2002, valid 1667 K..25000 K (x within ~1e-3 of
  // Planck's law). Then xyY (Y = 1) -> XYZ -> linear sRGB (IEC 61966-2-1 matrix), a von
  // Kries-style white balance in RGB (divide by the same at 5500 K, the camera's white
  // point), and a renormalization to luminance 1 (Rec. 709 weights) so that the colour
  // temperature changes hue, not brightness. Components can exceed 1 for very warm light.
  auto raw = [](double t) {
    t = std::clamp(t, 1667.0, 25000.0);
    const double t3 = t * t * t, t2 = t * t;
    const double x = t <= 4000 ? -0.2661239e9 / t3 - 0.2343589e6 / t2 + 0.8776956e3 / t + 0.179910
                               : -3.0258469e9 / t3 + 2.1070379e6 / t2 + 0.2226347e3 / t + 0.240390;
    const double x2 = x * x, x3 = x2 * x;
    const double y = t <= 2222   ? -1.1063814 * x3 - 1.34811020 * x2 + 2.18555832 * x - 0.20219683
                     : t <= 4000 ? -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * x - 0.16748867
                                 : 3.0817580 * x3 - 5.87338670 * x2 + 3.75112997 * x - 0.37001483;
    const double X = x / y, Y = 1.0, Z = (1 - x - y) / y;
    return glm::dvec3(3.2406 * X - 1.5372 * Y - 0.4986 * Z, -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
                      0.0557 * X - 0.2040 * Y + 1.0570 * Z);
  };
  const glm::dvec3 white = raw(5500.0);
  glm::dvec3 rgb = glm::max(raw(kelvin) / white, glm::dvec3(0.0));
  rgb /= 0.2126 * rgb.r + 0.7152 * rgb.g + 0.0722 * rgb.b;
  return glm::vec3(rgb);
}

}  // namespace lineseg::scenegen
