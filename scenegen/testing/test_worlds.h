#pragma once
// Small hand-built worlds and cameras for the renderer's tests, its determinism helper and
// its benchmark (the scene descriptions of scenegen/scene/ are the real source of worlds).

#include <glm/glm.hpp>

#include "scenegen/world/world.h"

namespace lineseg::scenegen::testing {

// A planar quad a, b, c, d (counter-clockwise seen from its front) with texture
// coordinates in metres: u along a->b, v along a->d (lengths |b - a| and |d - a|).
WorldFace MakeQuad(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                   const glm::dvec3& d, int object_id, int material);

// A camera at `position` looking at `target`, image x to the right of the view direction
// and image y down (world z is up), with horizontal field of view `hfov_deg` and the
// principal point at the image centre ((W - 1) / 2, (H - 1) / 2).
Camera LookAtCamera(int width, int height, double hfov_deg, const glm::dvec3& position,
                    const glm::dvec3& target);

// Adds an object of class `c` and returns its id.
int AddObject(World* world, ObjectClass c, const std::string& name);

struct CorridorOptions {
  double length_m = 20.0;
  double width_m = 2.0;
  double height_m = 2.6;
  int doors_per_side = 3;
  int lamps = 4;
  float floor_gloss = 0.3f;   // tiles' specular reflectance
  bool sun = false;           // a side opening in the right wall lets the sun in
};

// A straight corridor along +x (world.h conventions): tiled glossy floor, painted walls
// and ceiling, an end wall, wooden doors slightly proud of both walls, emissive lamp panels
// on the ceiling with a point light 5 cm under each. With `sun`, the right wall has a 1.2 m
// wide window opening through which a low sun shines onto the floor.
World MakeCorridor(const CorridorOptions& options);

// A camera 1.2 m high near the start of MakeCorridor's corridor, looking down it.
Camera CorridorCamera(int width = 384, int height = 288);

}  // namespace lineseg::scenegen::testing
