#pragma once
// Stage 7 of the paper (Section IV.D, "Convex polygon generation"): the faces of the line
// arrangement, found by the paper's walk — follow a line from an intersection, turn right at
// every intersection, until back at the start — and a validator of the whole structure.
//
// On the DCEL of segmenter/arrangement/arrangement.h the "turn right" successor of every
// half-edge is next(h), so the walk is: for each half-edge in line order that no face has
// used yet, follow next until back at it; the cycle is one face. Every half-edge is used
// exactly once, so every face is found exactly once. Bounded faces get ids 0..F-1 in walk
// order; the one unbounded face (the outside of the image, negative area) gets id F.

#include <string>
#include <vector>

#include "core/geometry.h"
#include "segmenter/arrangement/arrangement.h"

namespace lineseg {

// A bounded face of the arrangement as a convex polygon.
struct ConvexPolygon {
  FaceId face;
  Ring ring;          // vertices in walk order, positive signed area (core/geometry.h)
  double area = 0.0;  // shoelace area [px^2]
};

// Assigns faces to every half-edge of `arrangement` (replacing any faces it had) and returns
// the bounded faces, polygons[f.value] for FaceId f.
std::vector<ConvexPolygon> BuildFaces(Arrangement* arrangement);

struct ValidateOptions {
  // A vertex may lie on the reflex side of the chord of its two neighbours by at most this
  // distance [px]. Snapping moves a vertex by up to ArrangementOptions::snap_distance_px
  // from each of its crossings, and single-linkage clusters (a chain of crossings each
  // within the snap distance of the next) can move it a little further, which bends a face
  // by about that much. Typical: twice the snap distance.
  double convexity_tolerance_px = 1.0;
  // |sum of bounded face areas - W*H| <= this * W*H. Vertices on the border are exact and
  // interior snapping moves shared vertices of both neighbours alike, so the sum is exact up
  // to floating-point rounding (~1e-16 per term, < 1e6 terms).
  double area_relative_tolerance = 1e-9;
};

// Checks the DCEL invariants: twin(twin(h)) = h; prev(next(h)) = h = next(prev(h));
// origin(next(h)) = dest(h); no zero-length edge; every vertex's incident half-edge leaves
// it; every face cycle is closed and carries its face id; every half-edge lies on exactly
// one face cycle; exactly one unbounded face, of area -W*H; every bounded face has positive
// area and is convex; bounded face areas sum to W*H. Returns false and describes the first
// violation in *error.
bool Validate(const Arrangement& arrangement, std::string* error,
              const ValidateOptions& options = {});

}  // namespace lineseg
