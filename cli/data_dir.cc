#include "cli/data_dir.h"

#include <cstdlib>
#include <string>
#include <system_error>

#include "core/error.h"

namespace lineseg::cli {

std::filesystem::path DataDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("LINESEG_DATA_DIR"); env && *env) {
    if (!fs::is_directory(fs::path(env) / "scenes")) {
      throw Error(std::string("LINESEG_DATA_DIR=") + env + ": no scenes/ folder there");
    }
    return env;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find the lineseg executable (/proc/self/exe): " + ec.message());
  const fs::path installed = exe.parent_path().parent_path() / "share" / "lineseg";
  const fs::path build_tree = exe.parent_path() / "share" / "lineseg";
  for (const fs::path& dir : {installed, build_tree}) {
    if (fs::is_directory(dir / "scenes")) return dir;
  }
  throw Error("lineseg's data (scenes/, golden/, reports/) is in neither " + installed.string() +
              " nor " + build_tree.string() + "; set LINESEG_DATA_DIR to the folder holding it");
}

}  // namespace lineseg::cli
