# Where the IoU is lost: oracle ceilings of face-based segmentations (oracle.h, pure) and
# their replay from a method's own stages on a frame (frame_oracle.h).
lineseg_add_library(eval_oracle SOURCES oracle.cc frame_oracle.cc
  DEPS lineseg_eval_metrics lineseg_scenegen_groundtruth lineseg_segmenter_pipeline
       lineseg_core)

lineseg_add_test(eval/oracle SOURCES oracle_test.cc frame_oracle_test.cc
  DEPS lineseg_eval_oracle)
