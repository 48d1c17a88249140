#pragma once
// Every line source of lineseg behind one pure function that dispatches on a source name:
// the paper's detector, the ISSA-style Hough baseline, and the detectors a user would pick
// instead (issue 4):
//
//   "paper"   stages 1-5 of the paper (segmenter/lines/paper_lines.h), including its
//             stage-1 smoothing: DetectPaperLinesInImage.
//   "issa"    the ISSA-style orientation-selective Hough (baselines/issa/issa_lines.h).
//   "lsd"     R. Grompone von Gioi, J. Jakubowicz, J.-M. Morel, G. Randall, "LSD: a Fast
//             Line Segment Detector with a False Detection Control", PAMI 32(4), 2010
//             (OpenCV imgproc, cv::createLineSegmentDetector).
//   "edlines" C. Akinlar, C. Topal, "EDLines: A real-time line segment detector with a
//             false detection control", Pattern Recognition Letters 32(13), 2011
//             (OpenCV ximgproc, cv::ximgproc::EdgeDrawing: detectEdges + detectLines).
//   "fld"     J. H. Lee et al., "Outdoor place recognition in urban environments using
//             straight lines", ICRA 2014 (OpenCV ximgproc, createFastLineDetector).
//   "houghp"  cv::Canny then the progressive probabilistic Hough transform, J. Matas,
//             C. Galambos, J. Kittler, CVIU 78(1), 2000 (cv::HoughLinesP).
//
// Every default below is OpenCV 4.6's own default, so "lsd" with default options is what
// a user gets from OpenCV; houghp has no OpenCV default and its values are ours (below).
//
// Coordinates follow core/geometry.h: pixel centres at integers. Measured on drawn step
// edges (line_sources_test.cc): EDLines, FLD and Canny-based HoughP return pixel indices,
// i.e. already pixel-centre coordinates (on an exact step they pick one of the two pixels
// beside the edge, ±0.5 px, which no constant shift can remove). OpenCV's LSD is exact at
// scale 1, but for scale s != 1 it resizes the image with cv::resize (whose pixel (i, j)
// has its centre at ((i + 0.5)/s - 0.5, ...) in the input) and then divides coordinates by
// s, which shifts every coordinate by -(0.5/s - 0.5) (-0.125 px at the default s = 0.8);
// DetectLinesLsd adds that back.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "baselines/issa/issa_lines.h"
#include "core/geometry.h"
#include "core/json_io.h"
#include "segmenter/lines/paper_lines.h"

namespace lineseg {

struct LsdSourceOptions {
  // Refinement: 0 none, 1 standard (split at the angle tolerance: OpenCV's LSD_REFINE_STD),
  // 2 advanced (also refine width and NFA).
  int refine = 1;
  // Image scale at which LSD runs (after Gaussian blur of sigma = sigma_scale / scale);
  // 0.8 removes the staircase effect of JPEG blocks and aliasing. In (0, 1].
  double scale = 0.8;
  // Gaussian sigma relative to 1/scale. > 0.
  double sigma_scale = 0.6;
  // Bound to the gradient quantisation error (grey levels). > 0.
  double quant = 2.0;
  // Angle tolerance for growing line-support regions, degrees. In (0, 180).
  double angle_tolerance_deg = 22.5;
  // Detection threshold -log10(NFA) > log_eps; 0 means at most one false detection per
  // image on average. Only used with refine = 2.
  double log_eps = 0.0;
  // Minimal fraction of aligned points in the rectangle. In (0, 1].
  double density_threshold = 0.7;
  // Number of bins in the pseudo-ordering of gradient magnitudes. >= 1.
  int n_bins = 1024;

  bool Check(std::string* error) const;
};

struct EdLinesSourceOptions {
  // Gradient operator of Edge Drawing: 0 Prewitt, 1 Sobel, 2 Scharr, 3 LSD's 2x2.
  int gradient_operator = 0;
  // Pixels with gradient magnitude below this (grey levels) are not edge candidates. >= 0.
  int gradient_threshold = 20;
  // Anchors must exceed their neighbours' gradient by this (grey levels). >= 0.
  int anchor_threshold = 0;
  // Every scan_interval-th row and column is scanned for anchors. >= 1.
  int scan_interval = 1;
  // Edge segments shorter than this (pixels) are dropped. >= 2.
  int min_path_length = 10;
  // Sigma of the internal Gaussian blur, px. > 0.
  double sigma = 1.0;
  // Validate lines by the a-contrario number of false alarms (EDLines' detection control).
  bool nfa_validation = true;
  // Minimal line length in pixels; -1 lets EDLines derive it from the image size (its
  // default: the shortest length that can be meaningful for the NFA).
  int min_line_length = -1;
  // Root-mean-square error (px) a fitted line may have. > 0.
  double line_fit_error_threshold = 1.0;

  bool Check(std::string* error) const;
};

struct FldSourceOptions {
  // Segments shorter than this are discarded, px. >= 0.
  int length_threshold = 10;
  // Edge points farther than this from a hypothesis line are outliers, px. > 0.
  double distance_threshold = 1.41421356;
  // Hysteresis thresholds of the internal Canny (grey levels); aperture 3, 5 or 7, or 0 to
  // take the input as an edge image.
  double canny_low = 50.0;
  double canny_high = 50.0;
  int canny_aperture = 3;
  // Merge collinear segments incrementally.
  bool merge = false;

  bool Check(std::string* error) const;
};

struct HoughPSourceOptions {
  // Canny hysteresis thresholds (grey levels) and Sobel aperture: the usual 50/150 with a
  // 3x3 aperture (the ratio 1:3 is Canny's recommendation).
  double canny_low = 50.0;
  double canny_high = 150.0;
  int canny_aperture = 3;
  // Accumulator resolution: distance (px) and angle (degrees).
  double rho_px = 1.0;
  double theta_deg = 1.0;
  // Minimal number of edge pixels voting for a line (at 1 px / 1 deg resolution). >= 1.
  int votes = 50;
  // Segments shorter than this are discarded, px. >= 0.
  double min_length_px = 20.0;
  // Collinear edge runs separated by at most this gap (px) are joined into one segment;
  // 5 px bridges Canny's breaks at junctions without bridging separate objects. >= 0.
  double max_gap_px = 5.0;
  // OpenCV has no default for these three. (votes, min length, gap) = (50, 20, 5) are the
  // values that reproduce the "Canny(50,150) + HoughLinesP" row of the York Urban
  // reference table (../shared/data/yorkurban-train/README.md, recall 0.55, precision
  // 0.21), which does not state its parameters: over votes {20, 30, 50, 80} x min length
  // {10, 20, 30, 50} x gap {5, 10, 20} this is the closest (recall 0.544, precision 0.208;
  // next: votes 30, 0.540 / 0.205; a 30 px min length gives 0.461 / 0.250).

  bool Check(std::string* error) const;
};

struct LineSourceOptions {
  // One of LineSourceNames().
  std::string source = "lsd";
  LsdSourceOptions lsd;
  EdLinesSourceOptions edlines;
  FldSourceOptions fld;
  HoughPSourceOptions houghp;
  PaperLineOptions paper;  // documented in segmenter/lines/paper_lines.h and its stages
  IssaLineOptions issa;    // documented in baselines/issa/issa_lines.h

  // Checks the source name and that source's options.
  bool Check(std::string* error) const;
};

// The valid source names, sorted.
const std::vector<std::string>& LineSourceNames();

// Line segments of an 8-bit single-channel image, in pixel-centre coordinates. Throws
// Error on an empty or non-CV_8UC1 image, an unknown source (listing the valid names) or
// options that fail Check().
std::vector<LineSegment> DetectLines(const cv::Mat& grey, const LineSourceOptions& options);

// The options of the OpenCV sources in effect, as {"source": ..., "lsd": {...},
// "edlines": {...}, "fld": {...}, "houghp": {...}} with the field names of the structs
// above. (The paper's and ISSA's options have their own JSON in segmenter/pipeline and
// baselines/registry.)
Json ToJson(const LineSourceOptions& options);

// The individual detectors (same contract).
std::vector<LineSegment> DetectLinesLsd(const cv::Mat& grey, const LsdSourceOptions& options);
std::vector<LineSegment> DetectLinesEdLines(const cv::Mat& grey,
                                            const EdLinesSourceOptions& options);
std::vector<LineSegment> DetectLinesFld(const cv::Mat& grey, const FldSourceOptions& options);
std::vector<LineSegment> DetectLinesHoughP(const cv::Mat& grey,
                                           const HoughPSourceOptions& options);

}  // namespace lineseg
