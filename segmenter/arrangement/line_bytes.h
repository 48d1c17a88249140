#pragma once
// The byte encoding of a line set of the arrangement fuzzer (fuzz/arrangement_fuzzer.cc),
// shared with the regression test of its findings (findings_test.cc):
//   byte 0: width = 1 + 4 (b0 mod 128); its top bit: check the kinetic partition too
//           (the full arrangement is always checked);
//   byte 1: height = 1 + 4 (b1 mod 128); its top bit selects K = 1 (else K = 2);
//   then 8 bytes a segment, at most 96: x0, y0, x1, y1 as little-endian 16-bit steps of
//   1/64 px over [-64, 960) px, so that near-parallel, concurrent and border-hugging lines
//   are all reachable.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry.h"

namespace lineseg {

struct LineBytes {
  int width = 0, height = 0;
  bool kinetic = false;  // check the kinetic partition too
  int kinetic_hits = 2;
  std::vector<LineSegment> segments;
};

// False when there are fewer than 2 bytes.
inline bool DecodeLineBytes(const uint8_t* data, size_t size, LineBytes* out) {
  if (size < 2) return false;
  out->width = 1 + data[0] % 128 * 4;
  out->height = 1 + data[1] % 128 * 4;
  out->kinetic = (data[0] & 0x80) != 0;
  out->kinetic_hits = (data[1] & 0x80) != 0 ? 1 : 2;
  data += 2;
  size -= 2;
  auto coordinate = [&](size_t i) { return (data[i] | (data[i + 1] << 8)) / 64.0 - 64.0; };
  out->segments.clear();
  for (size_t i = 0; i + 8 <= size && out->segments.size() < 96; i += 8) {
    out->segments.push_back({Vec2(coordinate(i), coordinate(i + 2)),
                             Vec2(coordinate(i + 4), coordinate(i + 6))});
  }
  return true;
}

}  // namespace lineseg
