#include "scenegen/testing/test_worlds.h"

#include <cmath>
#include <string>

namespace lineseg::scenegen::testing {

WorldFace MakeQuad(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                   const glm::dvec3& d, int object_id, int material) {
  WorldFace face;
  face.vertices = {a, b, c, d};
  const glm::dvec3 eu = glm::normalize(b - a);
  const glm::dvec3 n = glm::cross(b - a, d - a);
  const glm::dvec3 ev = glm::normalize(glm::cross(n, eu));
  for (const glm::dvec3& p : face.vertices) {
    face.uv.emplace_back(glm::dot(p - a, eu), glm::dot(p - a, ev));
  }
  face.object_id = object_id;
  face.material = material;
  return face;
}

Camera LookAtCamera(int width, int height, double hfov_deg, const glm::dvec3& position,
                    const glm::dvec3& target) {
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 0.5 * width / std::tan(0.5 * hfov_deg * M_PI / 180.0);
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  const glm::dvec3 z = glm::normalize(target - position);  // forward
  const glm::dvec3 x = glm::normalize(glm::cross(z, glm::dvec3(0, 0, 1)));  // right
  const glm::dvec3 y = glm::cross(z, x);  // down
  glm::dmat4 m(1.0);  // rows of R are x, y, z; t = -R * position
  for (int c = 0; c < 3; ++c) {
    m[c][0] = x[c];
    m[c][1] = y[c];
    m[c][2] = z[c];
  }
  m[3][0] = -glm::dot(x, position);
  m[3][1] = -glm::dot(y, position);
  m[3][2] = -glm::dot(z, position);
  camera.cam_from_world = m;
  return camera;
}

int AddObject(World* world, ObjectClass c, const std::string& name) {
  const int id = static_cast<int>(world->objects.size()) + 1;
  world->objects.push_back({id, c, name});
  return id;
}

World MakeCorridor(const CorridorOptions& o) {
  World w;
  const double L = o.length_m, hw = 0.5 * o.width_m, H = o.height_m;
  Material tiles;
  tiles.albedo = {0.55f, 0.52f, 0.48f};
  tiles.texture = TextureKind::kTiles;
  tiles.tile_size_m = 0.4f;
  tiles.grout_width_m = 0.012f;
  tiles.grout_albedo = {0.25f, 0.25f, 0.25f};
  tiles.noise_amplitude = 0.08f;
  tiles.gloss = o.floor_gloss;
  tiles.shininess = 120.0f;
  Material paint;
  paint.albedo = {0.75f, 0.72f, 0.62f};
  paint.noise_amplitude = 0.04f;
  Material ceiling = paint;
  ceiling.albedo = {0.85f, 0.85f, 0.85f};
  Material wood;
  wood.albedo = {0.45f, 0.28f, 0.15f};
  wood.texture = TextureKind::kWoodGrain;
  wood.noise_amplitude = 0.05f;
  wood.gloss = 0.1f;
  wood.shininess = 20.0f;
  Material lamp;
  lamp.albedo = {0.9f, 0.9f, 0.9f};
  lamp.emission = {4.0f, 3.9f, 3.6f};
  w.materials = {tiles, paint, ceiling, wood, lamp};
  enum { kTiles, kPaint, kCeiling, kWood, kLamp };

  const int floor = AddObject(&w, ObjectClass::kFloor, "floor");
  w.faces.push_back(MakeQuad({0, -hw, 0}, {L, -hw, 0}, {L, hw, 0}, {0, hw, 0}, floor, kTiles));
  const int ceil = AddObject(&w, ObjectClass::kCeiling, "ceiling");
  w.faces.push_back(MakeQuad({0, hw, H}, {L, hw, H}, {L, -hw, H}, {0, -hw, H}, ceil, kCeiling));
  const int left = AddObject(&w, ObjectClass::kWall, "wall_left");
  w.faces.push_back(MakeQuad({0, hw, 0}, {L, hw, 0}, {L, hw, H}, {0, hw, H}, left, kPaint));
  const int right = AddObject(&w, ObjectClass::kWall, "wall_right");
  // Window opening (sun): x in [wx0, wx1], z in [0.9, 2.1]; the wall is split into four
  // convex faces around it.
  const double wx0 = 0.45 * L, wx1 = wx0 + 1.2, wz0 = 0.9, wz1 = 2.1;
  if (o.sun) {
    auto wall = [&](double x0, double x1, double z0, double z1) {
      w.faces.push_back(MakeQuad({x1, -hw, z0}, {x0, -hw, z0}, {x0, -hw, z1}, {x1, -hw, z1},
                                 right, kPaint));
    };
    wall(0, wx0, 0, H);
    wall(wx1, L, 0, H);
    wall(wx0, wx1, 0, wz0);
    wall(wx0, wx1, wz1, H);
  } else {
    w.faces.push_back(MakeQuad({L, -hw, 0}, {0, -hw, 0}, {0, -hw, H}, {L, -hw, H}, right, kPaint));
  }
  const int end = AddObject(&w, ObjectClass::kWall, "wall_end");
  w.faces.push_back(MakeQuad({L, hw, 0}, {L, -hw, 0}, {L, -hw, H}, {L, hw, H}, end, kPaint));

  // Doors 1 cm proud of the walls, 0.9 m x 2.05 m.
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < o.doors_per_side; ++k) {
      const double x0 = (k + 0.5 + 0.35 * side) * L / (o.doors_per_side + 1), x1 = x0 + 0.9;
      const int id = AddObject(&w, ObjectClass::kDoor,
                               "door_" + std::string(side ? "right_" : "left_") + std::to_string(k));
      if (side == 0) {
        const double y = hw - 0.01;
        w.faces.push_back(MakeQuad({x0, y, 0}, {x1, y, 0}, {x1, y, 2.05}, {x0, y, 2.05}, id, kWood));
      } else {
        if (o.sun && x1 > wx0 - 0.1 && x0 < wx1 + 0.1) continue;
        const double y = -hw + 0.01;
        w.faces.push_back(MakeQuad({x1, y, 0}, {x0, y, 0}, {x0, y, 2.05}, {x1, y, 2.05}, id, kWood));
      }
    }
  }
  // Lamps: emissive 0.6 x 0.3 m panels 1 cm under the ceiling, a point light 5 cm below.
  for (int k = 0; k < o.lamps; ++k) {
    const double x = (k + 0.5) * L / o.lamps, z = H - 0.01;
    const int id = AddObject(&w, ObjectClass::kOther, "lamp_" + std::to_string(k));
    WorldFace panel = MakeQuad({x - 0.3, 0.15, z}, {x + 0.3, 0.15, z}, {x + 0.3, -0.15, z},
                               {x - 0.3, -0.15, z}, id, kLamp);
    panel.casts_shadow = false;
    w.faces.push_back(panel);
    PointLight light;
    light.position = {x, 0.0, H - 0.06};
    light.color = {1.0f, 0.96f, 0.88f};
    light.intensity = 1.2f;
    light.falloff_m = 1.5f;
    w.lights.push_back(light);
  }
  w.ambient = glm::vec3(0.04f);
  w.background = glm::vec3(0.9f, 0.95f, 1.0f);
  if (o.sun) {
    w.sun.enabled = true;
    w.sun.direction = glm::normalize(glm::dvec3(0.3, 0.8, -0.5));
    w.sun.color = {1.0f, 0.95f, 0.85f};
    w.sun.intensity = 2.5f;
  }
  return w;
}

Camera CorridorCamera(int width, int height) {
  return LookAtCamera(width, height, 70.0, {0.5, 0.2, 1.2}, {10.0, -0.1, 1.0});
}

}  // namespace lineseg::scenegen::testing
