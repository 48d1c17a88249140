#pragma once
// The renderable world: what scene/ builds from a scene description and what both the
// GL renderer (render/) and the analytic ground truth (groundtruth/) consume. Plain data.
//
// Conventions:
//  * World frame: metres, right-handed, z up. The corridor runs along +x from x = 0; the
//    floor is the plane z = 0; y is across the corridor (left wall at y = +width/2 as seen
//    looking down +x).
//  * Every surface is a planar convex polygon (`WorldFace`), listed counter-clockwise as
//    seen from its front side, so its normal (right-hand rule) points towards the viewer
//    who sees the front (the shading normal). Visibility is TWO-SIDED: the renderer does
//    not cull back faces and the ground truth does not either, so both agree whatever a
//    face's winding. scene/ still builds closed surfaces (no surface is seen from behind
//    from inside the corridor) and gives double-sided things (an open door leaf) two faces
//    with opposite windings so that each side is shaded with its own normal. Objects with holes (a wall with a door opening) are several faces
//    sharing one object id; non-convex outlines are split into convex faces by scene/.
//  * Camera frame (OpenCV): x right, y down, z forward. A world point X maps to
//        X_cam = R * X + t          (cam_from_world = [R | t])
//        u = fx * X_cam.x / X_cam.z + cx,   v = fy * X_cam.y / X_cam.z + cy
//    in pixel coordinates with pixel centres at integers (core/geometry.h).

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace lineseg::scenegen {

enum class ObjectClass { kFloor, kCeiling, kWall, kDoor, kOther };
const char* ObjectClassName(ObjectClass c);  // "floor", "ceiling", "wall", "door", "other"

// Procedural texture evaluated in the fragment shader from the face's texture coordinates
// (metres along the surface).
enum class TextureKind {
  kFlat,        // plain albedo, plus `noise_amplitude` value noise ("slight wall-paint noise")
  kTiles,       // square tiles of `tile_size_m` with grout lines `grout_width_m` wide
  kWoodGrain,   // wavy streaks along the texture's v axis (doors)
};

struct Material {
  glm::vec3 albedo{0.7f};          // linear RGB reflectance in [0, 1]
  TextureKind texture = TextureKind::kFlat;
  float noise_amplitude = 0.0f;    // relative albedo variation in [0, 0.5]
  float tile_size_m = 0.5f;        // kTiles: tile edge length, metres
  float grout_width_m = 0.01f;     // kTiles: grout line width, metres
  glm::vec3 grout_albedo{0.3f};    // kTiles: grout colour, linear RGB
  float gloss = 0.0f;              // specular reflectance in [0, 1] (0 = matte)
  float shininess = 32.0f;         // Blinn-Phong exponent; larger = tighter highlights
  // Linear RGB radiance the surface emits whatever the lighting (ceiling lamp panels), added
  // to the shaded colour before the camera effects. 0 for everything but lamps.
  glm::vec3 emission{0.0f};
};

struct WorldFace {
  std::vector<glm::dvec3> vertices;  // >= 3, planar, convex, CCW seen from the front
  std::vector<glm::dvec2> uv;        // texture coordinates in metres, one per vertex
  int object_id = 0;                 // 1-based id of the object this face belongs to
  int material = 0;                  // index into World::materials
  bool casts_shadow = true;
};

// One instance: a wall plane, the floor, a door leaf, a poster, ... Ids are 1-based and
// dense (0 means "nothing" in the id mask), unique in the world.
struct WorldObject {
  int id = 0;
  ObjectClass object_class = ObjectClass::kOther;
  std::string name;  // e.g. "wall_left", "door_2"; stable across runs
};

// Parses "floor", "ceiling", "wall", "door", "other"; throws Error naming `where` otherwise.
ObjectClass ObjectClassFromName(const std::string& name, const std::string& where);

// A structural edge whose visible parts become ground-truth lines.
struct StructuralEdge {
  glm::dvec3 a{0.0}, b{0.0};
  std::string kind;  // "wall-floor", "wall-ceiling", "wall-wall", "door-frame", "opening"
};

struct PointLight {
  glm::dvec3 position{0.0};   // metres
  glm::vec3 color{1.0f};      // linear RGB, already includes the colour temperature
  float intensity = 1.0f;     // radiance scale at distance 1 m
  // Attenuation 1 / (1 + (d / falloff_m)^2): about 1 within falloff_m, inverse-square beyond.
  float falloff_m = 2.0f;
};

struct Sunlight {
  bool enabled = false;
  glm::dvec3 direction{0.0, 0.0, -1.0};  // unit vector the light travels along (world)
  glm::vec3 color{1.0f};                  // linear RGB
  float intensity = 0.0f;
};

struct World {
  std::vector<WorldObject> objects;  // objects[i].id == i + 1
  std::vector<WorldFace> faces;
  std::vector<Material> materials;
  std::vector<StructuralEdge> edges;
  std::vector<PointLight> lights;
  Sunlight sun;
  glm::vec3 ambient{0.1f};           // linear RGB ambient radiance
  glm::vec3 background{0.0f};        // colour where no surface is hit (outside openings)
};

// A pinhole camera (see the projection convention above).
struct Camera {
  int width = 384;
  int height = 288;
  double fx = 0, fy = 0, cx = 0, cy = 0;   // pixels
  glm::dmat4 cam_from_world{1.0};          // column-major glm matrix, maps world -> camera
  double near_m = 0.05;                    // near clipping plane distance, metres
  double far_m = 100.0;                    // far clipping plane distance, metres
};

// Camera effects applied to the linear radiance after rendering, in this order (the colour
// temperature lives in the lights' colours; the camera is white-balanced for 5500 K):
// exposure -> vignetting
// -> blur -> shot + read noise -> gamma -> 8-bit quantization -> optional JPEG round trip.
struct CameraEffects {
  float exposure = 1.0f;           // linear gain on radiance
  float vignetting = 0.0f;         // relative fall-off at the image corners, [0, 1]
  float blur_sigma_px = 0.0f;      // Gaussian blur sigma, pixels (0 = none)
  float shot_noise = 0.0f;         // Poisson-like: sigma = shot_noise * sqrt(value), value in [0,1]
  float read_noise = 0.0f;         // Gaussian sigma in [0,1] units
  float gamma = 2.2f;              // display gamma (encode with 1/gamma)
  int jpeg_quality = 0;            // 0 = no JPEG round trip; else 1..100
  uint64_t noise_seed = 0;         // seeds the noise so images are reproducible
};

}  // namespace lineseg::scenegen
