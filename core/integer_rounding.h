#pragma once
// static_cast<int>(std::floor(x)) and static_cast<int>(std::ceil(x)) without the slow
// rounding that the baseline x86-64 target (no SSE4.1 roundsd) makes of std::floor and
// std::ceil: truncation rounds towards zero, which is the floor for positive x and the
// ceiling for negative x, one off otherwise for non-integers. Exactly the std results
// inside (-1e9, 1e9) (pixel coordinates); outside, the std call on x clamped to that range
// (where the plain cast would overflow).

#include <algorithm>
#include <cmath>

namespace lineseg {

inline int FloorToInt(double x) {
  if (!(x > -1e9 && x < 1e9)) return static_cast<int>(std::floor(std::clamp(x, -1e9, 1e9)));
  const int i = static_cast<int>(x);
  return i - (x < i);
}

inline int CeilToInt(double x) {
  if (!(x > -1e9 && x < 1e9)) return static_cast<int>(std::ceil(std::clamp(x, -1e9, 1e9)));
  const int i = static_cast<int>(x);
  return i + (x > i);
}

}  // namespace lineseg
