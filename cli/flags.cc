#include "cli/flags.h"

#include <charconv>
#include <cstdio>

#include "core/error.h"

namespace lineseg::cli {

std::vector<std::string> SplitCommas(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    const std::string item =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

cv::Size ParseSizeFlag(const std::string& s) {
  if (s == "native") return cv::Size();
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 8 ||
      h < 8 || w > 8192 || h > 8192)
    throw Error("--size " + s + ": expected WxH with 8 <= W, H <= 8192 (e.g. 384x288), or native");
  return cv::Size(w, h);
}

uint64_t ParseSeed(const std::string& flag, const std::string& text) {
  uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || ec != std::errc() || ptr != end) {
    throw Error(flag + " " + text.substr(0, 40) +
                ": a seed is a whole number in 0..18446744073709551615");
  }
  return value;
}

CLI::Option* AddSeedOption(CLI::App* app, uint64_t* seed, const std::string& help) {
  return app->add_option_function<std::string>(
      "--seed", [seed](const std::string& text) { *seed = ParseSeed("--seed", text); },
      help + " (default " + std::to_string(*seed) + ")");
}

std::string NameInMessage(const std::string& item, const std::string& message) {
  return message.find(item) == std::string::npos ? item + ": " + message : message;
}

}  // namespace lineseg::cli
