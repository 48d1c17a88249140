#pragma once
// Stage 7 of the paper (Section IV.D, "Convex polygon generation"): the faces of the line
// arrangement, found by the paper's walk — follow a line from an intersection, turn right at
// every intersection, until back at the start. The validator of the whole structure,
// Validate, lives beside the arrangement (segmenter/arrangement/validate.h).
//
// On the DCEL of segmenter/arrangement/arrangement.h the "turn right" successor of every
// half-edge is next(h), so the walk is: for each half-edge in line order that no face has
// used yet, follow next until back at it; the cycle is one face. Every half-edge is used
// exactly once, so every face is found exactly once. Bounded faces get ids 0..F-1 in walk
// order; the one unbounded face (the outside of the image, negative area) gets id F.

#include <vector>

#include "core/geometry.h"
#include "segmenter/arrangement/arrangement.h"
#include "segmenter/arrangement/validate.h"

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

}  // namespace lineseg
