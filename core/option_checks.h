#pragma once
// One-line validation rules for an options struct's Check(std::string* error), in the
// manner of Ceres Solver's OPTION_GE: the first rule that fails writes its message into
// *error (when error is not null) and returns false from the enclosing Check(). A range
// reads as the option tables' message (core/option_table.h) so that an option is refused
// in the same words whether it came from a file, a --set flag or code:
//   "<section>.<field> = <value> is out of range [lo, hi]"      (GE: [b, inf], GT: (b, inf])
//   "<section>.<field> = <value> must be <rule>"                 (ONE_OF, FINITE, named bounds)
//
//   bool MergeOptions::Check(std::string* error) const {
//     LINESEG_OPTION_IN("merge", max_colour_distance, 0, 500);
//     LINESEG_OPTION_GE("edges", high_threshold, low_threshold);
//     LINESEG_OPTION_RULE("merge", weight_y + weight_u + weight_v > 0,
//                         "weight_y + weight_u + weight_v > 0");
//     return true;
//   }
// A bound that names another option prints as "<section>.<name> (<value>)", e.g.
// "edges.high_threshold = 5 must be >= edges.low_threshold (12)". Intervals: [a, b] closed,
// (a, b] open below, [a, b) open above, (a, b) open.

#include <cctype>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>

namespace lineseg::internal {

template <typename T>
std::string Text(const T& v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

inline bool IsNamedBound(const char* expression);

// How a bound reads in a message: `expression` is the bound's source text.
template <typename T>
std::string BoundText(const char* section, const char* expression, const T& value) {
  if (!IsNamedBound(expression)) return Text(value);
  return std::string(section) + "." + expression + " (" + Text(value) + ")";
}

inline bool IsNamedBound(const char* expression) {
  const unsigned char c = static_cast<unsigned char>(expression[0]);
  return !(std::isdigit(c) || c == '-' || c == '+' || c == '.');
}

// `tail` follows "<section>.<field> = <value> ".
template <typename T>
bool FailOption(std::string* error, const char* section, const char* field, const T& value,
                const std::string& tail) {
  if (error) *error = std::string(section) + "." + field + " = " + Text(value) + " " + tail;
  return false;
}

// The tail of a failed comparison `field op bound`: a range like the option tables' for a
// number, "must be op <name> (<value>)" for a bound that names another option.
template <typename T>
std::string CompareTail(const char* section, const char* op, const char* expression,
                        const T& bound) {
  const std::string op_text = op;
  if (IsNamedBound(expression))
    return "must be " + op_text + " " + BoundText(section, expression, bound);
  const std::string b = Text(bound);
  if (op_text == ">=") return "is out of range [" + b + ", inf]";
  if (op_text == ">") return "is out of range (" + b + ", inf]";
  if (op_text == "<=") return "is out of range [-inf, " + b + "]";
  return "is out of range [-inf, " + b + ")";
}

template <typename T>
std::string OneOfText(std::initializer_list<T> values) {
  std::string s;
  size_t i = 0;
  for (const T& v : values) {
    s += (i == 0 ? "" : i + 1 == values.size() ? " or " : ", ") + Text(v);
    ++i;
  }
  return s;
}

template <typename T>
bool IsOneOf(const T& value, std::initializer_list<T> values) {
  for (const T& v : values)
    if (value == v) return true;
  return false;
}

}  // namespace lineseg::internal

#define LINESEG_OPTION_CMP_(section, field, op, bound)                                    \
  do {                                                                                   \
    if (!((field) op (bound)))                                                           \
      return ::lineseg::internal::FailOption(                                            \
          error, section, #field, field,                                                 \
          ::lineseg::internal::CompareTail(section, #op, #bound, bound));                \
  } while (0)

#define LINESEG_OPTION_GE(section, field, bound) LINESEG_OPTION_CMP_(section, field, >=, bound)
#define LINESEG_OPTION_GT(section, field, bound) LINESEG_OPTION_CMP_(section, field, >, bound)
#define LINESEG_OPTION_LE(section, field, bound) LINESEG_OPTION_CMP_(section, field, <=, bound)
#define LINESEG_OPTION_LT(section, field, bound) LINESEG_OPTION_CMP_(section, field, <, bound)

#define LINESEG_OPTION_INTERVAL_(section, field, lo, lo_op, hi_op, hi, open, close)        \
  do {                                                                                   \
    if (!((field) lo_op (lo) && (field) hi_op (hi)))                                     \
      return ::lineseg::internal::FailOption(                                            \
          error, section, #field, field,                                                 \
          "is out of range " open + ::lineseg::internal::BoundText(section, #lo, lo) + ", " +         \
              ::lineseg::internal::BoundText(section, #hi, hi) + close);                 \
  } while (0)

// field in [lo, hi], (lo, hi], [lo, hi), (lo, hi). NaN fails every rule.
#define LINESEG_OPTION_IN(section, field, lo, hi) \
  LINESEG_OPTION_INTERVAL_(section, field, lo, >=, <=, hi, "[", "]")
#define LINESEG_OPTION_IN_OPEN_BELOW(section, field, lo, hi) \
  LINESEG_OPTION_INTERVAL_(section, field, lo, >, <=, hi, "(", "]")
#define LINESEG_OPTION_IN_OPEN_ABOVE(section, field, lo, hi) \
  LINESEG_OPTION_INTERVAL_(section, field, lo, >=, <, hi, "[", ")")
#define LINESEG_OPTION_IN_OPEN(section, field, lo, hi) \
  LINESEG_OPTION_INTERVAL_(section, field, lo, >, <, hi, "(", ")")

// field is one of the listed values: LINESEG_OPTION_ONE_OF("edges", aperture_size, 3, 5, 7).
#define LINESEG_OPTION_ONE_OF(section, field, ...)                                         \
  do {                                                                                   \
    if (!::lineseg::internal::IsOneOf<decltype(+(field))>(field, {__VA_ARGS__}))         \
      return ::lineseg::internal::FailOption(                                            \
          error, section, #field, field,                                                 \
          "must be " + ::lineseg::internal::OneOfText<decltype(+(field))>({__VA_ARGS__}));\
  } while (0)

// field is a finite number.
#define LINESEG_OPTION_FINITE(section, field)                                              \
  do {                                                                                   \
    if (!std::isfinite(field))                                                           \
      return ::lineseg::internal::FailOption(error, section, #field, field, "must be finite"); \
  } while (0)

// A nested options struct: its own Check(), its message as it is.
#define LINESEG_OPTION_NESTED(nested)           \
  do {                                         \
    if (!(nested).Check(error)) return false;  \
  } while (0)

// Any other rule, stated in words (cross-field constraints).
#define LINESEG_OPTION_RULE(section, condition, rule)                                  \
  do {                                                                                \
    if (!(condition)) {                                                               \
      if (error) *error = std::string(section) + ": " + (rule) + " does not hold";     \
      return false;                                                                   \
    }                                                                                 \
  } while (0)
