#include "scenegen/scene/scene_facts.h"

#include <cmath>
#include <numbers>

namespace lineseg::scenegen {

std::vector<double> LampCentres(const Scene& scene) {
  const Scene::Geometry& g = scene.geometry;
  std::vector<double> centres;
  if (!g.lamps) return centres;
  // Lamps keep this gap to the start and end walls [m].
  constexpr double kWallGapM = 0.1;
  const double half = g.lamp_length_m / 2;
  for (double x = g.lamp_first_m; x + half <= g.length_m - kWallGapM; x += g.lamp_spacing_m) {
    if (x - half < kWallGapM) continue;
    centres.push_back(x);
  }
  return centres;
}

bool SunCanEnter(const Scene& scene) {
  const double az = scene.lighting.sun_azimuth_deg * std::numbers::pi / 180.0;
  // Components of the horizontal direction towards the sun along +x and +y; the elevation
  // (1..89 deg, never 90) only scales both by cos(el) > 0. cos(90 deg) evaluates to 6e-17,
  // not 0; any azimuth a scene can state off a wall's plane (0.001 deg) gives at least
  // 1.7e-5, so 1e-9 separates "parallel" from "facing".
  constexpr double kParallel = 1e-9;
  const double towards_x = std::cos(az), towards_y = std::sin(az);
  for (const WindowSpec& w : scene.geometry.windows) {
    if ((w.wall == WallSide::kLeft && towards_y > kParallel) ||
        (w.wall == WallSide::kRight && towards_y < -kParallel) ||
        (w.wall == WallSide::kEnd && towards_x > kParallel))
      return true;
  }
  return false;
}

}  // namespace lineseg::scenegen
