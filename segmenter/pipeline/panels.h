#pragma once
// The paper's Fig. 6 panels from a run's intermediates, as 8-bit BGR images at the
// processed size: (I) the input, (II) Canny edges, thinned edges with the point link
// chains, (III) fitted lines, (IV) the arrangement's intersections (supported edges green,
// extensions grey), (V) all faces in random colours, (VI) the kept objects over the image.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "segmenter/pipeline/pipeline.h"

namespace lineseg {

// Named panels in display order: "input", "edges", "chains", "lines", "intersections",
// "faces", "objects". Random colours come from `seed` (same seed, same colours).
std::vector<std::pair<std::string, cv::Mat>> RenderStagePanels(const SegmentationDebug& debug,
                                                               uint64_t seed = 6);

// Faces (or regions) in random colours: labels CV_32S, -1 black.
cv::Mat RenderLabels(const cv::Mat& labels, int num_labels, uint64_t seed);

}  // namespace lineseg
