#pragma once
// The one option grammar of the verbs that run methods: `lineseg segment`, `eval`, `bench`,
// `report` and `golden`. The same two flags mean the same thing in each:
//   --params FILE                     a JSON object {"section": {"option": value}} (the
//                                     "params" block of a segment output works too)
//   --set section.option=value        one option, for every method of the run
//   --set method:section.option=value one option for one method only (verbs that compare
//                                     several; in segment and bench the method must be run)
// Applied in this order: each method's own preset, FILE, the unprefixed --set in order,
// the method's prefixed --set in order. Option names, types, units, defaults and ranges:
// `lineseg segment --list-params` (the tables that check them). Scene fields are not
// options of a method: eval and report take them as --scene-set key=value.
// The old `--param method:section.option=value` of eval and golden still works, with a
// deprecation note on stderr.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "baselines/registry/registry.h"
#include "eval/suite/method_params.h"

namespace lineseg::cli {

struct MethodOptionFlags {
  std::string params_file;
  std::vector<std::string> sets;              // --set, in command-line order
  std::vector<std::string> deprecated_param;  // --param (eval, golden), same as --set
};

// Adds --params and --set (and, with `deprecated_param`, the hidden --param) to `app`.
void AddMethodOptionFlags(CLI::App* app, MethodOptionFlags* flags,
                          bool deprecated_param = false);

// The flags as eval's per-method parameters (file read and checked for JSON here; option
// names are checked when a method's options are made, eval::MethodOptionsOf). A prefix
// naming none of `methods` (the methods the verb runs) is refused. Prints the deprecation
// note when --param was used. Throws Error naming the flag and value.
eval::MethodParams ToMethodParams(const MethodOptionFlags& flags,
                                  const std::vector<std::string>& methods,
                                  const std::string& verb);

// Applies the flags to the options of one method (`options->method`): FILE, the unprefixed
// --set, then those prefixed with this method. A prefix naming a method that does not run
// here is refused (`verb` names the command in that message). Throws Error.
void ApplyMethodOptionFlags(const MethodOptionFlags& flags, const std::string& verb,
                            MethodOptions* options);

// `lineseg <verb> --list-params`: every method option with type, unit, default and range.
std::string MethodOptionList();

}  // namespace lineseg::cli
