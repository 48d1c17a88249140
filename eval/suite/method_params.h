#pragma once
// The methods `lineseg eval` compares are the registry's (baselines/registry/registry.h:
// paper, issa, felzenszwalb, meanshift, lines:<source>), each run by SegmentImageWithMethod
// into a lineseg.segmentation/1 result. Every method sees the paper's stage-1
// preprocessing (same grey and YUV images), so the comparison is between the methods
// proper. Pixel methods produce no lines (their line metrics are left out).
//
// This file holds what eval adds: per-method parameter overrides.

#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "baselines/registry/registry.h"
#include "segmenter/pipeline/pipeline.h"

namespace lineseg::eval {

// The registry's method names, in table order.
std::vector<std::string> EvalMethodNames();
bool IsMethodName(const std::string& name);
// Pixel methods produce no line segments (MethodEntry::HasLines).
bool MethodHasLines(const std::string& name);

// Parameter overrides, "section.key=value" as `lineseg segment --set` takes them
// (ApplyMethodOptionAssignment: the paper pipeline's sections, and "issa.<key>",
// "felzenszwalb.<key>", "meanshift.<key>", "lsd.<key>", ... for the baselines), in the
// order of the command-line grammar (cli/option_grammar.h): each method's own preset,
// then `file` (--params FILE), then `every_method` (--set section.key=value), then the
// method's own `overrides` (--set method:section.key=value).
struct MethodParams {
  nlohmann::json file;                    // a params object for every method; null: none
  std::string file_name;                  // where `file` came from (messages)
  std::vector<std::string> every_method;  // assignments for every method, in order
  std::map<std::string, std::vector<std::string>> overrides;  // method -> assignments
};

// Parses "method:section.key=value" (e.g. "paper:edges.high_threshold=400") into `params`,
// or "section.key=value" (for every method) when there is no "method:" prefix. Throws
// Error naming the argument when the method is unknown or the form is wrong; `flag` names
// the flag in messages.
void AddMethodParam(const std::string& argument, MethodParams* params,
                    const std::string& flag = "--set");

// Every option in effect for `method` after the overrides, as JSON (for results.json and
// goldens). Throws Error naming the key on an unknown or out-of-range option.
nlohmann::json MethodParamsJson(const std::string& method, const MethodParams& params);

// The segmenter's options for `method` with its overrides applied (what RunMethod runs).
// Throws Error like MethodParamsJson.
MethodOptions MethodOptionsOf(const std::string& method, const MethodParams& params);

// Runs `method` on a BGR frame. With `camera` (a rendered frame's gt.json K), the Manhattan
// frame that classes the regions uses those intrinsics, as `lineseg segment --camera` does,
// unless the method's parameters give their own (manhattan.fx, fy > 0); the parameters in
// effect (MethodParamsJson) are not changed by it. Regions never depend on the intrinsics.
// Throws Error on an unknown method or bad parameters.
Segmentation RunMethod(const std::string& method, const cv::Mat& bgr, const MethodParams& params,
                       const std::optional<CameraIntrinsics>& camera = std::nullopt);

}  // namespace lineseg::eval
