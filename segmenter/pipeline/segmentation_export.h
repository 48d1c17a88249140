#pragma once
// Views of a segmentation for people and other tools (`lineseg segment --overlay,
// --labels, --format geojson`), all in the input image's pixels.
//
// Label image: CV_16U, width x height of the segmentation; pixel value = region id + 1
// (the region's position in "regions" of the JSON output, so JSON id 0 is label 1), 0 where
// no region covers the pixel centre. A pixel belongs to a region when its centre lies
// inside the region's polygons (core/polygon_ops.h, RasterizeMultiPolygon: holes excluded,
// a centre on an edge goes to the polygon on its right / below).
//
// GeoJSON (RFC 7946 structure, image coordinates instead of longitude/latitude):
//   { "type": "FeatureCollection",
//     "coordinate_system": "image pixels: x right, y down, origin at the top-left image
//                           corner's pixel centre (pixel (i, j) covers [i-0.5, i+0.5] x
//                           [j-0.5, j+0.5]); not geographic",
//     "image": name, "width": W, "height": H, "method": m,
//     "features": [ { "type": "Feature", "id": "<region id>.<polygon index>",
//                     "geometry": { "type": "Polygon",
//                                   "coordinates": [outer, hole, ...] },   (rings closed:
//                                              the first point repeated last; the outer ring
//                                              has a positive shoelace sum, holes negative)
//                     "properties": { "id": region id, "polygon": index within the region,
//                                     "class": "floor"|...|null, "class_confidence": c|null,
//                                     "mean_yuv": [y, u, v], "area": region area px^2,
//                                     "polygon_area": this polygon's area px^2 } } ] }
//   One Feature per polygon of every region (a region of k polygons gives k Features that
//   share "id").
//
// Overlay: the input as 8-bit BGR, each region tinted (its class's colour when it has a
// class, else a colour of its id) and outlined, the line segments drawn over it.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/region.h"
#include "segmenter/pipeline/pipeline.h"

namespace lineseg {

// Throws Error when the segmentation has more than 65535 regions or no size.
cv::Mat RegionIdImage(const Segmentation& segmentation);

nlohmann::json SegmentationToGeoJson(const Segmentation& segmentation);

// The tint of a class (BGR), the colours of the report's class legend (reports/style.py).
cv::Scalar RegionClassColor(RegionClass c);

// `image`: the input (any type ReadImage returns; converted to 8-bit BGR) at the
// segmentation's size. Throws Error on a size mismatch.
cv::Mat DrawOverlay(const cv::Mat& image, const Segmentation& segmentation);

}  // namespace lineseg
