#pragma once
// Facts about a scene that other layers ask (eval's sweeps and results rows), answered here
// from the typed Scene by the same rules the world builder follows, so no caller repeats a
// rule of scenegen's on raw JSON.

#include <vector>

#include "scenegen/scene/scene.h"

namespace lineseg::scenegen {

// The x of every ceiling lamp's centre [m], in order. A lamp of length l sits at
// x = first_m + k spacing_m, k = 0, 1, ..., and is built only when it keeps 0.1 m from both
// end walls: x - l/2 >= 0.1 and x + l/2 <= length_m - 0.1. Empty when lamps are off.
std::vector<double> LampCentres(const Scene& scene);

// Whether sunlight can enter the corridor, i.e. switching or scaling the sun can change the
// image: the sun is above the horizon outside a window whose wall faces it. With the
// direction towards the sun d = (cos el cos az, cos el sin az, sin el) (scenes/README.md),
// a window in the left wall (outward normal +y) lets it in when sin(az) > 0, one in the
// right wall (-y) when sin(az) < 0, one in the end wall (+x) when cos(az) > 0. A sun
// parallel to the wall's plane does not enter. An open end towards the sun does not count
// (it lights a sliver at the far end). Whether the sun is on does not matter (the sweeps
// switch it). Necessary, not sufficient: the sunlit patch can lie outside the view.
bool SunCanEnter(const Scene& scene);

}  // namespace lineseg::scenegen
