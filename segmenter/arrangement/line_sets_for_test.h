#pragma once
// Random and degenerate line sets for the planarity property tests (test-only header):
// planarity_property_test.cc and cgal_oracle_test.cc. Each set is a pure function of
// (kind, index), so a failure names its set and reproduces on its own.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace lineseg::test_sets {

enum class Kind {
  kRandom,         // 1-60 segments, ends anywhere in the image expanded by 20%
  kBundle,         // 3-40 lines through one point (pixel centre, corner, border or anywhere),
                   // directions jittered, the point jittered by up to 0.3 px a line
  kNearParallel,   // pairs 1e-7..1e-2 rad apart, 0..2 px apart, plus a few random lines
  kBorders,        // lines along the borders, within +-0.6 px, tilted by up to 1e-3
  kPixelCentres,   // lines through pixel centres: axis-aligned, diagonal, slopes 1/2, 2
  kShort,          // 5-80 segments of length 1e-6..2 px
  kThousands,      // 1000-3000 random segments (the full arrangement falls back past 1500)
  kNumKinds
};

inline const char* KindName(Kind k) {
  static const char* kNames[] = {"random", "bundle", "near_parallel", "borders",
                                 "pixel_centres", "short", "thousands"};
  return kNames[static_cast<int>(k)];
}

struct LineSet {
  std::string name;  // kind and index
  int width = 0, height = 0;
  std::vector<LineSegment> segments;
};

// The named seed of every set (issue 16).
inline constexpr uint64_t kSeed = 16;

// Set `index` of `kind`: its random numbers are seeded by (kSeed, kind, index).
inline LineSet MakeSet(Kind kind, int index) {
  std::mt19937_64 rng((kSeed << 48) ^ (static_cast<uint64_t>(kind) << 32) ^
                      static_cast<uint64_t>(index));
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto integer = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  static const int kSizes[][2] = {{1, 1}, {2, 3}, {7, 5}, {64, 48}, {100, 80}, {197, 157}, {640, 480}};
  LineSet set;
  set.name = std::string(KindName(kind)) + " #" + std::to_string(index);
  const int s = kind == Kind::kThousands ? 6 : integer(0, 6);
  set.width = kSizes[s][0];
  set.height = kSizes[s][1];
  const double w = set.width, h = set.height;
  auto random_point = [&](double margin) {
    return Vec2(uniform(-0.5 - margin * w, w - 0.5 + margin * w),
                uniform(-0.5 - margin * h, h - 0.5 + margin * h));
  };
  auto through = [&](const Vec2& p, double angle, double half_length) {
    const Vec2 d(std::cos(angle), std::sin(angle));
    set.segments.push_back({p - half_length * d, p + half_length * d});
  };
  const double diag = std::hypot(w, h) + 2.0;
  switch (kind) {
    case Kind::kRandom:
    case Kind::kThousands: {
      const int n = kind == Kind::kRandom ? integer(1, 60) : integer(1000, 3000);
      for (int i = 0; i < n; ++i) set.segments.push_back({random_point(0.2), random_point(0.2)});
      break;
    }
    case Kind::kBundle: {
      const int where = integer(0, 3);
      Vec2 c = where == 0   ? Vec2(integer(0, set.width - 1), integer(0, set.height - 1))
               : where == 1 ? Vec2(integer(0, 1) ? -0.5 : w - 0.5, integer(0, 1) ? -0.5 : h - 0.5)
               : where == 2 ? Vec2(uniform(-0.5, w - 0.5), -0.5)
                            : random_point(0.0);
      const int n = integer(3, 40);
      const double jitter = integer(0, 1) ? 0.0 : uniform(0.0, 0.3);
      for (int i = 0; i < n; ++i) {
        const Vec2 p = c + Vec2(uniform(-jitter, jitter), uniform(-jitter, jitter));
        through(p, uniform(0, M_PI), uniform(0.5, 1.0) * diag);
      }
      break;
    }
    case Kind::kNearParallel: {
      const int pairs = integer(1, 12);
      for (int i = 0; i < pairs; ++i) {
        const Vec2 p = random_point(0.0);
        const double angle = uniform(0, M_PI);
        through(p, angle, diag);
        const Vec2 normal(-std::sin(angle), std::cos(angle));
        through(p + uniform(0.0, 2.0) * normal, angle + std::pow(10.0, uniform(-7, -2)), diag);
      }
      for (int i = integer(0, 4); i > 0; --i) set.segments.push_back({random_point(0.1), random_point(0.1)});
      break;
    }
    case Kind::kBorders: {
      const int n = integer(1, 12);
      for (int i = 0; i < n; ++i) {
        const double off = uniform(-0.6, 0.6), tilt = uniform(-1e-3, 1e-3);
        switch (integer(0, 3)) {
          case 0: through(Vec2(uniform(-0.5, w - 0.5), -0.5 + off), tilt, diag); break;
          case 1: through(Vec2(uniform(-0.5, w - 0.5), h - 0.5 + off), tilt, diag); break;
          case 2: through(Vec2(-0.5 + off, uniform(-0.5, h - 0.5)), M_PI / 2 + tilt, diag); break;
          default: through(Vec2(w - 0.5 + off, uniform(-0.5, h - 0.5)), M_PI / 2 + tilt, diag);
        }
      }
      for (int i = integer(0, 6); i > 0; --i) set.segments.push_back({random_point(0.1), random_point(0.1)});
      break;
    }
    case Kind::kPixelCentres: {
      const int n = integer(1, 40);
      static const double kSlopes[] = {0.0, M_PI / 2, M_PI / 4, 3 * M_PI / 4, std::atan(0.5),
                                       std::atan(2.0)};
      for (int i = 0; i < n; ++i) {
        const Vec2 p(integer(0, set.width - 1), integer(0, set.height - 1));
        through(p, kSlopes[integer(0, 5)], integer(0, 3) == 0 ? uniform(0.5, 5.0) : diag);
      }
      break;
    }
    case Kind::kShort: {
      const int n = integer(5, 80);
      for (int i = 0; i < n; ++i) {
        const Vec2 p = random_point(0.05);
        through(p, uniform(0, M_PI), 0.5 * std::pow(10.0, uniform(-6, std::log10(2.0))));
      }
      break;
    }
    case Kind::kNumKinds: break;
  }
  return set;
}

// The number of sets a property test runs: `fallback`, or the environment variable `name`
// (the measured one-off runs of segmenter/arrangement/README: 100000).
inline int SetCount(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? std::max(1, std::atoi(value)) : fallback;
}

// The kind of the i-th set of a run: every kind in turn, the thousands (seconds each) only
// every 1000th.
inline Kind KindOf(int i) {
  if (i % 1000 == 999) return Kind::kThousands;
  return static_cast<Kind>(i % (static_cast<int>(Kind::kNumKinds) - 1));
}

}  // namespace lineseg::test_sets
