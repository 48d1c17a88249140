#pragma once
// Stage 3: edge thinning by hit-or-miss with the Golay structuring element L, then removal
// of the 4-connected redundant ("staircase") pixels that L leaves.
//
// Paper: "Fast Vision-Based Object Segmentation for Natural Landmark Detection on Indoor
// Mobile Robot", Sec. III.A (elements (1) and (2); the equations are missing from our copy
// of the text, so the elements below are our reading of it, written out in full).
//
// Notation. The 8-neighbourhood of a pixel c is coded as one byte, bit k set when the
// neighbour in direction k is foreground. Directions run counter-clockwise as seen on the
// screen (image y grows downwards), starting East:
//
//     bit 3 (NW)  bit 2 (N)  bit 1 (NE)
//     bit 4 (W)       c      bit 0 (E)
//     bit 5 (SW)  bit 6 (S)  bit 7 (SE)
//
// so rotating a structuring element by 45° counter-clockwise is a cyclic left shift of
// its bit masks by one. In the pictures 1 = must be foreground, 0 = must be background,
// . = either; the centre is always foreground and is the pixel removed on a hit.
//
// (1) Golay L and its rotations by k * 45°, k = 0..7 (L0 and L1 shown):
//
//       L0:  0 0 0        L1:  0 0 .
//            . 1 .             0 1 1
//            1 1 1             . 1 1
//
//     One thinning pass applies L0, L1, ..., L7 in turn; each is applied to all pixels in
//     parallel (the hits are found on the image as it was before that element, then
//     removed). Passes repeat until one changes nothing. L never removes the end pixel of
//     a line (it needs three foreground neighbours) nor a pixel whose removal would split
//     a component, so lines keep their extent and the 8-connected topology is preserved.
//
// (2) The 45° rotations of L need a full corner of three pixels, so a 4-connected
//     staircase step such as
//
//            1 1 . .
//            . 1 1 .      (the pixel in the top row, second column, is redundant:
//            . . 1 1       its two neighbours W and S touch diagonally)
//
//     survives (1). The four elements D0..D3 (D0 shown, the others are its rotations by
//     90°, 180°, 270°) remove such a pixel: two 4-neighbours at a right angle are
//     foreground (they touch each other diagonally, so the centre is not needed to join
//     them) and the three pixels opposite them are background (nothing else depends on
//     the centre):
//
//       D0:  . 1 .
//            1 1 0
//            . 0 0
//
//     D0..D3 are applied in turn like L, repeated until stable; then (1) and (2) repeat
//     until neither changes anything. Afterwards no foreground pixel has two 4-adjacent
//     foreground neighbours at a right angle with the opposite three pixels empty, i.e.
//     lines are 8-connected without 4-connected redundancy.
//
// Implementation: one 256-entry lookup table per element over the neighbourhood code.
// Every foreground pixel's code is computed once and updated when a neighbour is removed,
// so a hit test is one lookup; a family first visits only the pixels one of its elements
// hits, and afterwards only the pixels whose code changed since. The cost is O(edge pixels + removals), plus one
// scan of the image to find the edge pixels.

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

namespace lineseg {

struct ThinningOptions {
  // Apply the four elements (2) after the Golay L passes. Without it the thinned edges
  // keep 4-connected staircase steps, which the chain follower (stage 4) tolerates but
  // which double-count points in the line fits. Default on, as in the paper.
  bool remove_staircase = true;

  // Upper bound on the number of (1)+(2) rounds; each round removes at least one pixel
  // or ends the loop, so this is only a guard. A Canny edge map needs 2-4 rounds.
  int max_rounds = 1000;

  bool Check(std::string* error) const;
};

// A hit-or-miss structuring element over the 8-neighbourhood code (see above).
struct NeighbourhoodElement {
  uint8_t foreground = 0;  // bits that must be set
  uint8_t background = 0;  // bits that must be clear

  bool Hits(uint8_t code) const {
    return (code & foreground) == foreground && (code & background) == 0;
  }
  // Rotation by k * 45° counter-clockwise on the screen: cyclic left shift by k.
  NeighbourhoodElement Rotated(int k) const;
};

// The eight Golay L elements L0..L7 and the four staircase elements D0..D3.
std::array<NeighbourhoodElement, 8> GolayLElements();
std::array<NeighbourhoodElement, 4> StaircaseElements();

// Neighbourhood code (bit order above) of the pixel at `p` in a CV_8U 0/non-zero buffer
// with row stride `stride` bytes; the caller guarantees the 8 neighbours exist.
inline uint8_t NeighbourhoodCode(const uint8_t* p, int stride) {
  return static_cast<uint8_t>((p[1] != 0) | (p[1 - stride] != 0) << 1 | (p[-stride] != 0) << 2 |
                              (p[-1 - stride] != 0) << 3 | (p[-1] != 0) << 4 |
                              (p[-1 + stride] != 0) << 5 | (p[stride] != 0) << 6 |
                              (p[1 + stride] != 0) << 7);
}

// Thins a binary CV_8UC1 image (non-zero = foreground). Returns CV_8UC1, 255 on the
// thinned pixels. Pixels outside the image count as background. Throws lineseg::Error
// for another type or invalid options.
cv::Mat ThinEdges(const cv::Mat& edges, const ThinningOptions& options);

}  // namespace lineseg
