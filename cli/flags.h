#pragma once
// Small flag-parsing helpers shared by the `lineseg <verb>` commands.

#include <string>
#include <vector>

namespace lineseg::cli {

// "a,b,,c" -> {"a", "b", "c"}: a comma-separated flag value, empty items dropped.
std::vector<std::string> SplitCommas(const std::string& list);

}  // namespace lineseg::cli
