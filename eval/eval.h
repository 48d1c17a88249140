#pragma once
// The umbrella header of the lineseg::eval component, installed as <lineseg/eval/eval.h>
// (find_package(lineseg CONFIG REQUIRED COMPONENTS eval)): scoring segmentations and lines against ground truth, the method registry.
//   eval::ScoreSegmentation, EvaluateFrames   eval/suite/suite_eval.h (eval/README.md)
//   region and line metrics                   eval/metrics/{region_metrics,line_metrics}.h
//   EvaluateLineSources (York Urban style)    eval/line_eval/line_eval.h
//   EvaluateVanishingPoints                   eval/vp_eval/vp_eval.h
//   SegmentImageWithMethod, MethodOptionsFor  baselines/registry/registry.h

#include "baselines/registry/registry.h"
#include "eval/line_eval/line_eval.h"
#include "eval/metrics/line_metrics.h"
#include "eval/metrics/region_metrics.h"
#include "eval/suite/suite_eval.h"
#include "eval/vp_eval/vp_eval.h"
#include "scenegen/scenegen.h"
