#include "cli/option_grammar.h"

#include <algorithm>
#include <cstdio>

#include "baselines/registry/baseline_params.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/option_table.h"
#include "core/strings.h"
#include "segmenter/pipeline/options_io.h"

namespace lineseg::cli {

void AddMethodOptionFlags(CLI::App* app, MethodOptionFlags* flags, bool deprecated_param) {
  // Printed while parsing; CLI::Success ends the parse with exit status 0 before any
  // required flag is missed.
  app->add_flag_callback(
      "--list-params",
      [] {
        std::fputs(MethodOptionList().c_str(), stdout);
        throw CLI::Success();
      },
      "print every method option (path, type, default, range, unit, meaning) and exit");
  app->add_option("--params", flags->params_file,
                  "JSON file of method options, {\"section\": {\"option\": value}} (the "
                  "params block of a segment output works too); applied to every method");
  app->add_option("--set", flags->sets,
                  "one method option, section.option=value, or method:section.option=value "
                  "for one method only (names: lineseg segment --list-params)")
      ->expected(1)
      ->take_all();
  if (deprecated_param) {
    // The spelling before the one grammar; group "" hides it from --help.
    app->add_option("--param", flags->deprecated_param,
                    "deprecated: --set method:section.option=value")
        ->expected(1)
        ->take_all()
        ->group("");
  }
}

eval::MethodParams ToMethodParams(const MethodOptionFlags& flags,
                                  const std::vector<std::string>& methods,
                                  const std::string& verb) {
  eval::MethodParams params;
  if (!flags.params_file.empty()) {
    params.file = ReadJsonFile(flags.params_file);
    if (!params.file.is_object()) {
      throw Error("--params " + flags.params_file + ": expected an object of option sections");
    }
    params.file_name = flags.params_file;
  }
  for (const std::string& s : flags.sets) eval::AddMethodParam(s, &params, "--set");
  if (!flags.deprecated_param.empty()) {
    std::fprintf(stderr,
                 "lineseg: note: --param is deprecated; write --set %s (the same grammar in "
                 "segment, eval, bench, report and golden)\n",
                 flags.deprecated_param.front().c_str());
  }
  for (const std::string& s : flags.deprecated_param) eval::AddMethodParam(s, &params, "--param");
  for (const auto& [method, assignments] : params.overrides) {
    if (std::find(methods.begin(), methods.end(), method) == methods.end()) {
      throw Error("--set " + method + ":" + assignments.front() + ": lineseg " + verb +
                  " does not run method " + method + " (it runs " +
                  JoinStrings(methods, ", ") + ")");
    }
  }
  return params;
}

void ApplyMethodOptionFlags(const MethodOptionFlags& flags, const std::string& verb,
                            MethodOptions* options) {
  std::vector<std::string> names = {options->method};
  if (options->OutputName() != options->method) names.push_back(options->OutputName());
  const eval::MethodParams params = ToMethodParams(flags, names, verb);
  if (!params.file.is_null()) ApplyMethodOptionsJson(params.file, params.file_name, options);
  for (const std::string& a : params.every_method) ApplyMethodOptionAssignment(a, options);
  for (const auto& [method, assignments] : params.overrides)
    for (const std::string& a : assignments) ApplyMethodOptionAssignment(a, options);
}

std::string MethodOptionList() {
  std::vector<OptionSpec> specs = SegmenterOptionSpecs();
  for (const OptionSpec& s : BaselineOptionSpecs()) specs.push_back(s);
  return FormatOptionList(specs);
}

}  // namespace lineseg::cli
