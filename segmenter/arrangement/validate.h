#pragma once
// The validator of the arrangement (stage 6) with its faces (stage 7): every invariant of
// the DCEL of segmenter/arrangement/arrangement.h as code, in the spirit of CGAL's
// Arrangement_2::is_valid. Tests run it after every construction; the pipeline runs it on
// every arrangement and reports the first violation (Segmentation::validation_error).
//
// What it checks, in this order (the first violation is reported):
//  1. Links: twin(twin(h)) = h != h; origin set; prev(next(h)) = h = next(prev(h));
//     origin(next(h)) = dest(h); no zero-length edge; face(next(h)) = face(h); every
//     vertex's incident half-edge leaves it.
//  2. (check_unique_positions) No two vertices at the same position.
//  3. (check_vertex_order) Around every vertex v the half-edges leaving it, visited by
//     g -> next(twin(g)), are all of them and turn clockwise (mathematical sense) through
//     exactly one full turn with no two in the same direction: the turn-right rule of
//     LinkTurnRight holds at every vertex.
//  4. (check_planarity) Euler's formula per connected component: V - E + F = 2, with F the
//     face cycles (orbits of next) of the component, the unbounded one included; and no
//     two edges without a shared vertex meet (cross, touch or overlap). The search lists
//     the edges in a grid of 4 px cells (arrangement_steps.h, SegmentGrid): O(total edge
//     length / 4 px + pairs per cell), not O(E^2).
//  5. Faces: every face cycle closed and carrying its face id; every half-edge on exactly
//     one face cycle; exactly one unbounded face, of area -W*H; every bounded face of
//     positive area and convex within convexity_tolerance_px; bounded areas sum to W*H.
//
// A non-planar graph can pass 1 and 5: the signed areas of all cycles sum to zero however
// the edges cross, and a crossing in a knot of short edges bends a face by less than the
// convexity tolerance. That is how edges crossing without a vertex went unseen on 73 of 102
// York runs before 4 existed (and before stage 6 snap rounded its edges).

#include <string>

#include "segmenter/arrangement/arrangement.h"

namespace lineseg {

struct ValidateOptions {
  // A vertex may lie on the reflex side of the chord of its two neighbours by at most this
  // distance [px]. Snapping moves a vertex by up to ArrangementOptions::snap_distance_px
  // from each of its crossings (clusters are compact: a bounding-box diagonal of at most
  // the snap distance, arrangement.h), which bends a face by about that much. Typical:
  // twice the snap distance.
  double convexity_tolerance_px = 1.0;
  // |sum of bounded face areas - W*H| <= this * W*H. Vertices on the border are exact and
  // interior snapping moves shared vertices of both neighbours alike, so the sum is exact up
  // to floating-point rounding (~1e-16 per term, < 1e6 terms).
  double area_relative_tolerance = 1e-9;
  // Check 2: exact duplicate vertex positions. Snapping keeps vertices more than
  // snap_distance_px apart, so a duplicate is a construction error. O(V log V), ~1 ms.
  bool check_unique_positions = true;
  // Check 3: the angular order of the half-edges around each vertex. O(H).
  bool check_vertex_order = true;
  // Check 4: Euler per component and no edges meeting without a shared vertex. On by
  // default: stage 6 snap rounds its edges (snap_round.h), so the partition is planar by
  // construction and its coordinates are on a grid on which these predicates are exact.
  // Before that, edges crossed in knots of nearly concurrent lines on 73 of 102 York runs.
  bool check_planarity = true;
};

// Checks the invariants above; returns false and describes the first violation in *error.
bool Validate(const Arrangement& arrangement, std::string* error,
              const ValidateOptions& options = {});

}  // namespace lineseg
