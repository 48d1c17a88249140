#pragma once
// PaperSegmenterOptions <-> JSON, for `lineseg segment --params FILE.json`, `--set` and the
// "params" block of lineseg.segmentation/1. One object per stage, one key per option field,
// named as in the C++ structs:
//   { "preprocess": {...}, "edges": {...}, "thinning": {...}, "chains": {...},
//     "fit": {...}, "arrangement": {...}, "homogeneity": {...}, "merge": {...},
//     "objects": {...}, "pipeline": {"validate": true, "max_megapixels": 16} }
// Enums are strings: edges.mode "absolute" | "median_relative", fit.method
// "total_least_squares" | "two_form".

#include <nlohmann/json.hpp>
#include <string>

#include "core/option_table.h"
#include "segmenter/pipeline/pipeline.h"

namespace lineseg {

// The table of every option: path "section.key", type, default (PaperSegmenterOptions{}'s),
// range, unit and meaning (core/option_table.h). A value read from JSON or --set is checked
// against it (the common message), then the whole struct by its Check() (cross-field rules).
// `lineseg segment --list-params` prints it.
std::vector<OptionSpec> SegmenterOptionSpecs();
// The same table bound to the fields of `options` (which must outlive it).
std::vector<BoundOption> BindSegmenterOptions(PaperSegmenterOptions* options);

// Every option in effect.
nlohmann::json OptionsToJson(const PaperSegmenterOptions& options);

// Sets the options named in `j` (a subset of OptionsToJson's shape); the others keep their
// values. Throws Error naming `where` and the key for an unknown section or key, a value of
// the wrong type, and (after all keys are applied) the first option out of its range.
void ApplyOptionsJson(const nlohmann::json& j, const std::string& where,
                      PaperSegmenterOptions* options);

// Applies one "section.key=value" assignment; the value is parsed as JSON (numbers, true,
// false) or else taken as a string. Throws Error like ApplyOptionsJson.
void ApplyOptionAssignment(const std::string& assignment, PaperSegmenterOptions* options);

}  // namespace lineseg
