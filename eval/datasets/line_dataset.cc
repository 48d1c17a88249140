#include "eval/datasets/line_dataset.h"

#include <cmath>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

bool IsImageFile(const fs::path& path) {
  const std::string ext = LowercaseExtension(path);
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png";
}

}  // namespace

std::vector<LineSegment> ReadLinesFile(const fs::path& path) {
  std::istringstream text(ReadFile(path));
  std::vector<LineSegment> lines;
  std::string line;
  int number = 0;
  while (std::getline(text, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double v[4];
    std::string extra;
    bool ok = true;
    for (double& x : v) ok = ok && static_cast<bool>(fields >> x) && std::isfinite(x);
    if (!ok || (fields >> extra)) {
      throw Error(path.string() + ":" + std::to_string(number) +
                  ": expected four numbers 'x0 y0 x1 y1', got '" + line + "'");
    }
    lines.push_back({Vec2(v[0], v[1]), Vec2(v[2], v[3])});
  }
  return lines;
}

std::vector<LineDatasetImage> ReadLineDataset(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw Error(dir.string() + ": not a dataset folder (expected a folder of NAME.jpg + NAME.lines)");
  }
  std::map<std::string, fs::path> images, lines;  // by stem: sorted by name
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const fs::path& p = entry.path();
    const std::string stem = p.stem().string();
    if (p.extension() == ".lines") {
      lines[stem] = p;
    } else if (IsImageFile(p)) {
      const auto [it, inserted] = images.emplace(stem, p);
      if (!inserted) {
        throw Error(p.string() + ": a second image named '" + stem + "' (also " +
                    it->second.string() + "); each NAME must have one image");
      }
    }
  }
  for (const auto& [stem, path] : lines) {
    if (!images.count(stem)) {
      throw Error(path.string() + ": ground truth without an image (expected " +
                  (dir / (stem + ".jpg")).string() + ")");
    }
  }
  if (images.empty()) {
    throw Error(dir.string() + ": no images (.jpg, .jpeg, .png) in the dataset folder");
  }
  std::vector<LineDatasetImage> out;
  for (const auto& [stem, image_path] : images) {
    const auto it = lines.find(stem);
    if (it == lines.end()) {
      throw Error(image_path.string() + ": image without ground truth (expected " +
                  (dir / (stem + ".lines")).string() + ")");
    }
    out.push_back({stem, image_path, it->second, ReadLinesFile(it->second)});
  }
  return out;
}

}  // namespace lineseg
