#pragma once
// Named option sets of the pipeline.
//
// ImprovedSegmenterOptions: the paper's ten stages with the options of issue 11 switched on
// (every one off in PaperSegmenterOptions{}, which stays the paper's method):
//   stage 1  exposure normalisation of the colour image: frames whose median luma is
//            outside [90, 160] are scaled into it (preprocess.exposure_*;
//            segmenter/preprocess/preprocess.h); the grey image of the lines is the
//            paper's;
//   stage 2  chroma lines: stages 2-4 also on the U and V planes (stretched 2x), their
//            pieces joined with the grey image's before stage 5's collinear merge
//            (edges.chroma_gain = 2; segmenter/edges/edges.h): boundaries of one luma and
//            another hue get lines, and the York recall rises (0.808 -> 0.854);
//   stage 9  the evidence rule: edge steps, texture lines crossed, FH-style region
//            tolerance over pooled region boundaries (the mean step of all edges two
//            regions share), failed and small faces given to a neighbour instead of
//            dropped (merge.rule = evidence, merge.pool_boundaries; segmenter/merge/merge.h);
//   stage 6  the bounded kinetic partition with K = 6 (arrangement.partition = kinetic;
//            segmenter/arrangement/kinetic.h) instead of every line across the image.
// Options of issue 11 left out by measurement: the Canny noise floor (edges.noise_*; it
// lowers the York recall), the noise-adaptive homogeneity scale (no effect once failed
// faces take part in the merge) and the merge's noise subtraction (merge.noise_factor).
// The values and the measurements that chose them: segmenter/README.md, "Issue 11", and
// segmenter/MEASUREMENTS.md.

#include "segmenter/pipeline/pipeline.h"

namespace lineseg {

PaperSegmenterOptions ImprovedSegmenterOptions();

}  // namespace lineseg
