#pragma once
// One-line validation rules for an options struct's Check(std::string* error), in the
// manner of Ceres Solver's OPTION_GE: each rule that fails writes
//   "<section>.<field> = <value> must be <rule>"
// into *error (when error is not null) and returns false from the enclosing Check().
//
//   bool MergeOptions::Check(std::string* error) const {
//     LINESEG_OPTION_IN("merge", max_colour_distance, 0, 500);
//     LINESEG_OPTION_RULE("merge", weight_y + weight_u + weight_v > 0,
//                         "weight_y + weight_u + weight_v > 0");
//     return true;
//   }
// The same words as the option tables' ranges (core/option_table.h): [a, b] closed,
// (a, b] open below.

#include <sstream>
#include <string>

namespace lineseg::internal {

template <typename T>
bool FailOption(std::string* error, const char* section, const char* field, const T& value,
                const std::string& rule) {
  if (error) {
    std::ostringstream s;
    s << section << "." << field << " = " << value << " must be " << rule;
    *error = s.str();
  }
  return false;
}

template <typename T>
std::string Text(const T& v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace lineseg::internal

#define LINESEG_OPTION_CMP_(section, field, op, bound)                                     \
  do {                                                                                    \
    if (!((field) op (bound)))                                                            \
      return ::lineseg::internal::FailOption(error, section, #field, field,               \
                                             #op " " + ::lineseg::internal::Text(bound)); \
  } while (0)

#define LINESEG_OPTION_GE(section, field, bound) LINESEG_OPTION_CMP_(section, field, >=, bound)
#define LINESEG_OPTION_GT(section, field, bound) LINESEG_OPTION_CMP_(section, field, >, bound)
#define LINESEG_OPTION_LE(section, field, bound) LINESEG_OPTION_CMP_(section, field, <=, bound)
#define LINESEG_OPTION_LT(section, field, bound) LINESEG_OPTION_CMP_(section, field, <, bound)

// field in [lo, hi].
#define LINESEG_OPTION_IN(section, field, lo, hi)                                          \
  do {                                                                                    \
    if (!((field) >= (lo) && (field) <= (hi)))                                            \
      return ::lineseg::internal::FailOption(                                             \
          error, section, #field, field,                                                  \
          "in [" + ::lineseg::internal::Text(lo) + ", " + ::lineseg::internal::Text(hi) + "]"); \
  } while (0)

// field in (lo, hi].
#define LINESEG_OPTION_IN_OPEN_BELOW(section, field, lo, hi)                               \
  do {                                                                                    \
    if (!((field) > (lo) && (field) <= (hi)))                                             \
      return ::lineseg::internal::FailOption(                                             \
          error, section, #field, field,                                                  \
          "in (" + ::lineseg::internal::Text(lo) + ", " + ::lineseg::internal::Text(hi) + "]"); \
  } while (0)

// Any other rule, stated in words (cross-field constraints).
#define LINESEG_OPTION_RULE(section, condition, rule)                     \
  do {                                                                   \
    if (!(condition)) {                                                  \
      if (error) *error = std::string(section) + ": " + (rule) + " does not hold"; \
      return false;                                                      \
    }                                                                    \
  } while (0)
