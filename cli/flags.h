#pragma once
// Small flag-parsing helpers shared by the `lineseg <verb>` commands.

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace lineseg::cli {

// "a,b,,c" -> {"a", "b", "c"}: a comma-separated flag value, empty items dropped.
std::vector<std::string> SplitCommas(const std::string& list);

// A seed: a whole number in 0..2^64-1 written in decimal digits. Throws Error naming the
// flag for anything else ("-1", "1e3", 2^64 and above), which CLI11 would saturate.
uint64_t ParseSeed(const std::string& flag, const std::string& text);
// Adds `--seed` to `app`, parsed by ParseSeed into *seed (its value stays the default when
// the flag is not given).
CLI::Option* AddSeedOption(CLI::App* app, uint64_t* seed, const std::string& help);

// A --size value: "WxH" with 8 <= W, H <= 8192 (e.g. 384x288), or "native" (an empty
// cv::Size: no resize). Throws Error naming the flag for anything else.
cv::Size ParseSizeFlag(const std::string& text);

// `message` prefixed with "item: " unless it already names `item` (per-item batch errors).
std::string NameInMessage(const std::string& item, const std::string& message);

}  // namespace lineseg::cli
