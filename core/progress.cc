#include "core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>

namespace lineseg {

namespace {
// Longest item name drawn: the line stays within an 80-column terminal.
constexpr size_t kMaxItemChars = 48;
}  // namespace

bool ProgressWanted() { return isatty(fileno(stderr)) && std::getenv("CI") == nullptr; }

Progress::Progress(std::string label, int total, bool enabled, std::FILE* out)
    : label_(std::move(label)), total_(std::max(0, total)), enabled_(enabled && total > 0),
      out_(out) {}

Progress::~Progress() { Finish(); }

void Progress::Step(const std::string& item) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = std::min(total_, done_ + 1);
  DrawLocked(item);
}

void Progress::Set(int done, const std::string& item) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ = std::clamp(done, 0, total_);
  DrawLocked(item);
}

void Progress::Print(std::FILE* stream, const std::string& text) {
  if (text.empty()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!enabled_ || !drawn_) {
    std::fputs(text.c_str(), stream);
    std::fflush(stream);
    return;
  }
  ClearLocked();
  std::fputs(text.c_str(), stream);
  std::fflush(stream);
  DrawLocked(last_item_);
}

void Progress::ClearLocked() {
  std::fputc('\r', out_);
  std::fputs(std::string(last_width_, ' ').c_str(), out_);
  std::fputc('\r', out_);
  std::fflush(out_);
  last_width_ = 0;
}

void Progress::Finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) std::fputc('\n', out_);
  std::fflush(out_);
  enabled_ = false;
}

void Progress::DrawLocked(const std::string& item) {
  last_item_ = item;
  std::string shown = item;
  if (shown.size() > kMaxItemChars) shown = "..." + shown.substr(shown.size() - kMaxItemChars + 3);
  std::string line = "  " + label_ + " " + std::to_string(done_) + "/" + std::to_string(total_);
  if (!shown.empty()) line += " " + shown;
  // Blank out what a longer previous line left behind.
  const size_t width = line.size();
  if (width < last_width_) line.append(last_width_ - width, ' ');
  last_width_ = width;
  std::fputc('\r', out_);
  std::fputs(line.c_str(), out_);
  std::fflush(out_);
  drawn_ = true;
}

}  // namespace lineseg
