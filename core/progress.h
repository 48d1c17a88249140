#pragma once
// Progress of a long batch on a terminal: one line on stderr, rewritten in place
// ("\r<label> 12/40 <item>"), ended by a newline when the batch is done. Shown only when
// stderr is a terminal and the CI environment variable is unset (or when forced, for
// tests); otherwise every call does nothing, so logs and pipes stay clean.
// Thread-safe: workers of a batch (`lineseg segment --jobs`) may call Step concurrently.

#include <cstdio>
#include <mutex>
#include <string>

namespace lineseg {

// True when stderr is a terminal and $CI is unset: where progress lines belong.
bool ProgressWanted();

class Progress {
 public:
  // `label`: what is counted ("frame", "image"); `total` > 0 items; `enabled` false makes
  // every call a no-op (pass ProgressWanted() && !quiet).
  Progress(std::string label, int total, bool enabled, std::FILE* out = stderr);
  ~Progress();  // ends the line if something was drawn and Finish was not called
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // One more item done (`item`: its name, shortened to fit, may be empty).
  void Step(const std::string& item = "");
  // Sets the count of done items (for callbacks that report done/total).
  void Set(int done, const std::string& item = "");
  // Prints `text` to `stream` (stdout or stderr) without mixing it into the progress line:
  // the line is cleared, the text written, the line drawn again. Works when disabled too.
  void Print(std::FILE* stream, const std::string& text);
  // Ends the line (a newline after the last drawing); later calls do nothing.
  void Finish();
  bool enabled() const { return enabled_; }

 private:
  void DrawLocked(const std::string& item);
  void ClearLocked();

  std::string label_;
  int total_ = 0, done_ = 0;
  bool enabled_ = false, drawn_ = false;
  size_t last_width_ = 0;
  std::string last_item_;
  std::FILE* out_;
  std::mutex mutex_;
};

}  // namespace lineseg
