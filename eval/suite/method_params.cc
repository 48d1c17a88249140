#include "eval/suite/method_params.h"

#include "baselines/registry/registry.h"
#include "core/error.h"

#include <algorithm>

namespace lineseg::eval {
namespace {

// The options of an evaluation method, with its overrides applied.
MethodOptions OptionsOf(const std::string& method, const MethodParams& params) {
  MethodOptions options = MethodOptionsFor(method);
  if (!params.file.is_null()) ApplyMethodOptionsJson(params.file, params.file_name, &options);
  for (const std::string& a : params.every_method) ApplyMethodOptionAssignment(a, &options);
  const auto it = params.overrides.find(method);
  if (it != params.overrides.end())
    for (const std::string& a : it->second) ApplyMethodOptionAssignment(a, &options);
  std::string error;
  if (!options.Check(&error)) throw Error(method + ": " + error);
  return options;
}

}  // namespace

std::vector<std::string> EvalMethodNames() {
  std::vector<std::string> names;
  for (const MethodEntry& m : MethodRegistry()) names.push_back(m.name);
  return names;
}

bool IsMethodName(const std::string& name) { return FindMethod(name) != nullptr; }

bool MethodHasLines(const std::string& name) {
  const MethodEntry* m = FindMethod(name);
  return m && m->HasLines();
}

void AddMethodParam(const std::string& argument, MethodParams* params, const std::string& flag) {
  const size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error(flag + " '" + argument +
                "': expected [method:]section.key=value, e.g. edges.high_threshold=400 or "
                "paper:edges.high_threshold=400");
  // The method prefix ends at the last ':' before the first '.' ("lines:lsd:lsd.scale=1").
  const size_t dot = argument.find('.');
  const size_t colon = argument.rfind(':', std::min(eq, dot));
  if (colon == std::string::npos) {
    params->every_method.push_back(argument);
    return;
  }
  const std::string method = argument.substr(0, colon);
  if (!IsMethodName(method))
    throw Error(flag + " '" + argument + "': unknown method '" + method + "' (valid: " +
                MethodNameList(", ") + ")");
  params->overrides[method].push_back(argument.substr(colon + 1));
}

nlohmann::json MethodParamsJson(const std::string& method, const MethodParams& params) {
  return MethodOptionsToJson(OptionsOf(method, params));
}

MethodOptions MethodOptionsOf(const std::string& method, const MethodParams& params) {
  return OptionsOf(method, params);
}

Segmentation RunMethod(const std::string& method, const cv::Mat& bgr, const MethodParams& params,
                       const std::optional<CameraIntrinsics>& camera) {
  MethodOptions options = OptionsOf(method, params);
  ManhattanOptions& manhattan = options.paper.manhattan;
  if (camera && !(manhattan.fx > 0 && manhattan.fy > 0)) {
    manhattan.fx = camera->fx;
    manhattan.fy = camera->fy;
    manhattan.cx = camera->cx;
    manhattan.cy = camera->cy;
  }
  return SegmentImageWithMethod(bgr, options);
}

}  // namespace lineseg::eval
