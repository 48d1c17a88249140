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
  // Stage 2 (issue 11, item 5): the chroma planes' lines join the grey image's
  // (edges.chroma_gain; segmenter/edges/edges.h). Wall/pillar, wall/ceiling and door-frame
  // boundaries of one luma and another hue get lines; York recall rises 0.808 -> 0.854.
  o.lines.edges.chroma_gain = 2.0;
  // Their Canny thresholds follow each chroma plane's noise (20 / 60 times sigma_n): without
  // it a noisy frame's stretched chroma noise became lines (default suite, shot noise 0.08:
  // floor 0.48 -> 0.63 with it; nominal frames unchanged).
  o.lines.edges.chroma_noise_low_factor = 20.0;
  o.lines.edges.chroma_noise_high_factor = 60.0;
  // Stage 9: the evidence rule.
  MergeOptions& merge = o.polygons.merge;
  merge.rule = MergeRule::kEvidence;
  // Pooled boundaries (merge.pool_boundaries): a merge is decided on the mean step of all the
  // edges two regions share, not on their weakest edge. Chosen with the chroma lines on the
  // training seeds 17 and the default suite (segmenter/MEASUREMENTS.md, "Issue 11, second
  // round"): region_scale 50000 -> 200000 and max_step 20 -> 30, since a pooled step is
  // the mean over a long boundary, not one short edge's.
  merge.pool_boundaries = true;
  merge.region_scale = 200000.0;
  merge.min_step = 6.0;
  merge.max_step = 30.0;
  merge.max_supported_step = 8.0;
  // The depth split (merge.depth_split, merge.h): no region reaches beyond 0.075 W along
  // two of the four half-axes from the depth vanishing point (a wall joined with the other
  // side wall, the floor or the ceiling). Chosen on the training seeds 17 and the default
  // suite among 0.03-0.25 (segmenter/MEASUREMENTS.md, "Issue 11, third round").
  merge.depth_split = 0.075;
  // Stage 6 (issue 13): the bounded kinetic partition, K = 6. K chosen on the training
  // seeds (--random 40 --seed 17) and the default suite: the oracle ceiling on the detected
  // lines stays within 0.014 of the full arrangement's in every class, the actual IoU rises
  // (training all 0.571 -> 0.622), and stage 6 no longer grows with the square of the
  // segments (segmenter/README.md, stage 6b).
  ArrangementOptions& arrangement = o.polygons.arrangement;
  arrangement.partition = PartitionKind::kKinetic;
  arrangement.kinetic_hits = 6;
  // No unbounded frame (issue 13): at most max(2000, 5000 per megapixel) segments, the
  // longest, enter the partition; no York photo (at most 809 at 640x480) nor rendered
  // corridor reaches it, so their outputs are those without the cap.
  arrangement.max_segments_per_megapixel = 5000.0;
  return o;
}

}  // namespace lineseg
