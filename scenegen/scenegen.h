#pragma once
// The umbrella header of the lineseg::scenegen component, installed as
// <lineseg/scenegen/scenegen.h> (find_package(lineseg CONFIG REQUIRED COMPONENTS scenegen)):
// procedural corridor scenes, the OSMesa renderer and their exact ground truth.
//   scenegen::Scene, LoadScene...       scenegen/scene/scene.h (fields: scenes/README.md)
//   scenegen::Renderer, RenderSceneView scenegen/render/renderer.h, scenegen/views/views.h
//   scenegen::GroundTruth, ReadGroundTruth / WriteGroundTruth (lineseg.gt/1)
//                                       scenegen/groundtruth/{groundtruth,gt_io}.h
// Image files (lineseg::ReadImage / WriteImage, core/image_io.h) and exact polygon
// operations (core/polygon_ops.h) come with it.

#include "core/image_io.h"
#include "core/polygon_ops.h"
#include "scenegen/groundtruth/groundtruth.h"
#include "scenegen/groundtruth/gt_io.h"
#include "scenegen/render/renderer.h"
#include "scenegen/scene/scene.h"
#include "scenegen/views/views.h"
