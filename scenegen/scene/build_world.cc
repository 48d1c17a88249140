// Scene -> World: convex faces, objects, structural edges, lights, camera.
//
// Every solid is closed against the walls (a baseboard is a front, a top and end caps, the
// wall behind closes it), so nothing is seen from behind from inside the corridor.
// Touching faces share edges or meet along the boundary of at least one of them; no two
// faces cross, which the analytic ground truth relies on (groundtruth/visibility.cc).
#include <algorithm>
#include <cmath>
#include <map>

#include "scenegen/scene/scene.h"

namespace lineseg::scenegen {
namespace {

using glm::dvec3;
constexpr double kPi = 3.14159265358979323846;
constexpr dvec3 kUp{0, 0, 1};

// A wall's local frame: point(s, z, d) = origin + s * s_axis + z * up + d * inward, where d
// is the distance in front of the wall plane (into the corridor); d < 0 is behind it.
struct WallFrame {
  dvec3 origin, s_axis, inward;
  dvec3 At(double s, double z, double d) const { return origin + s * s_axis + z * kUp + d * inward; }
};

struct Rect {
  double s0, s1, z0, z1;
};

// Splits the wall rectangle minus axis-aligned holes into rectangles (convex faces): vertical
// slabs between hole breakpoints, the free z-intervals of each slab, then neighbouring slabs
// with the same free interval merged.
std::vector<Rect> SubtractHoles(const Rect& wall, const std::vector<Rect>& holes) {
  std::vector<double> xs = {wall.s0, wall.s1};
  for (const Rect& h : holes) {
    xs.push_back(std::clamp(h.s0, wall.s0, wall.s1));
    xs.push_back(std::clamp(h.s1, wall.s0, wall.s1));
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<Rect> out;
  std::map<std::pair<double, double>, size_t> open;  // free (z0, z1) -> index in out
  for (size_t i = 0; i + 1 < xs.size(); ++i) {
    const double a = xs[i], b = xs[i + 1], mid = (a + b) / 2;
    std::vector<std::pair<double, double>> covered;
    for (const Rect& h : holes) {
      if (h.s0 < mid && mid < h.s1) covered.push_back({h.z0, h.z1});
    }
    std::sort(covered.begin(), covered.end());
    std::vector<std::pair<double, double>> free;
    double z = wall.z0;
    for (const auto& [c0, c1] : covered) {
      if (c0 > z) free.push_back({z, c0});
      z = std::max(z, c1);
    }
    if (z < wall.z1) free.push_back({z, wall.z1});
    std::map<std::pair<double, double>, size_t> next;
    for (const auto& f : free) {
      const auto it = open.find(f);
      if (it != open.end() && out[it->second].s1 == a) {
        out[it->second].s1 = b;
        next[f] = it->second;
      } else {
        out.push_back({a, b, f.first, f.second});
        next[f] = out.size() - 1;
      }
    }
    open = std::move(next);
  }
  return out;
}

Material ToMaterial(const MaterialSpec& m, glm::vec3 albedo) {
  Material out;
  out.albedo = albedo;
  out.texture = m.texture == "tiles" ? TextureKind::kTiles
                : m.texture == "wood" ? TextureKind::kWoodGrain
                                      : TextureKind::kFlat;
  out.noise_amplitude = static_cast<float>(m.noise);
  out.tile_size_m = static_cast<float>(m.tile_size_m);
  out.grout_width_m = static_cast<float>(m.grout_width_m);
  out.grout_albedo = m.grout_color;
  out.gloss = static_cast<float>(m.gloss);
  out.shininess = static_cast<float>(m.shininess);
  return out;
}

class Builder {
 public:
  World world;

  int Object(ObjectClass c, const std::string& name) {
    world.objects.push_back({static_cast<int>(world.objects.size()) + 1, c, name});
    return world.objects.back().id;
  }
  int AddMaterial(const Material& m) {
    world.materials.push_back(m);
    return static_cast<int>(world.materials.size()) - 1;
  }
  // A convex planar polygon; reversed if needed so that it is CCW seen from `front`.
  // Texture coordinates are the vertex positions along `u_axis` and `v_axis`.
  void Face(int object, int material, std::vector<dvec3> v, const dvec3& front,
            const dvec3& u_axis, const dvec3& v_axis) {
    const dvec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
    if (glm::length(n) < 1e-12) return;  // degenerate (zero recess, zero frame)
    if (glm::dot(n, front) < 0) std::reverse(v.begin(), v.end());
    WorldFace f;
    f.object_id = object;
    f.material = material;
    for (const dvec3& p : v) f.uv.push_back({glm::dot(p, u_axis), glm::dot(p, v_axis)});
    f.vertices = std::move(v);
    world.faces.push_back(std::move(f));
  }
  // The rectangle {s in [s0,s1], z in [z0,z1]} at distance d in front of wall w, facing
  // `front` (default: into the corridor).
  void WallRect(int object, int material, const WallFrame& w, const Rect& r, double d) {
    Face(object, material, {w.At(r.s0, r.z0, d), w.At(r.s1, r.z0, d), w.At(r.s1, r.z1, d),
                            w.At(r.s0, r.z1, d)},
         w.inward, w.s_axis, kUp);
  }
  // Horizontal rectangle {s in [s0,s1], d in [d0,d1]} at height z, facing up or down.
  void FlatRect(int object, int material, const WallFrame& w, double s0, double s1, double d0,
                double d1, double z, bool up) {
    Face(object, material, {w.At(s0, z, d0), w.At(s1, z, d0), w.At(s1, z, d1), w.At(s0, z, d1)},
         up ? kUp : -kUp, {1, 0, 0}, {0, 1, 0});
  }
  // Rectangle perpendicular to s at s, {z in [z0,z1], d in [d0,d1]}, facing +s or -s.
  void SideRect(int object, int material, const WallFrame& w, double s, double z0, double z1,
                double d0, double d1, bool towards_plus_s) {
    Face(object, material, {w.At(s, z0, d0), w.At(s, z0, d1), w.At(s, z1, d1), w.At(s, z1, d0)},
         towards_plus_s ? w.s_axis : -w.s_axis, w.inward, kUp);
  }
  void Edge(const dvec3& a, const dvec3& b, const std::string& kind) {
    if (glm::length(b - a) > 1e-9) world.edges.push_back({a, b, kind});
  }
};

struct WallItems {
  std::vector<Rect> holes;
  std::vector<std::pair<double, double>> extents;  // s-extents of doors/openings/windows
};

using Intervals = std::vector<std::pair<double, double>>;

// [a, c] minus the intervals `cut` (any order, may overlap), in order.
Intervals Subtract(double a, double c, Intervals cut) {
  std::sort(cut.begin(), cut.end());
  Intervals out;
  double s = a;
  for (const auto& [c0, c1] : cut) {
    if (c0 > s) out.push_back({s, std::min(c0, c)});
    s = std::max(s, c1);
  }
  if (s < c) out.push_back({s, c});
  return out;
}

// Builds the world of one scene, part by part. The order of the calls in BuildWorld is the
// order of the objects, faces, edges, materials and lights in the World (ids are assigned in
// order, and files list them so).
class CorridorBuilder : public Builder {
 public:
  // Adds the six structural materials and the floor, ceiling and wall objects.
  explicit CorridorBuilder(const Scene& scene)
      : scene_(scene),
        g_(scene.geometry),
        W_(g_.width_m),
        H_(g_.height_m),
        L_(g_.length_m),
        hw_(W_ / 2),
        tb_(g_.baseboard ? g_.baseboard_depth_m : 0.0),
        hb_(g_.baseboard ? g_.baseboard_height_m : 0.0),
        left_{{0, hw_, 0}, {1, 0, 0}, {0, -1, 0}},
        right_{{0, -hw_, 0}, {1, 0, 0}, {0, 1, 0}},
        end_{{L_, 0, 0}, {0, 1, 0}, {-1, 0, 0}},
        start_{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}} {
    const auto& m = scene.materials;
    m_floor_ = AddMaterial(ToMaterial(m.floor, m.floor.color));
    m_walls_ = AddMaterial(ToMaterial(m.walls, m.walls.color));
    m_ceiling_ = AddMaterial(ToMaterial(m.ceiling, m.ceiling.color));
    m_frames_ = AddMaterial(ToMaterial(m.frames, m.frames.color));
    m_base_ = AddMaterial(ToMaterial(m.baseboards, m.baseboards.color));
    m_rooms_ = AddMaterial(ToMaterial(m.rooms, m.rooms.color));
    floor_id_ = Object(ObjectClass::kFloor, "floor");
    ceiling_id_ = Object(ObjectClass::kCeiling, "ceiling");
    left_id_ = Object(ObjectClass::kWall, "wall_left");
    right_id_ = Object(ObjectClass::kWall, "wall_right");
    end_id_ = g_.end_wall ? Object(ObjectClass::kWall, "wall_end") : 0;
    start_id_ = Object(ObjectClass::kWall, "wall_start");
    CollectWallItems();
  }

  // Floor and ceiling of the main corridor.
  void AddFloorAndCeiling() {
    FlatRect(floor_id_, m_floor_, left_, 0, L_, 0, W_, 0, true);
    FlatRect(ceiling_id_, m_ceiling_, left_, 0, L_, 0, W_, H_, false);
  }

  // Wall planes with the holes of their doors, openings and windows.
  void AddWallPlanes() {
    for (const Rect& r : SubtractHoles({0, L_, 0, H_}, items_[0].holes)) {
      WallRect(left_id_, m_walls_, left_, r, 0);
    }
    for (const Rect& r : SubtractHoles({0, L_, 0, H_}, items_[1].holes)) {
      WallRect(right_id_, m_walls_, right_, r, 0);
    }
    if (g_.end_wall) {
      for (const Rect& r : SubtractHoles({-hw_, hw_, 0, H_}, items_[2].holes)) {
        WallRect(end_id_, m_walls_, end_, r, 0);
      }
    }
    WallRect(start_id_, m_walls_, start_, {-hw_, hw_, 0, H_}, 0);
  }

  // Main corners (wall-wall, above the baseboards) and the edges of an open end.
  void AddCorners() {
    bool branch_at_end[2] = {false, false};
    for (const OpeningSpec& o : g_.openings) {
      if (o.position_m + o.width_m / 2 >= L_ - 1e-9) branch_at_end[IndexOf(o.wall)] = true;
    }
    for (int side = 0; side < 2; ++side) {
      const double y = side == 0 ? hw_ : -hw_;
      Edge({0, y, hb_}, {0, y, H_}, "wall-wall");
      if (g_.end_wall && !branch_at_end[side]) Edge({L_, y, hb_}, {L_, y, H_}, "wall-wall");
      if (!g_.end_wall) Edge({L_, y, 0}, {L_, y, H_}, "opening");
    }
    if (!g_.end_wall) {
      Edge({L_, -hw_, 0}, {L_, hw_, 0}, "opening");
      Edge({L_, -hw_, H_}, {L_, hw_, H_}, "opening");
    }
  }

  // Wall-floor and wall-ceiling edges of every wall and the baseboards. Side baseboards run
  // the whole length; the end and start walls' baseboards stop at the side baseboards' front
  // faces, so that no two baseboard boxes intersect.
  void AddWallLinesAndBaseboards() {
    const int base_ids[4] = {
        g_.baseboard ? Object(ObjectClass::kOther, "baseboard_left") : 0,
        g_.baseboard ? Object(ObjectClass::kOther, "baseboard_right") : 0,
        g_.baseboard && g_.end_wall ? Object(ObjectClass::kOther, "baseboard_end") : 0,
        g_.baseboard ? Object(ObjectClass::kOther, "baseboard_start") : 0};
    const double side_hi = g_.end_wall ? L_ - tb_ : L_;
    const Intervals runs_l = WallLines(left_, 0, L_, WallSide::kLeft, tb_, side_hi);
    Baseboard(base_ids[0], left_, runs_l, 0, L_, true, g_.end_wall);
    const Intervals runs_r = WallLines(right_, 0, L_, WallSide::kRight, tb_, side_hi);
    Baseboard(base_ids[1], right_, runs_r, 0, L_, true, g_.end_wall);
    if (g_.end_wall) {
      const Intervals runs_e = WallLines(end_, -hw_, hw_, WallSide::kEnd, -hw_ + tb_, hw_ - tb_);
      Baseboard(base_ids[2], end_, runs_e, -hw_ + tb_, hw_ - tb_, true, true);
    }
    // Start wall: nothing on it.
    if (g_.baseboard) {
      Edge(start_.At(-hw_ + tb_, 0, tb_), start_.At(hw_ - tb_, 0, tb_), "wall-floor");
    } else {
      Edge(start_.At(-hw_, 0, 0), start_.At(hw_, 0, 0), "wall-floor");
    }
    Edge(start_.At(-hw_, H_, 0), start_.At(hw_, H_, 0), "wall-ceiling");
    Baseboard(base_ids[3], start_, {{-hw_ + tb_, hw_ - tb_}}, -hw_ + tb_, hw_ - tb_, true, true);
  }

  // Side branch i: floor, ceiling, near/far/back walls and their edges.
  void AddBranch(size_t i) {
    const OpeningSpec& o = g_.openings[i];
    const WallFrame& w = FrameOf(o.wall);
    const double a = o.position_m - o.width_m / 2, c = o.position_m + o.width_m / 2, D = o.depth_m;
    const bool at_end = c >= L_ - 1e-9;
    const std::string name = "branch_" + std::to_string(i);
    FlatRect(floor_id_, m_floor_, w, a, c, -D, 0, 0, true);
    FlatRect(ceiling_id_, m_ceiling_, w, a, c, -D, 0, H_, false);
    const int near_id = Object(ObjectClass::kWall, name + "_near");
    SideRect(near_id, m_walls_, w, a, 0, H_, -D, 0, true);
    const int far_id =
        at_end && g_.end_wall ? end_id_ : Object(ObjectClass::kWall, name + "_far");
    if (!(at_end && !g_.end_wall)) SideRect(far_id, m_walls_, w, c, 0, H_, -D, 0, false);
    const int back_id = Object(ObjectClass::kWall, name + "_end");
    WallRect(back_id, m_walls_, w, {a, c, 0, H_}, -D);
    Edge(w.At(a, hb_, 0), w.At(a, H_, 0), "opening");
    if (!at_end) Edge(w.At(c, hb_, 0), w.At(c, H_, 0), "opening");
    for (double s : {a, c}) {
      if (s == c && at_end && !g_.end_wall) continue;
      Edge(w.At(s, 0, 0), w.At(s, 0, -D), "wall-floor");
      Edge(w.At(s, H_, 0), w.At(s, H_, -D), "wall-ceiling");
      Edge(w.At(s, 0, -D), w.At(s, H_, -D), "wall-wall");
    }
    Edge(w.At(a, 0, -D), w.At(c, 0, -D), "wall-floor");
    Edge(w.At(a, H_, -D), w.At(c, H_, -D), "wall-ceiling");
    if (at_end && !g_.end_wall) {
      Edge(w.At(c, 0, 0), w.At(c, 0, -D), "opening");
      Edge(w.At(c, H_, 0), w.At(c, H_, -D), "opening");
      Edge(w.At(c, 0, -D), w.At(c, H_, -D), "opening");
    }
  }

  // Door i: frame trim + reveals (one "other" object), threshold (floor), leaf (door), and
  // for an open door the room behind it.
  void AddDoor(size_t i) {
    const DoorSpec& d = g_.doors[i];
    const std::string name = "door_" + std::to_string(i);
    AddDoorFrame(d, name);
    const int leaf_id = Object(ObjectClass::kDoor, name);
    const int m_leaf = AddMaterial(ToMaterial(scene_.materials.doors, d.color));
    const WallFrame& w = FrameOf(d.wall);
    const double s0 = d.position_m - d.width_m / 2, s1 = d.position_m + d.width_m / 2;
    const double h = d.height_m, r = d.recess_m;
    if (d.open_angle_deg <= 0) {
      WallRect(leaf_id, m_leaf, w, {s0, s1, 0, h}, -r);
      Edge(w.At(s0, 0, -r), w.At(s1, 0, -r), "door-frame");
      return;
    }
    const double a = d.open_angle_deg * kPi / 180;
    const double sh = d.hinge_far ? s1 : s0, dir = d.hinge_far ? -1.0 : 1.0;
    const dvec3 hinge = w.At(sh, 0, -r);
    const dvec3 along = dir * std::cos(a) * w.s_axis - std::sin(a) * w.inward;
    const dvec3 normal = dir * std::sin(a) * w.s_axis + std::cos(a) * w.inward;
    const dvec3 free = hinge + d.width_m * along;
    const std::vector<dvec3> leaf = {hinge, free, free + h * kUp, hinge + h * kUp};
    Face(leaf_id, m_leaf, leaf, normal, along, kUp);
    Face(leaf_id, m_leaf, leaf, -normal, along, kUp);
    Edge(free, free + h * kUp, "door-frame");
    Edge(hinge + h * kUp, free + h * kUp, "door-frame");
    Edge(hinge, free, "door-frame");
    AddDoorRoom(d, name);
  }

  // Window i: a hole with reveals (one "other" object) and sky behind.
  void AddWindow(size_t i) {
    const WindowSpec& win = g_.windows[i];
    const WallFrame& w = FrameOf(win.wall);
    const double s0 = win.position_m - win.width_m / 2, s1 = win.position_m + win.width_m / 2;
    const double z0 = win.sill_m, z1 = win.sill_m + win.height_m, t = win.depth_m;
    const int id = Object(ObjectClass::kOther, "window_" + std::to_string(i));
    FlatRect(id, m_frames_, w, s0, s1, -t, 0, z0, true);
    FlatRect(id, m_frames_, w, s0, s1, -t, 0, z1, false);
    SideRect(id, m_frames_, w, s0, z0, z1, -t, 0, true);
    SideRect(id, m_frames_, w, s1, z0, z1, -t, 0, false);
    for (double dd : {0.0, -t}) {
      Edge(w.At(s0, z0, dd), w.At(s1, z0, dd), "opening");
      Edge(w.At(s0, z1, dd), w.At(s1, z1, dd), "opening");
      Edge(w.At(s0, z0, dd), w.At(s0, z1, dd), "opening");
      Edge(w.At(s1, z0, dd), w.At(s1, z1, dd), "opening");
    }
  }

  // Distractor i: a box standing off the wall, with a material by its type.
  void AddDistractor(size_t i) {
    const DistractorSpec& d = g_.distractors[i];
    const WallFrame& w = FrameOf(d.wall);
    MaterialSpec spec;
    spec.texture = "flat";
    spec.noise = 0.02;
    spec.tile_size_m = 0.5;
    spec.grout_color = d.color * 0.4f;
    spec.shininess = 20;
    if (d.type == "notice_board") spec.noise = 0.25;
    if (d.type == "poster") spec.gloss = 0.1;
    if (d.type == "extinguisher_box") spec.gloss = 0.5, spec.shininess = 60;
    if (d.type == "vent") spec.texture = "tiles", spec.tile_size_m = 0.04, spec.grout_width_m = 0.012;
    const int m = AddMaterial(ToMaterial(spec, d.color));
    const int id = Object(ObjectClass::kOther, d.type + "_" + std::to_string(i));
    const double s0 = d.position_m - d.width_m / 2, s1 = d.position_m + d.width_m / 2;
    const double z0 = d.bottom_m, z1 = d.bottom_m + d.height_m, t = d.depth_m;
    WallRect(id, m, w, {s0, s1, z0, z1}, t);
    FlatRect(id, m, w, s0, s1, 0, t, z1, true);
    FlatRect(id, m, w, s0, s1, 0, t, z0, false);
    SideRect(id, m, w, s0, z0, z1, 0, t, false);
    SideRect(id, m, w, s1, z0, z1, 0, t, true);
  }

  // Ceiling lamps: bright panels (emissive material) with a point light just below each.
  void AddLamps() {
    if (!g_.lamps) return;
    const glm::vec3 lamp_rgb = ColorTemperatureToRgb(scene_.lighting.color_temperature_k);
    Material lamp;
    lamp.albedo = glm::vec3(0.9f);
    lamp.emission = lamp_rgb * static_cast<float>(0.8 * scene_.lighting.lamp_intensity);
    const int m_lamp = AddMaterial(lamp);
    const double len = g_.lamp_length_m, wid = g_.lamp_width_m, th = g_.lamp_thickness_m;
    int k = 0;
    for (double x = g_.lamp_first_m; x + len / 2 <= L_ - 0.1; x += g_.lamp_spacing_m) {
      if (x - len / 2 < 0.1) continue;
      const int id = Object(ObjectClass::kOther, "lamp_" + std::to_string(k++));
      const WallFrame across{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};  // s = x, d = y
      const double x0 = x - len / 2, x1 = x + len / 2, z0 = H_ - th;
      FlatRect(id, m_lamp, across, x0, x1, -wid / 2, wid / 2, z0, false);
      SideRect(id, m_lamp, across, x0, z0, H_, -wid / 2, wid / 2, false);
      SideRect(id, m_lamp, across, x1, z0, H_, -wid / 2, wid / 2, true);
      Face(id, m_lamp, {{x0, wid / 2, z0}, {x1, wid / 2, z0}, {x1, wid / 2, H_}, {x0, wid / 2, H_}},
           {0, 1, 0}, {1, 0, 0}, kUp);
      Face(id, m_lamp,
           {{x0, -wid / 2, z0}, {x1, -wid / 2, z0}, {x1, -wid / 2, H_}, {x0, -wid / 2, H_}},
           {0, -1, 0}, {1, 0, 0}, kUp);
      PointLight light;
      light.position = {x, 0, z0 - 0.05};
      light.color = lamp_rgb;
      light.intensity = static_cast<float>(scene_.lighting.lamp_intensity);
      light.falloff_m = static_cast<float>(scene_.lighting.lamp_falloff_m);
      world.lights.push_back(light);
    }
  }

  // Ambient light, background (sky) and the sun.
  void SetSkyAndSun() {
    const auto& l = scene_.lighting;
    world.ambient = glm::vec3(static_cast<float>(l.ambient));
    world.background = l.background;
    if (!l.sun) return;
    const double az = l.sun_azimuth_deg * kPi / 180;
    const double el = l.sun_elevation_deg * kPi / 180;
    world.sun.enabled = true;
    world.sun.direction =
        -dvec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    world.sun.color = ColorTemperatureToRgb(l.sun_color_temperature_k);
    world.sun.intensity = static_cast<float>(l.sun_intensity);
  }

 private:
  static int IndexOf(WallSide s) {
    return s == WallSide::kLeft ? 0 : s == WallSide::kRight ? 1 : 2;
  }
  const WallFrame& FrameOf(WallSide s) const {
    return s == WallSide::kLeft ? left_ : s == WallSide::kRight ? right_ : end_;
  }

  // The holes and s-extents of the doors, openings and windows of each wall.
  void CollectWallItems() {
    for (const DoorSpec& d : g_.doors) {
      const double half = d.width_m / 2 + d.frame_width_m;
      items_[IndexOf(d.wall)].holes.push_back(
          {d.position_m - half, d.position_m + half, 0, d.height_m + d.frame_width_m});
      items_[IndexOf(d.wall)].extents.push_back({d.position_m - half, d.position_m + half});
    }
    for (const OpeningSpec& o : g_.openings) {
      items_[IndexOf(o.wall)].holes.push_back(
          {o.position_m - o.width_m / 2, o.position_m + o.width_m / 2, 0, H_});
      items_[IndexOf(o.wall)].extents.push_back(
          {o.position_m - o.width_m / 2, o.position_m + o.width_m / 2});
    }
    for (const WindowSpec& w : g_.windows) {
      items_[IndexOf(w.wall)].holes.push_back({w.position_m - w.width_m / 2,
                                               w.position_m + w.width_m / 2, w.sill_m,
                                               w.sill_m + w.height_m});
      items_[IndexOf(w.wall)].extents.push_back(
          {w.position_m - w.width_m / 2, w.position_m + w.width_m / 2});
    }
  }

  // The wall-floor and wall-ceiling edges of one wall, interrupted where the floor or the
  // ceiling continues through the wall (openings, door thresholds). Where a baseboard
  // stands, the floor's visible boundary is the baseboard's front bottom edge (d = tb).
  // [lo, hi]: the wall's span (ceiling line); [line_lo, line_hi]: the floor line's span.
  // Returns the baseboard runs (the wall minus door frames and gaps; within
  // [line_lo, line_hi] on the end wall, [lo, hi] on the sides).
  Intervals WallLines(const WallFrame& w, double lo, double hi, WallSide side, double line_lo,
                      double line_hi) {
    Intervals gaps, frames, ceiling_gaps;
    for (const DoorSpec& d : g_.doors) {
      if (d.wall != side) continue;
      gaps.push_back({d.position_m - d.width_m / 2, d.position_m + d.width_m / 2});
      frames.push_back(
          {d.position_m - d.width_m / 2 - d.frame_width_m, d.position_m - d.width_m / 2});
      frames.push_back(
          {d.position_m + d.width_m / 2, d.position_m + d.width_m / 2 + d.frame_width_m});
    }
    for (const OpeningSpec& o : g_.openings) {
      if (o.wall == side) gaps.push_back({o.position_m - o.width_m / 2, o.position_m + o.width_m / 2});
    }
    // Ceiling line: everything but openings.
    for (const OpeningSpec& o : g_.openings) {
      if (o.wall == side) {
        ceiling_gaps.push_back({o.position_m - o.width_m / 2, o.position_m + o.width_m / 2});
      }
    }
    for (const auto& [s0, s1] : Subtract(lo, hi, ceiling_gaps)) {
      Edge(w.At(s0, H_, 0), w.At(s1, H_, 0), "wall-ceiling");
    }
    Intervals cut = gaps;
    cut.insert(cut.end(), frames.begin(), frames.end());
    // Baseboard runs (the wall minus door frames and gaps) and the frame pieces.
    for (const auto& [s0, s1] : Subtract(line_lo, line_hi, cut)) {
      Edge(w.At(s0, 0, tb_), w.At(s1, 0, tb_), "wall-floor");
    }
    for (const auto& [s0, s1] : frames) {
      if (s1 > s0) Edge(w.At(s0, 0, 0), w.At(s1, 0, 0), "wall-floor");
    }
    return Subtract(side == WallSide::kEnd ? line_lo : lo, side == WallSide::kEnd ? line_hi : hi,
                    cut);
  }

  // The baseboard boxes of the runs on wall w: front, top and the end caps that no other
  // baseboard closes ([lo, hi] is the span whose ends are closed when closed_lo/closed_hi).
  void Baseboard(int id, const WallFrame& w, const Intervals& runs, double lo, double hi,
                 bool closed_lo, bool closed_hi) {
    if (!g_.baseboard) return;
    for (const auto& [s0, s1] : runs) {
      WallRect(id, m_base_, w, {s0, s1, 0, hb_}, tb_);
      FlatRect(id, m_base_, w, s0, s1, 0, tb_, hb_, true);
      if (!(closed_lo && s0 <= lo + 1e-9)) SideRect(id, m_base_, w, s0, 0, hb_, 0, tb_, false);
      if (!(closed_hi && s1 >= hi - 1e-9)) SideRect(id, m_base_, w, s1, 0, hb_, 0, tb_, true);
    }
  }

  // The frame trim and reveals of door d (one "other" object), the threshold and the
  // frame's edges.
  void AddDoorFrame(const DoorSpec& d, const std::string& name) {
    const WallFrame& w = FrameOf(d.wall);
    const double s0 = d.position_m - d.width_m / 2, s1 = d.position_m + d.width_m / 2;
    const double h = d.height_m, fw = d.frame_width_m, r = d.recess_m;
    const int frame_id = Object(ObjectClass::kOther, name + "_frame");
    WallRect(frame_id, m_frames_, w, {s0 - fw, s0, 0, h + fw}, 0);
    WallRect(frame_id, m_frames_, w, {s1, s1 + fw, 0, h + fw}, 0);
    WallRect(frame_id, m_frames_, w, {s0, s1, h, h + fw}, 0);
    SideRect(frame_id, m_frames_, w, s0, 0, h, -r, 0, true);
    SideRect(frame_id, m_frames_, w, s1, 0, h, -r, 0, false);
    FlatRect(frame_id, m_frames_, w, s0, s1, -r, 0, h, false);
    FlatRect(floor_id_, m_floor_, w, s0, s1, -r, 0, 0, true);
    Edge(w.At(s0 - fw, 0, 0), w.At(s0 - fw, h + fw, 0), "door-frame");
    Edge(w.At(s1 + fw, 0, 0), w.At(s1 + fw, h + fw, 0), "door-frame");
    Edge(w.At(s0 - fw, h + fw, 0), w.At(s1 + fw, h + fw, 0), "door-frame");
    Edge(w.At(s0, 0, -r), w.At(s0, h, -r), "door-frame");
    Edge(w.At(s1, 0, -r), w.At(s1, h, -r), "door-frame");
    Edge(w.At(s0, h, -r), w.At(s1, h, -r), "door-frame");
  }

  // The room behind open door d: wide enough for the leaf, clipped halfway to the
  // neighbouring items on this wall and to the wall's own span so that rooms never
  // intersect each other or branches.
  void AddDoorRoom(const DoorSpec& d, const std::string& name) {
    const WallFrame& w = FrameOf(d.wall);
    const double s0 = d.position_m - d.width_m / 2, s1 = d.position_m + d.width_m / 2;
    const double fw = d.frame_width_m, r = d.recess_m;
    const double lo = d.wall == WallSide::kEnd ? -hw_ : 0.0;
    const double hi = d.wall == WallSide::kEnd ? hw_ : L_;
    double rs0 = std::max(lo, s0 - 0.6), rs1 = std::min(hi, s1 + 0.6);
    for (const auto& [e0, e1] : items_[IndexOf(d.wall)].extents) {
      if (e1 <= s0 - fw + 1e-9) rs0 = std::max(rs0, (e1 + s0 - fw) / 2);
      if (e0 >= s1 + fw - 1e-9) rs1 = std::min(rs1, (e0 + s1 + fw) / 2);
    }
    rs0 = std::min(rs0, s0 - fw);
    rs1 = std::max(rs1, s1 + fw);
    const double depth = std::max(2.5, d.width_m + 0.3), d_back = -r - depth;
    const int room_id = Object(ObjectClass::kOther, name + "_room");
    FlatRect(room_id, m_rooms_, w, rs0, rs1, d_back, -r, 0, true);
    FlatRect(room_id, m_rooms_, w, rs0, rs1, d_back, -r, H_, false);
    WallRect(room_id, m_rooms_, w, {rs0, rs1, 0, H_}, d_back);
    SideRect(room_id, m_rooms_, w, rs0, 0, H_, d_back, -r, true);
    SideRect(room_id, m_rooms_, w, rs1, 0, H_, d_back, -r, false);
  }

  const Scene& scene_;
  const Scene::Geometry& g_;
  // Corridor width, height, length, half width; baseboard depth and height (0 without).
  const double W_, H_, L_, hw_, tb_, hb_;
  const WallFrame left_, right_, end_, start_;
  int m_floor_ = 0, m_walls_ = 0, m_ceiling_ = 0, m_frames_ = 0, m_base_ = 0, m_rooms_ = 0;
  int floor_id_ = 0, ceiling_id_ = 0, left_id_ = 0, right_id_ = 0, end_id_ = 0, start_id_ = 0;
  WallItems items_[3];  // left, right, end
};

}  // namespace

World BuildWorld(const Scene& scene) {
  CorridorBuilder b(scene);
  b.AddFloorAndCeiling();
  b.AddWallPlanes();
  b.AddCorners();
  b.AddWallLinesAndBaseboards();
  for (size_t i = 0; i < scene.geometry.openings.size(); ++i) b.AddBranch(i);
  for (size_t i = 0; i < scene.geometry.doors.size(); ++i) b.AddDoor(i);
  for (size_t i = 0; i < scene.geometry.windows.size(); ++i) b.AddWindow(i);
  for (size_t i = 0; i < scene.geometry.distractors.size(); ++i) b.AddDistractor(i);
  b.AddLamps();
  b.SetSkyAndSun();
  return std::move(b.world);
}

Camera MakeCamera(const Scene& scene) {
  const auto& c = scene.camera;
  Camera cam;
  cam.width = c.width;
  cam.height = c.height;
  // The horizontal field of view spans the full image width [-0.5, W-0.5] (W pixels).
  cam.fx = cam.fy = (c.width / 2.0) / std::tan(c.hfov_deg * kPi / 360.0);
  cam.cx = (c.width - 1) / 2.0;
  cam.cy = (c.height - 1) / 2.0;
  cam.near_m = c.near_m;
  cam.far_m = 2.0 * (scene.geometry.length_m + scene.geometry.width_m + 50.0);
  // Camera axes in the world: forward f from yaw (about z, from +x towards +y) and pitch
  // (up positive); right r0 = horizontal and perpendicular to f; down d0 = f x r0, so that
  // (r, d, f) is right-handed like OpenCV's (x, y, z). Roll turns r towards d.
  const double y = c.yaw_deg * kPi / 180, p = c.pitch_deg * kPi / 180, r = c.roll_deg * kPi / 180;
  const dvec3 f(std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p));
  const dvec3 r0(std::sin(y), -std::cos(y), 0.0);
  const dvec3 d0 = glm::cross(f, r0);
  const dvec3 right = std::cos(r) * r0 + std::sin(r) * d0;
  const dvec3 down = -std::sin(r) * r0 + std::cos(r) * d0;
  const dvec3 centre(c.x_m, c.y_m, c.height_m);
  glm::dmat4 m(1.0);
  const dvec3 rows[3] = {right, down, f};
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) m[k][i] = rows[i][k];  // glm: m[column][row]
    m[3][i] = -glm::dot(rows[i], centre);
  }
  cam.cam_from_world = m;
  return cam;
}

CameraEffects MakeEffects(const Scene& scene) {
  const auto& e = scene.effects;
  CameraEffects out;
  out.exposure = static_cast<float>(scene.lighting.exposure);
  out.vignetting = static_cast<float>(e.vignetting);
  out.blur_sigma_px = static_cast<float>(e.blur_sigma_px);
  out.shot_noise = static_cast<float>(e.shot_noise);
  out.read_noise = static_cast<float>(e.read_noise);
  out.gamma = static_cast<float>(e.gamma);
  out.jpeg_quality = e.jpeg_quality;
  out.noise_seed = e.noise_seed;
  return out;
}

nlohmann::json EffectiveLighting(const Scene& scene) {
  const auto& l = scene.lighting;
  auto rgb = [](glm::vec3 c) { return nlohmann::json::array({c.r, c.g, c.b}); };
  nlohmann::json j;
  j["ambient"] = l.ambient;
  j["exposure"] = l.exposure;
  j["color_temperature_k"] = l.color_temperature_k;
  j["lamp_rgb"] = rgb(ColorTemperatureToRgb(l.color_temperature_k));
  j["lamp_intensity"] = l.lamp_intensity;
  j["lamp_falloff_m"] = l.lamp_falloff_m;
  j["background"] = rgb(l.background);
  j["sun"] = {{"enabled", l.sun}};
  if (l.sun) {
    const double az = l.sun_azimuth_deg * kPi / 180, el = l.sun_elevation_deg * kPi / 180;
    j["sun"]["azimuth_deg"] = l.sun_azimuth_deg;
    j["sun"]["elevation_deg"] = l.sun_elevation_deg;
    j["sun"]["intensity"] = l.sun_intensity;
    j["sun"]["color_temperature_k"] = l.sun_color_temperature_k;
    j["sun"]["rgb"] = rgb(ColorTemperatureToRgb(l.sun_color_temperature_k));
    j["sun"]["direction"] = {-std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az), -std::sin(el)};
  }
  return j;
}

}  // namespace lineseg::scenegen
