#include "core/option_table.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "core/json_io.h"

namespace lineseg {
namespace {

using Json = nlohmann::json;

std::string Num2Str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

const char* TypeName(OptionType t) {
  switch (t) {
    case OptionType::kNumber: return "number";
    case OptionType::kInteger: return "integer";
    case OptionType::kBool: return "bool";
    case OptionType::kString: return "string";
    case OptionType::kEnum: return "string";
    case OptionType::kColor: return "[r,g,b]";
    case OptionType::kList: return "list";
  }
  return "?";
}

// The range / choices column of the tables.
std::string RangeColumn(const OptionSpec& f) {
  switch (f.type) {
    case OptionType::kNumber:
    case OptionType::kInteger:
      return std::string(f.min_exclusive ? "(" : "[") + Num2Str(f.min) + ", " + Num2Str(f.max) +
             (f.max_exclusive ? ")" : "]");
    case OptionType::kBool: return "true, false";
    case OptionType::kEnum: {
      std::string r;
      for (const std::string& c : f.choices) r += (r.empty() ? "" : ", ") + c;
      return r;
    }
    case OptionType::kColor: return "each in [0, 1]";
    case OptionType::kString:
    case OptionType::kList: return "";
  }
  return "";
}

bool InRange(const OptionSpec& f, double d) {
  const bool above = f.min_exclusive ? d > f.min : d >= f.min;
  const bool below = f.max_exclusive ? d < f.max : d <= f.max;
  return above && below;
}

}  // namespace

std::string OptionRangeText(const OptionSpec& f) {
  OptionSpec number = f;
  number.type = OptionType::kNumber;  // the interval, also for a colour's components
  std::string r = RangeColumn(number);
  if (!f.unit.empty() && f.type != OptionType::kColor) r += " " + f.unit;
  return r;
}

Json CheckOptionValue(const OptionSpec& f, const Json& v, const std::string& path,
                      const std::string& where) {
  auto bad = [&](const std::string& expected) {
    return Error(where + ": " + path + " = " + JsonExcerpt(v) + " is invalid: expected " + expected);
  };
  switch (f.type) {
    case OptionType::kNumber:
    case OptionType::kInteger: {
      if (!v.is_number()) throw bad(f.type == OptionType::kInteger ? "an integer" : "a number");
      const double d = v.get<double>();
      if (f.type == OptionType::kInteger && d != std::floor(d)) throw bad("an integer");
      if (!InRange(f, d)) {
        throw Error(where + ": " + path + " = " + JsonExcerpt(v) + " is out of range " +
                    OptionRangeText(f));
      }
      if (f.type == OptionType::kInteger) return Json(static_cast<int64_t>(d));
      return Json(d);
    }
    case OptionType::kBool:
      if (!v.is_boolean()) throw bad("true or false");
      return v;
    case OptionType::kString:
      if (!v.is_string()) throw bad("a string");
      return v;
    case OptionType::kEnum: {
      if (!v.is_string() ||
          std::find(f.choices.begin(), f.choices.end(), v.get<std::string>()) == f.choices.end()) {
        throw bad("one of " + RangeColumn(f));
      }
      return v;
    }
    case OptionType::kColor: {
      if (!v.is_array() || v.size() != 3) throw bad("[r, g, b] with components in [0, 1]");
      for (const Json& c : v) {
        if (!c.is_number() || c.get<double>() < f.min || c.get<double>() > f.max) {
          throw Error(where + ": " + path + " = " + JsonExcerpt(v) +
                      " is out of range: each component must be in " + OptionRangeText(f));
        }
      }
      return v;
    }
    case OptionType::kList:
      break;
  }
  return v;
}

std::string OptionTableMarkdown(const std::vector<OptionSpec>& specs) {
  std::string out = "| field | type | unit | default | range / choices | meaning |\n";
  out += "|---|---|---|---|---|---|\n";
  for (const OptionSpec& f : specs) {
    const std::string def = f.default_value.is_null() ? "required" : f.default_value.dump();
    out += "| `" + f.path + "` | " + TypeName(f.type) + " | " + f.unit + " | `" + def + "` | " +
           RangeColumn(f) + " | " + f.doc + " |\n";
  }
  return out;
}

std::string FormatOptionList(const std::vector<OptionSpec>& specs) {
  size_t width = 0;
  for (const OptionSpec& f : specs) width = std::max(width, f.path.size());
  std::ostringstream o;
  for (const OptionSpec& f : specs) {
    const std::string def = f.default_value.is_null() ? "required" : f.default_value.dump();
    std::string range = RangeColumn(f);
    if (!f.unit.empty() && (f.type == OptionType::kNumber || f.type == OptionType::kInteger))
      range += " " + f.unit;
    o << std::left << std::setw(static_cast<int>(width) + 2) << f.path << std::setw(9)
      << TypeName(f.type) << std::setw(14) << def << std::setw(24) << range << f.doc << "\n";
  }
  return o.str();
}

BoundOption BindBool(std::string path, bool* value, std::string doc) {
  return {{std::move(path), OptionType::kBool, Json(*value), 0, 1, {}, "", std::move(doc)},
          [value] { return Json(*value); }, [value](const Json& j) { *value = j.get<bool>(); }};
}

std::vector<OptionSpec> SpecsOf(const std::vector<BoundOption>& options) {
  std::vector<OptionSpec> specs;
  for (const BoundOption& o : options) specs.push_back(o.spec);
  return specs;
}

Json BoundOptionsToJson(const std::vector<BoundOption>& options) {
  Json j = Json::object();
  for (const BoundOption& o : options) {
    const size_t dot = o.spec.path.find('.');
    j[o.spec.path.substr(0, dot)][o.spec.path.substr(dot + 1)] = o.get();
  }
  return j;
}

void SetBoundOption(const std::vector<BoundOption>& options, const std::string& path,
                    const Json& value, const std::string& where) {
  for (const BoundOption& o : options) {
    if (o.spec.path == path) {
      o.set(CheckOptionValue(o.spec, value, path, where));
      return;
    }
  }
  const std::string section = path.substr(0, path.find('.'));
  std::string known;
  for (const BoundOption& o : options)
    if (o.spec.path.substr(0, o.spec.path.find('.')) == section)
      known += (known.empty() ? "" : ", ") + o.spec.path.substr(section.size() + 1);
  throw Error(where + ": unknown option \"" + path + "\" (known in " + section + ": " + known +
              ")");
}

}  // namespace lineseg
