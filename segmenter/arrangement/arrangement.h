#pragma once
// Stage 6 of the paper (Section IV.C, "Intersection and half edge finding"): every detected
// line is extended across the image, intersected with every other line and with the four
// image borders, and the pieces between consecutive intersections become pairs of half-edges
// of a doubly connected edge list (DCEL) that partitions the image rectangle.
//
// Conventions (see core/geometry.h):
//  * Pixel coordinates, the image rectangle is [-0.5, W-0.5] x [-0.5, H-0.5].
//  * Each half-edge has its face on its LEFT in the mathematical sense of the shoelace
//    formula, so bounded faces have positive signed area (core/geometry.h) and the single
//    unbounded face (outside the image) is traversed with negative area. On screen (y down)
//    a bounded face is walked clockwise: at every vertex the walk takes the sharpest RIGHT
//    turn, which is the paper's "turn right" rule.
//  * next(h) is the half-edge leaving dest(h) immediately clockwise (mathematical sense)
//    of twin(h) in the angular order around dest(h). Following next from any half-edge
//    walks one face.
//  * Half-edges come in pairs: twin(h) = h ^ 1, and the undirected edge of h is h / 2.
//
// Robustness (all tolerances are in ArrangementOptions):
//  * Near-identical lines (the two chords across the image never further apart than
//    merge_distance_px) are merged before intersecting; a line within that distance of an
//    image border merges into the border. Their supporting segments are kept.
//  * Intersections closer than snap_distance_px are snapped into one vertex (concurrent
//    lines, tiny triangles that hold no pixel centre). A vertex within snap_distance_px of a
//    border is projected onto it (so corners and border touches stay on the rectangle).
//  * Parallel lines do not intersect; a line that only touches the rectangle (a corner)
//    has a chord shorter than merge_distance_px and is dropped.
//  * Edges are built between vertex ids; two lines producing the same vertex pair give one
//    edge (supported if either line supports it).

#include <cstdint>
#include <compare>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace lineseg {

// A typed index into one of the Arrangement's vectors; value < 0 is the invalid sentinel.
template <typename Tag>
struct TypedId {
  int32_t value = -1;
  constexpr TypedId() = default;
  constexpr explicit TypedId(int32_t v) : value(v) {}
  constexpr bool IsValid() const { return value >= 0; }
  constexpr auto operator<=>(const TypedId&) const = default;
};

using VertexId = TypedId<struct VertexIdTag>;
using HalfEdgeId = TypedId<struct HalfEdgeIdTag>;
using FaceId = TypedId<struct FaceIdTag>;
using LineId = TypedId<struct LineIdTag>;
inline constexpr VertexId kInvalidVertex{};
inline constexpr HalfEdgeId kInvalidHalfEdge{};
inline constexpr FaceId kInvalidFace{};
inline constexpr LineId kInvalidLine{};

// Which partition stage 6 builds.
enum class PartitionKind {
  // The paper's: every line extended across the whole image (O(n^2) crossings and faces).
  kFull,
  // The bounded partition of kinetic.h: every segment grows from both ends and stops at its
  // kinetic_hits-th hit of another grown segment or at the border (KIPPI).
  kKinetic,
};

inline constexpr int kMaxKineticHits = 1000000;
// K of the bounded partition that a full arrangement falls back to (full_max_segments).
inline constexpr int kFallbackKineticHits = 2;
// The least segment cap of ArrangementOptions::max_segments_per_megapixel (small images).
inline constexpr int kMinSegmentCap = 2000;

struct ArrangementOptions {
  // Two lines are the same line when both endpoints of each one's chord across the image
  // lie within this distance of the other line [px]. Parallel edges closer than about a
  // pixel are the two flanks of one image edge or one edge broken by noise; keeping both
  // would fill the arrangement with slivers that hold no pixel centre. Typical 1.0.
  double merge_distance_px = 1.0;
  // Intersections (and vertices and borders) closer than this are one vertex [px]. A face
  // narrower than half a pixel holds at most a row of pixel centres, and snapping concurrent
  // lines into one vertex is what keeps 3+ lines through one point from producing
  // numerically random micro-triangles. Must be below merge_distance_px. Typical 0.5.
  double snap_distance_px = 0.5;
  // An edge is SUPPORTED by the detected segments of its line when at least this fraction
  // of its length lies within their extent (projected on the line). 0.5: an edge is a real
  // boundary when most of it was seen, so a segment that ends a little short of an
  // intersection still supports the whole edge, and an extension that only grazes the end
  // of a segment does not. Range (0, 1].
  double min_support_fraction = 0.5;
  // Lines whose detected segment is shorter than this are ignored [px] (0 keeps all).
  double min_segment_length_px = 0.0;
  // No longer read (issue 16): both partitions are snap rounded to an integer grid
  // (snap_round.h), so edges that would cross between their vertices meet at a vertex and the
  // subdivision is planar by construction on every input; the validator checks it on every
  // run. The option was the earlier repair (split edges at such crossings; V - E + F < 2 in
  // 73 of 102 York Urban runs without it). It stays in the option table so that parameter
  // files and outputs that name it still load; its value changes nothing.
  bool split_crossings = false;
  // The partition: the paper's full arrangement (default) or the bounded kinetic one.
  PartitionKind partition = PartitionKind::kFull;
  // K of the kinetic partition: a growing end stops at its K-th hit of another segment's
  // extent (or at the border). 1 gives the fewest faces; large K tends to the full
  // arrangement. Range [1, 1e6]; typical 1-3.
  int kinetic_hits = 2;
  // The full arrangement costs O(n^2) in the number of segments n (a cluttered photograph of
  // 2000 segments: ~2 million crossings, seconds). Past this many input segments it falls
  // back to the kinetic partition with K = kFallbackKineticHits and says so
  // (ArrangementReport::fell_back). 0: never falls back. Default 1500 (York Urban at 640x480
  // has at most 809 segments a photo; a rendered corridor ~100).
  int full_max_segments = 1500;
  // No unbounded frame (issue 13): at most max(kMinSegmentCap, max_segments_per_megapixel
  // x W x H / 1e6) segments enter the partition, the longest (ties in input order); the
  // others are left out of stages 6-10 (they stay in the output's lines) and
  // ArrangementReport::segments_left_out says how many. So the partition's input, and with
  // it the crossings and faces, is bounded by a stated function of the image size whatever
  // the image (noise, textures: thousands of short segments). 0: no cap (the paper's
  // method). The lineseg preset: 5000 (York Urban at 640x480: at most 809 segments of a
  // cap of 2000; a 12 MP photograph: 60 000).
  double max_segments_per_megapixel = 0.0;

  bool Check(std::string* error) const;
};

// What BuildArrangement built (optional output).
struct ArrangementReport {
  PartitionKind partition = PartitionKind::kFull;  // the one built
  bool fell_back = false;  // full asked, kinetic built (full_max_segments exceeded)
  int kinetic_hits = 0;    // K used when kinetic
  int num_lines = 0;       // detected lines after merging (borders not counted)
  int segments_left_out = 0;  // usable segments past the cap (max_segments_per_megapixel)
  int segment_cap = 0;        // that cap (0: none)
  int64_t num_crossings = 0;
};

// One line of the arrangement: an image border or a merged group of detected segments.
struct ArrangementLine {
  Vec2 point = Vec2::Zero();      // a point on the line
  Vec2 direction = Vec2::UnitX();  // unit direction; parameter t = (x - point) . direction
  bool is_border = false;
  // Indices into the input segments merged into this line.
  std::vector<int> segments;
  // Parameter intervals [t0, t1] (t0 <= t1, sorted, disjoint) covered by those segments.
  std::vector<std::pair<double, double>> support;
};

struct ArrangementVertex {
  Vec2 position = Vec2::Zero();
  HalfEdgeId incident;  // one half-edge leaving the vertex
};

struct HalfEdge {
  VertexId origin;
  HalfEdgeId twin;
  HalfEdgeId next;
  HalfEdgeId prev;
  FaceId face;
};

// Undirected edge data, indexed by half-edge id / 2.
struct ArrangementEdge {
  LineId line;                    // the line it lies on (first one when lines coincide)
  double support_fraction = 0.0;  // fraction of its length within detected segments
  bool supported = false;         // support_fraction >= min_support_fraction
};

struct ArrangementFace {
  HalfEdgeId outer;  // one half-edge of the face's boundary cycle
  bool bounded = true;
  double area = 0.0;  // signed shoelace area of the cycle (negative for the outer face)
};

// A DCEL in vectors. Mutators keep both sides of every link consistent.
class Arrangement {
 public:
  Arrangement() = default;
  Arrangement(int width, int height) : width_(width), height_(height) {}

  int width() const { return width_; }
  int height() const { return height_; }

  VertexId AddVertex(const Vec2& position);
  // Adds the pair (a -> b, b -> a) on `line`; returns the half-edge a -> b. Its twin is the
  // returned id ^ 1. next/prev/face are unset until SetNext / SetFace.
  HalfEdgeId AddEdgePair(VertexId a, VertexId b, LineId line);
  // Links a.next = b and b.prev = a (b must leave dest(a)).
  void SetNext(HalfEdgeId a, HalfEdgeId b);
  FaceId AddFace(HalfEdgeId outer, bool bounded, double area);
  void SetFace(HalfEdgeId h, FaceId f) { half_edges_[h.value].face = f; }
  void SetSupport(HalfEdgeId h, double fraction, bool supported);
  LineId AddLine(const ArrangementLine& line);
  // Reserves room for `vertices` vertices and `edges` edges (2 x edges half-edges).
  void Reserve(int vertices, int edges);
  void ClearFaces();

  int NumVertices() const { return static_cast<int>(vertices_.size()); }
  int NumHalfEdges() const { return static_cast<int>(half_edges_.size()); }
  int NumEdges() const { return static_cast<int>(edges_.size()); }
  int NumFaces() const { return static_cast<int>(faces_.size()); }
  int NumLines() const { return static_cast<int>(lines_.size()); }

  const ArrangementVertex& vertex(VertexId v) const { return vertices_[v.value]; }
  const HalfEdge& half_edge(HalfEdgeId h) const { return half_edges_[h.value]; }
  const ArrangementEdge& edge(HalfEdgeId h) const { return edges_[h.value / 2]; }
  const ArrangementFace& face(FaceId f) const { return faces_[f.value]; }
  const ArrangementLine& line(LineId l) const { return lines_[l.value]; }

  static HalfEdgeId Twin(HalfEdgeId h) { return HalfEdgeId(h.value ^ 1); }
  VertexId Origin(HalfEdgeId h) const { return half_edges_[h.value].origin; }
  VertexId Dest(HalfEdgeId h) const { return Origin(Twin(h)); }
  HalfEdgeId Next(HalfEdgeId h) const { return half_edges_[h.value].next; }
  HalfEdgeId Prev(HalfEdgeId h) const { return half_edges_[h.value].prev; }
  FaceId Face(HalfEdgeId h) const { return half_edges_[h.value].face; }
  const Vec2& OriginPosition(HalfEdgeId h) const { return vertices_[Origin(h).value].position; }
  const Vec2& DestPosition(HalfEdgeId h) const { return vertices_[Dest(h).value].position; }

  // The id of the single unbounded face, kInvalidFace before faces are built.
  FaceId OuterFace() const { return outer_face_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<ArrangementVertex> vertices_;
  std::vector<HalfEdge> half_edges_;
  std::vector<ArrangementEdge> edges_;
  std::vector<ArrangementFace> faces_;
  std::vector<ArrangementLine> lines_;
  FaceId outer_face_;
};

// Builds the arrangement of `segments` (each extended to its full line) and the image
// borders in a width x height image: vertices, half-edge pairs with origin/twin, the
// turn-right next/prev links and edge support. Faces are left unset (stage 7,
// segmenter/polygons/polygons.h). Throws Error on invalid options or image size.
// `options.partition` = kKinetic builds the bounded partition of kinetic.h instead: the same
// structure from the lines' grown extents. `report`, when given, says which was built.
Arrangement BuildArrangement(const std::vector<LineSegment>& segments, int width, int height,
                             const ArrangementOptions& options,
                             ArrangementReport* report = nullptr);

}  // namespace lineseg
