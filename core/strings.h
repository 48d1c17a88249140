#pragma once
// Small text helpers for messages and listings.

#include <string>
#include <vector>

namespace lineseg {

// "a, b, c" for JoinStrings({"a", "b", "c"}, ", "); "" for none.
inline std::string JoinStrings(const std::vector<std::string>& items, const std::string& separator) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i == 0 ? "" : separator) + items[i];
  return s;
}

}  // namespace lineseg
