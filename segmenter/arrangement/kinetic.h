#pragma once
// The bounded partition of stage 6 (ArrangementOptions::partition = kKinetic): a kinetic
// partition in the manner of KIPPI (J.-P. Bauchet and F. Lafarge, "KIPPI: KInetic Polygonal
// Partitioning of Images", CVPR 2018), beside the paper's full arrangement in which every
// line crosses the whole image.
//
// Definition. Every detected line l (after the near-identical ones are merged, CollectLines)
// starts as its detected extent [s0, s1] = the hull of its support intervals, clipped to its
// chord [t_min, t_max] across the image. At time 0 both ends start to grow along the line at
// speed 1 px per unit time: the end rays are lo(t) = s0 - t and hi(t) = s1 + t. A ray r of
// line l HITS line m at time t when its tip reaches the crossing P of l and m while P lies in
// m's extent at time t (m's detected extent, or the part m's rays had grown over by t; a
// crossing reached by both tips at the same time is a hit of one of them, the one of the
// higher line id). Each ray stops at its K-th hit (K = kinetic_hits) or at the image border,
// whichever comes first (then it ends on the rectangle expanded by the snap distance, as the
// full arrangement's lines do); a crossing of two detected extents (time 0) is no hit. The result is
// the final extent [lo_l, hi_l] of every line; the borders keep their whole chords.
//
// The partition is then the arrangement of the final extents: their crossings (inside both
// extents) become vertices and the pieces between consecutive vertices of an extent become
// edges, with the snapping, merging and support rules of the full arrangement
// (arrangement.h). Every extent ends at a crossing with another extent (where it stopped) or
// on the border, so no edge has a free end: a stopped end is a T-junction on the other
// line's edge (a straight angle on that side), a crossing has four angles below 180 degrees,
// and every face is convex. K = infinity (every ray to the border) is the full arrangement.
//
// Cost. The crossings are found where the extents meet: a grid of kCellPx cells lists the
// lines whose current extent touches each cell (a line enters a cell when its tip does), and
// a line entering a cell is tested against the lines listed there; each pair of lines once.
// The events (cell entries, hits, border reaches) run in time order from a binary heap, so
// the whole costs O((n + C + P) log n) for n lines, C cells entered by the tips and P pairs
// meeting in a cell -- both proportional to the grown length, not to n^2 as long as K is
// small.

#include <cstdint>
#include <utility>
#include <vector>

#include "segmenter/arrangement/arrangement_steps.h"

namespace lineseg::arrangement_steps {

struct KineticPartition {
  // The final extent of every line; borders and lines that grew to the border on both sides
  // span their chord.
  LineExtents extents;
  // The pairs (a, b), a < b, of non-border lines whose crossing may lie in both extents:
  // every pair that met in a grid cell, ascending. (Crossings with the borders are not
  // listed: every line is tested against the four borders.)
  std::vector<std::pair<int, int>> pairs;
  int64_t hits = 0;          // hit events that counted
  int64_t cell_entries = 0;  // cells entered by growing tips
};

// Grid cell side of the growth [px]: small enough that a cell holds few lines on a
// cluttered photograph (450 lines at 640x480), large enough that a tip does not spend its
// time entering cells. 16 px: measured against 8 and 32 px on York Urban at 640x480.
inline constexpr double kKineticCellPx = 16.0;

// Grows the lines (lines 0..3 are the borders, CollectLines) as defined above with K =
// `hits` >= 1 hits per ray. An end that reaches the border stops where its line leaves the
// rectangle expanded by `snap` (the extent of FindCrossings), so that K = infinity gives
// exactly the crossings of the full arrangement.
KineticPartition GrowKinetic(const std::vector<LineCandidate>& lines, const ImageRect& rect,
                             int hits, double snap);

// The crossings of the partition, in the order of FindCrossings (pairs (a, b) ascending):
// every border pair, every line with every border, and the listed pairs, each kept when it
// lies in the rectangle expanded by `snap` and (for non-border lines) within the line's
// final extent (to 1e-6 px).
std::vector<Crossing> FindCrossingsWithinExtents(const std::vector<LineCandidate>& lines,
                                                 const KineticPartition& partition,
                                                 const ImageRect& rect, double snap);

}  // namespace lineseg::arrangement_steps
