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

}  // namespace

World BuildWorld(const Scene& scene) {
  const auto& g = scene.geometry;
  const double W = g.width_m, H = g.height_m, L = g.length_m, hw = W / 2;
  const double tb = g.baseboard ? g.baseboard_depth_m : 0.0;
  const double hb = g.baseboard ? g.baseboard_height_m : 0.0;
  Builder b;
  World& world = b.world;

  const int m_floor = b.AddMaterial(ToMaterial(scene.materials.floor, scene.materials.floor.color));
  const int m_walls = b.AddMaterial(ToMaterial(scene.materials.walls, scene.materials.walls.color));
  const int m_ceiling =
      b.AddMaterial(ToMaterial(scene.materials.ceiling, scene.materials.ceiling.color));
  const int m_frames = b.AddMaterial(ToMaterial(scene.materials.frames, scene.materials.frames.color));
  const int m_base =
      b.AddMaterial(ToMaterial(scene.materials.baseboards, scene.materials.baseboards.color));
  const int m_rooms = b.AddMaterial(ToMaterial(scene.materials.rooms, scene.materials.rooms.color));

  const WallFrame left{{0, hw, 0}, {1, 0, 0}, {0, -1, 0}};
  const WallFrame right{{0, -hw, 0}, {1, 0, 0}, {0, 1, 0}};
  const WallFrame end{{L, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  const WallFrame start{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}};
  auto frame_of = [&](WallSide s) -> const WallFrame& {
    return s == WallSide::kLeft ? left : s == WallSide::kRight ? right : end;
  };
  auto index_of = [](WallSide s) { return s == WallSide::kLeft ? 0 : s == WallSide::kRight ? 1 : 2; };

  const int floor_id = b.Object(ObjectClass::kFloor, "floor");
  const int ceiling_id = b.Object(ObjectClass::kCeiling, "ceiling");
  const int left_id = b.Object(ObjectClass::kWall, "wall_left");
  const int right_id = b.Object(ObjectClass::kWall, "wall_right");
  const int end_id = g.end_wall ? b.Object(ObjectClass::kWall, "wall_end") : 0;
  const int start_id = b.Object(ObjectClass::kWall, "wall_start");

  // Floor and ceiling of the main corridor.
  b.FlatRect(floor_id, m_floor, left, 0, L, 0, W, 0, true);
  b.FlatRect(ceiling_id, m_ceiling, left, 0, L, 0, W, H, false);

  WallItems items[3];  // left, right, end
  for (const DoorSpec& d : g.doors) {
    const double half = d.width_m / 2 + d.frame_width_m;
    items[index_of(d.wall)].holes.push_back(
        {d.position_m - half, d.position_m + half, 0, d.height_m + d.frame_width_m});
    items[index_of(d.wall)].extents.push_back({d.position_m - half, d.position_m + half});
  }
  for (const OpeningSpec& o : g.openings) {
    items[index_of(o.wall)].holes.push_back(
        {o.position_m - o.width_m / 2, o.position_m + o.width_m / 2, 0, H});
    items[index_of(o.wall)].extents.push_back(
        {o.position_m - o.width_m / 2, o.position_m + o.width_m / 2});
  }
  for (const WindowSpec& w : g.windows) {
    items[index_of(w.wall)].holes.push_back({w.position_m - w.width_m / 2,
                                             w.position_m + w.width_m / 2, w.sill_m,
                                             w.sill_m + w.height_m});
    items[index_of(w.wall)].extents.push_back(
        {w.position_m - w.width_m / 2, w.position_m + w.width_m / 2});
  }

  // Wall planes with their holes.
  for (const Rect& r : SubtractHoles({0, L, 0, H}, items[0].holes)) b.WallRect(left_id, m_walls, left, r, 0);
  for (const Rect& r : SubtractHoles({0, L, 0, H}, items[1].holes)) b.WallRect(right_id, m_walls, right, r, 0);
  if (g.end_wall) {
    for (const Rect& r : SubtractHoles({-hw, hw, 0, H}, items[2].holes)) b.WallRect(end_id, m_walls, end, r, 0);
  }
  b.WallRect(start_id, m_walls, start, {-hw, hw, 0, H}, 0);

  // Main corners and the open end.
  const double corner_z0 = hb;
  bool branch_at_end[2] = {false, false};
  for (const OpeningSpec& o : g.openings) {
    if (o.position_m + o.width_m / 2 >= L - 1e-9) branch_at_end[index_of(o.wall)] = true;
  }
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? hw : -hw;
    b.Edge({0, y, corner_z0}, {0, y, H}, "wall-wall");
    if (g.end_wall && !branch_at_end[side]) b.Edge({L, y, corner_z0}, {L, y, H}, "wall-wall");
    if (!g.end_wall) b.Edge({L, y, 0}, {L, y, H}, "opening");
  }
  if (!g.end_wall) {
    b.Edge({L, -hw, 0}, {L, hw, 0}, "opening");
    b.Edge({L, -hw, H}, {L, hw, H}, "opening");
  }

  // Wall-floor and wall-ceiling edges: along each wall, interrupted where the floor or the
  // ceiling continues through the wall (openings, door thresholds). Where a baseboard
  // stands, the floor's visible boundary is the baseboard's front bottom edge (d = tb).
  struct Span {
    double s0, s1;
    bool frame;  // on a door frame: no baseboard there
  };
  // [lo, hi]: the wall's span (ceiling line); [line_lo, line_hi]: the floor line's span;
  // returns the baseboard runs within [line_lo, line_hi] minus door frames and gaps.
  auto wall_lines = [&](const WallFrame& w, double lo, double hi, WallSide side, double line_lo,
                        double line_hi) {
    std::vector<std::pair<double, double>> gaps, frames;
    for (const DoorSpec& d : g.doors) {
      if (d.wall != side) continue;
      gaps.push_back({d.position_m - d.width_m / 2, d.position_m + d.width_m / 2});
      frames.push_back({d.position_m - d.width_m / 2 - d.frame_width_m, d.position_m - d.width_m / 2});
      frames.push_back({d.position_m + d.width_m / 2, d.position_m + d.width_m / 2 + d.frame_width_m});
    }
    for (const OpeningSpec& o : g.openings) {
      if (o.wall == side) gaps.push_back({o.position_m - o.width_m / 2, o.position_m + o.width_m / 2});
    }
    // Ceiling line: everything but openings.
    std::vector<std::pair<double, double>> ceiling_gaps;
    for (const OpeningSpec& o : g.openings) {
      if (o.wall == side) ceiling_gaps.push_back({o.position_m - o.width_m / 2, o.position_m + o.width_m / 2});
    }
    auto subtract = [](double a, double c, std::vector<std::pair<double, double>> cut) {
      std::sort(cut.begin(), cut.end());
      std::vector<std::pair<double, double>> out;
      double s = a;
      for (const auto& [c0, c1] : cut) {
        if (c0 > s) out.push_back({s, std::min(c0, c)});
        s = std::max(s, c1);
      }
      if (s < c) out.push_back({s, c});
      return out;
    };
    for (const auto& [s0, s1] : subtract(lo, hi, ceiling_gaps)) {
      b.Edge(w.At(s0, H, 0), w.At(s1, H, 0), "wall-ceiling");
    }
    std::vector<std::pair<double, double>> cut = gaps;
    cut.insert(cut.end(), frames.begin(), frames.end());
    // Baseboard runs (the wall minus door frames and gaps) and the frame pieces.
    for (const auto& [s0, s1] : subtract(line_lo, line_hi, cut)) {
      b.Edge(w.At(s0, 0, tb), w.At(s1, 0, tb), "wall-floor");
    }
    for (const auto& [s0, s1] : frames) {
      if (s1 > s0) b.Edge(w.At(s0, 0, 0), w.At(s1, 0, 0), "wall-floor");
    }
    return subtract(side == WallSide::kEnd ? line_lo : lo, side == WallSide::kEnd ? line_hi : hi, cut);
  };
  // Side baseboards run the whole length; the end and start walls' baseboards stop at the
  // side baseboards' front faces, so that no two baseboard boxes intersect.
  const int base_ids[4] = {
      g.baseboard ? b.Object(ObjectClass::kOther, "baseboard_left") : 0,
      g.baseboard ? b.Object(ObjectClass::kOther, "baseboard_right") : 0,
      g.baseboard && g.end_wall ? b.Object(ObjectClass::kOther, "baseboard_end") : 0,
      g.baseboard ? b.Object(ObjectClass::kOther, "baseboard_start") : 0};
  auto baseboard = [&](int id, const WallFrame& w, const std::vector<std::pair<double, double>>& runs,
                       double lo, double hi, bool closed_lo, bool closed_hi) {
    if (!g.baseboard) return;
    for (const auto& [s0, s1] : runs) {
      b.WallRect(id, m_base, w, {s0, s1, 0, hb}, tb);
      b.FlatRect(id, m_base, w, s0, s1, 0, tb, hb, true);
      if (!(closed_lo && s0 <= lo + 1e-9)) b.SideRect(id, m_base, w, s0, 0, hb, 0, tb, false);
      if (!(closed_hi && s1 >= hi - 1e-9)) b.SideRect(id, m_base, w, s1, 0, hb, 0, tb, true);
    }
  };
  {
    const double side_hi = g.end_wall ? L - tb : L;
    const auto runs_l = wall_lines(left, 0, L, WallSide::kLeft, tb, side_hi);
    baseboard(base_ids[0], left, runs_l, 0, L, true, g.end_wall);
    const auto runs_r = wall_lines(right, 0, L, WallSide::kRight, tb, side_hi);
    baseboard(base_ids[1], right, runs_r, 0, L, true, g.end_wall);
    if (g.end_wall) {
      const auto runs_e = wall_lines(end, -hw, hw, WallSide::kEnd, -hw + tb, hw - tb);
      baseboard(base_ids[2], end, runs_e, -hw + tb, hw - tb, true, true);
    }
    // Start wall: nothing on it.
    std::vector<std::pair<double, double>> runs_s = {{-hw + tb, hw - tb}};
    if (g.baseboard) {
      b.Edge(start.At(-hw + tb, 0, tb), start.At(hw - tb, 0, tb), "wall-floor");
    } else {
      b.Edge(start.At(-hw, 0, 0), start.At(hw, 0, 0), "wall-floor");
    }
    b.Edge(start.At(-hw, H, 0), start.At(hw, H, 0), "wall-ceiling");
    baseboard(base_ids[3], start, runs_s, -hw + tb, hw - tb, true, true);
  }

  // Side branches.
  for (size_t i = 0; i < g.openings.size(); ++i) {
    const OpeningSpec& o = g.openings[i];
    const WallFrame& w = frame_of(o.wall);
    const double a = o.position_m - o.width_m / 2, c = o.position_m + o.width_m / 2, D = o.depth_m;
    const bool at_end = c >= L - 1e-9;
    const std::string name = "branch_" + std::to_string(i);
    b.FlatRect(floor_id, m_floor, w, a, c, -D, 0, 0, true);
    b.FlatRect(ceiling_id, m_ceiling, w, a, c, -D, 0, H, false);
    const int near_id = b.Object(ObjectClass::kWall, name + "_near");
    b.SideRect(near_id, m_walls, w, a, 0, H, -D, 0, true);
    const int far_id = at_end && g.end_wall ? end_id : b.Object(ObjectClass::kWall, name + "_far");
    if (!(at_end && !g.end_wall)) b.SideRect(far_id, m_walls, w, c, 0, H, -D, 0, false);
    const int back_id = b.Object(ObjectClass::kWall, name + "_end");
    b.WallRect(back_id, m_walls, w, {a, c, 0, H}, -D);
    b.Edge(w.At(a, corner_z0, 0), w.At(a, H, 0), "opening");
    if (!at_end) b.Edge(w.At(c, corner_z0, 0), w.At(c, H, 0), "opening");
    for (double s : {a, c}) {
      if (s == c && at_end && !g.end_wall) continue;
      b.Edge(w.At(s, 0, 0), w.At(s, 0, -D), "wall-floor");
      b.Edge(w.At(s, H, 0), w.At(s, H, -D), "wall-ceiling");
      b.Edge(w.At(s, 0, -D), w.At(s, H, -D), "wall-wall");
    }
    b.Edge(w.At(a, 0, -D), w.At(c, 0, -D), "wall-floor");
    b.Edge(w.At(a, H, -D), w.At(c, H, -D), "wall-ceiling");
    if (at_end && !g.end_wall) {
      b.Edge(w.At(c, 0, 0), w.At(c, 0, -D), "opening");
      b.Edge(w.At(c, H, 0), w.At(c, H, -D), "opening");
      b.Edge(w.At(c, 0, -D), w.At(c, H, -D), "opening");
    }
  }

  // Doors: frame trim + reveals (one "other" object), threshold (floor), leaf (door), and
  // for an open door the room behind it.
  const int m_door_base = static_cast<int>(world.materials.size());
  for (size_t i = 0; i < g.doors.size(); ++i) {
    const DoorSpec& d = g.doors[i];
    const WallFrame& w = frame_of(d.wall);
    const double s0 = d.position_m - d.width_m / 2, s1 = d.position_m + d.width_m / 2;
    const double h = d.height_m, fw = d.frame_width_m, r = d.recess_m;
    const std::string name = "door_" + std::to_string(i);
    const int frame_id = b.Object(ObjectClass::kOther, name + "_frame");
    b.WallRect(frame_id, m_frames, w, {s0 - fw, s0, 0, h + fw}, 0);
    b.WallRect(frame_id, m_frames, w, {s1, s1 + fw, 0, h + fw}, 0);
    b.WallRect(frame_id, m_frames, w, {s0, s1, h, h + fw}, 0);
    b.SideRect(frame_id, m_frames, w, s0, 0, h, -r, 0, true);
    b.SideRect(frame_id, m_frames, w, s1, 0, h, -r, 0, false);
    b.FlatRect(frame_id, m_frames, w, s0, s1, -r, 0, h, false);
    b.FlatRect(floor_id, m_floor, w, s0, s1, -r, 0, 0, true);
    b.Edge(w.At(s0 - fw, 0, 0), w.At(s0 - fw, h + fw, 0), "door-frame");
    b.Edge(w.At(s1 + fw, 0, 0), w.At(s1 + fw, h + fw, 0), "door-frame");
    b.Edge(w.At(s0 - fw, h + fw, 0), w.At(s1 + fw, h + fw, 0), "door-frame");
    b.Edge(w.At(s0, 0, -r), w.At(s0, h, -r), "door-frame");
    b.Edge(w.At(s1, 0, -r), w.At(s1, h, -r), "door-frame");
    b.Edge(w.At(s0, h, -r), w.At(s1, h, -r), "door-frame");

    const int leaf_id = b.Object(ObjectClass::kDoor, name);
    const int m_leaf = b.AddMaterial(ToMaterial(scene.materials.doors, d.color));
    if (d.open_angle_deg <= 0) {
      b.WallRect(leaf_id, m_leaf, w, {s0, s1, 0, h}, -r);
      b.Edge(w.At(s0, 0, -r), w.At(s1, 0, -r), "door-frame");
      continue;
    }
    const double a = d.open_angle_deg * kPi / 180;
    const double sh = d.hinge_far ? s1 : s0, dir = d.hinge_far ? -1.0 : 1.0;
    const dvec3 hinge = w.At(sh, 0, -r);
    const dvec3 along = dir * std::cos(a) * w.s_axis - std::sin(a) * w.inward;
    const dvec3 normal = dir * std::sin(a) * w.s_axis + std::cos(a) * w.inward;
    const dvec3 free = hinge + d.width_m * along;
    const std::vector<dvec3> leaf = {hinge, free, free + h * kUp, hinge + h * kUp};
    b.Face(leaf_id, m_leaf, leaf, normal, along, kUp);
    b.Face(leaf_id, m_leaf, leaf, -normal, along, kUp);
    b.Edge(free, free + h * kUp, "door-frame");
    b.Edge(hinge + h * kUp, free + h * kUp, "door-frame");
    b.Edge(hinge, free, "door-frame");
    // The room: wide enough for the leaf, clipped halfway to the neighbouring items on this
    // wall and to the wall's own span so that rooms never intersect each other or branches.
    const double lo = d.wall == WallSide::kEnd ? -hw : 0.0, hi = d.wall == WallSide::kEnd ? hw : L;
    double rs0 = std::max(lo, s0 - 0.6), rs1 = std::min(hi, s1 + 0.6);
    for (const auto& [e0, e1] : items[index_of(d.wall)].extents) {
      if (e1 <= s0 - fw + 1e-9) rs0 = std::max(rs0, (e1 + s0 - fw) / 2);
      if (e0 >= s1 + fw - 1e-9) rs1 = std::min(rs1, (e0 + s1 + fw) / 2);
    }
    rs0 = std::min(rs0, s0 - fw);
    rs1 = std::max(rs1, s1 + fw);
    const double depth = std::max(2.5, d.width_m + 0.3), d_back = -r - depth;
    const int room_id = b.Object(ObjectClass::kOther, name + "_room");
    b.FlatRect(room_id, m_rooms, w, rs0, rs1, d_back, -r, 0, true);
    b.FlatRect(room_id, m_rooms, w, rs0, rs1, d_back, -r, H, false);
    b.WallRect(room_id, m_rooms, w, {rs0, rs1, 0, H}, d_back);
    b.SideRect(room_id, m_rooms, w, rs0, 0, H, d_back, -r, true);
    b.SideRect(room_id, m_rooms, w, rs1, 0, H, d_back, -r, false);
  }
  (void)m_door_base;

  // Windows: a hole with reveals (one "other" object) and sky behind.
  for (size_t i = 0; i < g.windows.size(); ++i) {
    const WindowSpec& win = g.windows[i];
    const WallFrame& w = frame_of(win.wall);
    const double s0 = win.position_m - win.width_m / 2, s1 = win.position_m + win.width_m / 2;
    const double z0 = win.sill_m, z1 = win.sill_m + win.height_m, t = win.depth_m;
    const int id = b.Object(ObjectClass::kOther, "window_" + std::to_string(i));
    b.FlatRect(id, m_frames, w, s0, s1, -t, 0, z0, true);
    b.FlatRect(id, m_frames, w, s0, s1, -t, 0, z1, false);
    b.SideRect(id, m_frames, w, s0, z0, z1, -t, 0, true);
    b.SideRect(id, m_frames, w, s1, z0, z1, -t, 0, false);
    for (double dd : {0.0, -t}) {
      b.Edge(w.At(s0, z0, dd), w.At(s1, z0, dd), "opening");
      b.Edge(w.At(s0, z1, dd), w.At(s1, z1, dd), "opening");
      b.Edge(w.At(s0, z0, dd), w.At(s0, z1, dd), "opening");
      b.Edge(w.At(s1, z0, dd), w.At(s1, z1, dd), "opening");
    }
  }

  // Distractors: boxes standing off the wall.
  for (size_t i = 0; i < g.distractors.size(); ++i) {
    const DistractorSpec& d = g.distractors[i];
    const WallFrame& w = frame_of(d.wall);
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
    const int m = b.AddMaterial(ToMaterial(spec, d.color));
    const int id = b.Object(ObjectClass::kOther, d.type + "_" + std::to_string(i));
    const double s0 = d.position_m - d.width_m / 2, s1 = d.position_m + d.width_m / 2;
    const double z0 = d.bottom_m, z1 = d.bottom_m + d.height_m, t = d.depth_m;
    b.WallRect(id, m, w, {s0, s1, z0, z1}, t);
    b.FlatRect(id, m, w, s0, s1, 0, t, z1, true);
    b.FlatRect(id, m, w, s0, s1, 0, t, z0, false);
    b.SideRect(id, m, w, s0, z0, z1, 0, t, false);
    b.SideRect(id, m, w, s1, z0, z1, 0, t, true);
  }

  // Ceiling lamps: bright panels (emissive material) with a point light just below each.
  const glm::vec3 lamp_rgb = ColorTemperatureToRgb(scene.lighting.color_temperature_k);
  if (g.lamps) {
    Material lamp;
    lamp.albedo = glm::vec3(0.9f);
    lamp.emission = lamp_rgb * static_cast<float>(0.8 * scene.lighting.lamp_intensity);
    const int m_lamp = b.AddMaterial(lamp);
    const double len = g.lamp_length_m, wid = g.lamp_width_m, th = g.lamp_thickness_m;
    int k = 0;
    for (double x = g.lamp_first_m; x + len / 2 <= L - 0.1; x += g.lamp_spacing_m) {
      if (x - len / 2 < 0.1) continue;
      const int id = b.Object(ObjectClass::kOther, "lamp_" + std::to_string(k++));
      const WallFrame across{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};  // s = x, d = y
      const double x0 = x - len / 2, x1 = x + len / 2, z0 = H - th;
      b.FlatRect(id, m_lamp, across, x0, x1, -wid / 2, wid / 2, z0, false);
      b.SideRect(id, m_lamp, across, x0, z0, H, -wid / 2, wid / 2, false);
      b.SideRect(id, m_lamp, across, x1, z0, H, -wid / 2, wid / 2, true);
      b.Face(id, m_lamp, {{x0, wid / 2, z0}, {x1, wid / 2, z0}, {x1, wid / 2, H}, {x0, wid / 2, H}},
             {0, 1, 0}, {1, 0, 0}, kUp);
      b.Face(id, m_lamp, {{x0, -wid / 2, z0}, {x1, -wid / 2, z0}, {x1, -wid / 2, H}, {x0, -wid / 2, H}},
             {0, -1, 0}, {1, 0, 0}, kUp);
      PointLight light;
      light.position = {x, 0, z0 - 0.05};
      light.color = lamp_rgb;
      light.intensity = static_cast<float>(scene.lighting.lamp_intensity);
      light.falloff_m = static_cast<float>(scene.lighting.lamp_falloff_m);
      world.lights.push_back(light);
    }
  }

  world.ambient = glm::vec3(static_cast<float>(scene.lighting.ambient));
  world.background = scene.lighting.background;
  if (scene.lighting.sun) {
    const double az = scene.lighting.sun_azimuth_deg * kPi / 180;
    const double el = scene.lighting.sun_elevation_deg * kPi / 180;
    world.sun.enabled = true;
    world.sun.direction = -dvec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    world.sun.color = ColorTemperatureToRgb(scene.lighting.sun_color_temperature_k);
    world.sun.intensity = static_cast<float>(scene.lighting.sun_intensity);
  }
  return world;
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
