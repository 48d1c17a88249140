#include "core/file_io.h"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace lineseg {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("file not found: " + path.string());
  if (fs::is_directory(path, ec)) throw Error("expected a file, found a folder: " + path.string());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open " + path.string() + ": " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path TemporarySibling(const fs::path& path) {
  static std::atomic<int> counter{0};
  // The extension is kept last so that writers which choose a format by extension
  // (OpenImageIO) still see it.
  return path.parent_path() / (path.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                               "-" + std::to_string(counter++) + path.extension().string());
}

void EnsureWritableDirectory(const fs::path& dir) {
  std::error_code ec;
  if (dir.empty()) return;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw Error("output folder " + dir.string() + " exists and is not a folder");
  }
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create output folder " + dir.string() + ": " + ec.message());
  if (::access(dir.c_str(), W_OK) != 0) {
    throw Error("output folder " + dir.string() + " is not writable: " + std::strerror(errno));
  }
}

void CheckOutputFile(const fs::path& path) {
  std::error_code ec;
  if (path.empty()) throw Error("empty output file name");
  if (fs::is_directory(path, ec)) {
    throw Error("cannot write " + path.string() + ": a folder of that name is in the way");
  }
  EnsureWritableDirectory(path.parent_path());
}

namespace {
// strerror of errno, or `fallback` when errno says nothing (0).
std::string SystemReason(int error, const char* fallback) {
  return error != 0 ? std::strerror(error) : fallback;
}
}  // namespace

void WriteFileAtomic(const fs::path& path, const std::string& contents) {
  CheckOutputFile(path);
  const fs::path tmp = TemporarySibling(path);
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw Error("cannot write " + path.string() + ": " + SystemReason(errno, "open failed"));
    }
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.close();  // flushes; a full disk or a file size limit shows here at the latest
    if (out.fail()) {
      const int error = errno;
      std::error_code ec;
      fs::remove(tmp, ec);
      throw Error("cannot write " + path.string() + ": " + SystemReason(error, "write failed"));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error("cannot move " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

std::string LowercaseExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::vector<fs::path> ListFilesWithExtension(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (dir.empty() || !fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file(ec) && entry.path().extension() == extension) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace lineseg
