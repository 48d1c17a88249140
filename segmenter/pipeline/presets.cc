#include "segmenter/pipeline/presets.h"

namespace lineseg {

PaperSegmenterOptions ImprovedSegmenterOptions() {
  PaperSegmenterOptions o;
  // Stage 1: the colour image of frames whose median luma is outside [90, 160] is scaled
  // into it; the grey image of the lines stays the paper's (the same lines, so the York
  // recall is unchanged: with the gain on the lines too it fell 0.8086 -> 0.8063).
  PreprocessOptions& pre = o.lines.preprocess;
  pre.exposure_min_median = 90.0;
  pre.exposure_max_median = 160.0;
  pre.exposure_for_lines = false;
  // Stage 9: the evidence rule.
  MergeOptions& merge = o.polygons.merge;
  merge.rule = MergeRule::kEvidence;
  merge.region_scale = 50000.0;
  merge.min_step = 6.0;
  merge.max_step = 20.0;
  merge.max_supported_step = 8.0;
  return o;
}

}  // namespace lineseg
