#include "cli/image_inputs.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"

namespace lineseg::cli {
namespace {

namespace fs = std::filesystem;

// @lists inside @lists: deeper than this is taken for a cycle.
constexpr int kMaxListDepth = 8;

fs::path Normal(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

// True when `path` is `dir` or lies below it (both normalised).
bool IsUnder(const fs::path& path, const fs::path& dir) {
  if (dir.empty()) return false;
  const fs::path rel = path.lexically_relative(dir);
  return !rel.empty() && *rel.begin() != "..";
}

struct Collected {
  std::vector<fs::path> files;   // in order
  std::vector<std::string> errors;  // per file: why it fails before it is read ("" none)
  std::vector<fs::path> roots;   // normalised folders the output names are relative to
};

void AddFolder(const fs::path& dir, const fs::path& skip_dir, Collected* out) {
  std::vector<fs::path> found;
  std::set<fs::path> frame_dirs;  // folders holding image.png + gt.json
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(
           dir, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path p = it->path();
    if (IsUnder(Normal(p), skip_dir)) {
      if (it->is_directory()) it.disable_recursion_pending();
      continue;
    }
    if (it->is_directory() && fs::is_regular_file(p / "image.png") &&
        fs::is_regular_file(p / "gt.json")) {
      frame_dirs.insert(p);
    }
    if (it->is_regular_file() && IsImageFileName(p)) found.push_back(p);
  }
  if (ec) throw Error(dir.string() + ": cannot list the folder: " + ec.message());
  // A frame folder of the renderer: its image only (not ids.png).
  found.erase(std::remove_if(found.begin(), found.end(),
                             [&](const fs::path& p) {
                               return frame_dirs.count(p.parent_path()) &&
                                      p.filename() != "image.png";
                             }),
              found.end());
  out->roots.push_back(Normal(dir));
  if (found.empty()) {
    out->files.push_back(dir);
    out->errors.push_back(dir.string() +
                          ": found a folder without image files (.jpg .jpeg .png .tif .tiff "
                          ".ppm .pgm .pnm .bmp .exr)");
    return;
  }
  std::sort(found.begin(), found.end());
  out->files.insert(out->files.end(), found.begin(), found.end());
  out->errors.resize(out->files.size());
}

void AddArgument(const std::string& argument, const fs::path& base, const fs::path& skip_dir,
                 int depth, Collected* out) {
  if (!argument.empty() && argument[0] == '@') {
    if (depth >= kMaxListDepth) {
      throw Error(argument + ": lists nested more than " + std::to_string(kMaxListDepth) +
                  " deep (a list naming itself?)");
    }
    fs::path list = argument.substr(1);
    if (list.is_relative()) list = base / list;
    if (!fs::is_regular_file(list)) throw Error(argument + ": list file " + list.string() + " not found");
    std::istringstream lines(ReadFile(list));
    std::string line;
    while (std::getline(lines, line)) {
      const size_t begin = line.find_first_not_of(" \t\r");
      if (begin == std::string::npos || line[begin] == '#') continue;
      const size_t end = line.find_last_not_of(" \t\r");
      AddArgument(line.substr(begin, end - begin + 1), list.parent_path(), skip_dir, depth + 1,
                  out);
    }
    return;
  }
  fs::path path = argument;
  if (path.is_relative() && !base.empty()) path = base / path;
  if (fs::is_directory(path)) {
    AddFolder(path, skip_dir, out);
    return;
  }
  // A file (or a missing one: reading it fails by name, and the batch goes on).
  out->files.push_back(path);
  out->errors.emplace_back();
  out->roots.push_back(Normal(path).parent_path());
}

// The deepest folder holding every root.
fs::path CommonRoot(const std::vector<fs::path>& roots) {
  if (roots.empty()) return {};
  fs::path common = roots.front();
  for (const fs::path& r : roots) {
    fs::path shared;
    auto a = common.begin(), b = r.begin();
    for (; a != common.end() && b != r.end() && *a == *b; ++a, ++b) shared /= *a;
    common = shared;
  }
  return common;
}

}  // namespace

bool IsImageFileName(const fs::path& path) {
  static const std::set<std::string> kExtensions = {".jpg", ".jpeg", ".png", ".tif", ".tiff",
                                                    ".ppm", ".pgm",  ".pnm", ".bmp", ".exr"};
  return kExtensions.count(LowercaseExtension(path)) > 0;
}

std::vector<ImageInput> ExpandImageInputs(const std::vector<std::string>& arguments,
                                          const fs::path& skip_dir) {
  Collected collected;
  const fs::path skip = skip_dir.empty() ? fs::path() : Normal(skip_dir);
  for (const std::string& a : arguments) AddArgument(a, {}, skip, 0, &collected);
  // Once each, first occurrence kept.
  std::vector<ImageInput> inputs;
  std::set<fs::path> seen;
  for (size_t i = 0; i < collected.files.size(); ++i) {
    const fs::path& f = collected.files[i];
    if (seen.insert(Normal(f)).second) inputs.push_back({f, {}, collected.errors[i]});
  }
  const fs::path root = CommonRoot(collected.roots);
  std::map<fs::path, int> uses;
  for (ImageInput& in : inputs) {
    in.output = Normal(in.path).lexically_relative(root);
    if (in.output.empty()) in.output = in.path.filename();
    ++uses[fs::path(in.output).replace_extension()];
  }
  for (ImageInput& in : inputs) {
    const fs::path stem = fs::path(in.output).replace_extension();
    if (uses[stem] == 1) in.output = stem;
  }
  std::map<fs::path, const ImageInput*> names;
  for (const ImageInput& in : inputs) {
    auto [it, inserted] = names.emplace(in.output, &in);
    if (!inserted) {
      throw Error("inputs " + it->second->path.string() + " and " + in.path.string() +
                  " would both write " + in.output.string() + ".*; rename one");
    }
  }
  return inputs;
}

}  // namespace lineseg::cli
