#pragma once
// The options of the baselines as JSON, for the "params" block of lineseg.segmentation/1
// and for `--params FILE.json`. Field names are the C++ member names; units are in the
// option headers (baselines/issa/issa_lines.h, baselines/pixel_segmenters/{felzenszwalb,meanshift}.h).
//
// UpdateFromJson overrides only the keys present in `j`, and throws Error naming
// `where.key` for an unknown key or a value of the wrong type. Range checks are the
// options' Check(), which the caller runs afterwards (so the message names the range).
// IssaLineOptions::edges is not in the "issa" section: the ISSA method uses the paper's
// stage-2 options (the "edges" section, segmenter/pipeline/options_io.h).

#include <string>

#include "baselines/issa/issa_lines.h"
#include "baselines/line_sources/line_sources.h"
#include "baselines/pixel_segmenters/felzenszwalb.h"
#include "baselines/pixel_segmenters/meanshift.h"
#include "core/json_io.h"
#include "core/option_table.h"

namespace lineseg {

Json ToJson(const IssaLineOptions& options);
Json ToJson(const FelzenszwalbOptions& options);
Json ToJson(const MeanShiftOptions& options);

// IssaLineOptions::bands is an array of [min_deg, max_deg] pairs.
void UpdateFromJson(const Json& j, const std::string& where, IssaLineOptions* options);
void UpdateFromJson(const Json& j, const std::string& where, FelzenszwalbOptions* options);
void UpdateFromJson(const Json& j, const std::string& where, MeanShiftOptions* options);
// One section of the OpenCV line sources (`section` is "lsd", "edlines", "fld" or
// "houghp"; keys and types as ToJson(LineSourceOptions) of baselines/line_sources writes).
void UpdateFromJson(const Json& j, const std::string& where, const std::string& section,
                    LineSourceOptions* options);

// The table of every baseline option (core/option_table.h): paths "issa.*",
// "felzenszwalb.*", "meanshift.*", "lsd.*", "edlines.*", "fld.*", "houghp.*", defaults of
// the options structs, the ranges of their Check(). Values read by UpdateFromJson are
// checked against it (the common message), then by Check() (cross-field rules).
std::vector<OptionSpec> BaselineOptionSpecs();

}  // namespace lineseg
