#include "eval/suite/methods.h"

#include "core/error.h"
#include "segmenter/baselines/methods.h"
#include "segmenter/linesources/line_sources.h"

namespace lineseg::eval {
namespace {

const std::string kLinesPrefix = "lines:";

// The segmenter's MethodOptions for an evaluation method name, with its overrides applied.
MethodOptions OptionsOf(const std::string& method, const MethodParams& params) {
  if (!IsMethodName(method)) throw Error("unknown method '" + method + "'");
  MethodOptions options;
  if (method.rfind(kLinesPrefix, 0) == 0) {
    options.method = "paper";
    options.lines = method.substr(kLinesPrefix.size());
  } else {
    options.method = method;
    options.lines = method == "issa" ? "issa" : "paper";
  }
  const auto it = params.overrides.find(method);
  if (it != params.overrides.end())
    for (const std::string& a : it->second) ApplyMethodOptionAssignment(a, &options);
  std::string error;
  if (!options.Check(&error)) throw Error(method + ": " + error);
  return options;
}

}  // namespace

std::vector<std::string> EvalMethodNames() {
  std::vector<std::string> names = {"paper", "issa", "felzenszwalb", "meanshift"};
  for (const std::string& s : LineSourceNames()) names.push_back(kLinesPrefix + s);
  return names;
}

bool IsMethodName(const std::string& name) {
  for (const std::string& n : EvalMethodNames())
    if (n == name) return true;
  return false;
}

bool MethodHasLines(const std::string& name) {
  return name != "felzenszwalb" && name != "meanshift";
}

void AddMethodParam(const std::string& argument, MethodParams* params) {
  const size_t eq = argument.find('=');
  const size_t colon = eq == std::string::npos ? std::string::npos : argument.rfind(':', eq);
  if (colon == std::string::npos)
    throw Error("--param '" + argument +
                "': expected method:section.key=value, e.g. paper:edges.high_threshold=400");
  const std::string method = argument.substr(0, colon);
  if (!IsMethodName(method))
    throw Error("--param '" + argument + "': unknown method '" + method + "'");
  params->overrides[method].push_back(argument.substr(colon + 1));
}

nlohmann::json MethodParamsJson(const std::string& method, const MethodParams& params) {
  return MethodOptionsToJson(OptionsOf(method, params));
}

MethodOptions MethodOptionsOf(const std::string& method, const MethodParams& params) {
  return OptionsOf(method, params);
}

Segmentation RunMethod(const std::string& method, const cv::Mat& bgr, const MethodParams& params) {
  return SegmentImageWithMethod(bgr, OptionsOf(method, params));
}

}  // namespace lineseg::eval
