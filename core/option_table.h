#pragma once
// One way to describe an option: its path, type, default, range, unit and meaning. Scene
// fields (scenegen/scene/scene.h), the segmenter's options (segmenter/pipeline/
// options_io.h) and the baselines' (baselines/registry/baseline_params.h) are all tables of
// OptionSpec, so every option is listed the same way (`lineseg render --list-fields`,
// `lineseg segment --list-params`), documented from the same table, and a bad value is
// refused with the same message:
//   <where>: <path> = <value> is out of range [min, max] <unit>
//   <where>: <path> = <value> is invalid: expected <a number | an integer | true or false |
//            a string | one of a, b, c | [r, g, b] with components in [0, 1]>
// Ranges are closed unless marked exclusive, written "(0, 10]" then.

#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace lineseg {

enum class OptionType { kNumber, kInteger, kBool, kString, kEnum, kColor, kList };

struct OptionSpec {
  std::string path;                   // "edges.low_threshold"; list items "a.b[].c"
  OptionType type = OptionType::kNumber;
  nlohmann::json default_value;       // null: required (list items only)
  double min = 0, max = 0;            // kNumber, kInteger; every component of kColor
  std::vector<std::string> choices;   // kEnum
  std::string unit;                   // "m", "deg", "px", "grey levels", "" for none
  std::string doc;                    // one line: meaning, and why the default
  bool min_exclusive = false, max_exclusive = false;
};

// "[0, 10] px", "(0, 1]" (no unit for colours, whose unit is the colour space).
std::string OptionRangeText(const OptionSpec& spec);

// Checks `value` against `spec` and returns it normalized (an integer as an integer).
// Throws Error with the messages above; `path` is the full path of this occurrence (a list
// item's index filled in).
nlohmann::json CheckOptionValue(const OptionSpec& spec, const nlohmann::json& value,
                                const std::string& path, const std::string& where);

// The table as Markdown: | field | type | unit | default | range / choices | meaning |.
std::string OptionTableMarkdown(const std::vector<OptionSpec>& specs);
// The table for a terminal: one option a line, `path  type  default  range  meaning`.
std::string FormatOptionList(const std::vector<OptionSpec>& specs);

// ---- Options of a C++ struct --------------------------------------------------------------
// A table entry bound to a field of an options struct: the spec, and how to read the field as
// JSON and write a value that has passed CheckOptionValue.
struct BoundOption {
  OptionSpec spec;
  std::function<nlohmann::json()> get;
  std::function<void(const nlohmann::json&)> set;
};

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// A number (or an integer, when T is integral) in [min, max] (or (min, max] with
// min_exclusive); its default is the field's current value.
template <typename T>
BoundOption BindNumber(std::string path, T* value, double min, double max, std::string unit,
                       std::string doc, bool min_exclusive = false) {
  OptionSpec spec{std::move(path), std::is_integral_v<T> ? OptionType::kInteger : OptionType::kNumber,
                  nlohmann::json(*value), min, max, {}, std::move(unit), std::move(doc)};
  spec.min_exclusive = min_exclusive;
  return {std::move(spec), [value] { return nlohmann::json(*value); },
          [value](const nlohmann::json& j) { *value = static_cast<T>(j.get<double>()); }};
}

BoundOption BindBool(std::string path, bool* value, std::string doc);

// An enum written as one of `names`' strings.
template <typename E>
BoundOption BindEnum(std::string path, E* value, std::vector<std::pair<E, std::string>> names,
                     std::string doc) {
  std::vector<std::string> choices;
  std::string current = "?";
  for (const auto& [e, n] : names) {
    choices.push_back(n);
    if (e == *value) current = n;
  }
  return {{std::move(path), OptionType::kEnum, nlohmann::json(current), 0, 0, choices, "",
           std::move(doc)},
          [value, names] {
            for (const auto& [e, n] : names)
              if (e == *value) return nlohmann::json(n);
            return nlohmann::json("?");
          },
          [value, names](const nlohmann::json& j) {
            for (const auto& [e, n] : names)
              if (j.get<std::string>() == n) *value = e;
          }};
}

// The specs of a bound table, in its order.
std::vector<OptionSpec> SpecsOf(const std::vector<BoundOption>& options);

// The current values of a bound table as JSON, one object per section: a path
// "section.key" becomes j[section][key]. The inverse of SetBoundOption over every path.
nlohmann::json BoundOptionsToJson(const std::vector<BoundOption>& options);

// Sets the option of `options` whose spec.path is `path` to `value`, checked against its
// spec. Throws Error naming `where` for a bad value, or for an unknown path with the known
// paths that share its first part (its section).
void SetBoundOption(const std::vector<BoundOption>& options, const std::string& path,
                    const nlohmann::json& value, const std::string& where);

}  // namespace lineseg
