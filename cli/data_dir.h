#pragma once
// Where the CLI finds its data (scenes/, golden/, reports/make_report.py) without a source
// path compiled in:
//   1. $LINESEG_DATA_DIR, when set;
//   2. EXE_DIR/../share/lineseg: the install tree (PREFIX/bin/lineseg, PREFIX/share/lineseg);
//   3. EXE_DIR/share/lineseg: the build tree, where CMake links share/lineseg/{scenes,
//      golden,reports} to the source tree (cli/CMakeLists.txt).
// Throws Error naming the places looked at when none holds scenes/.

#include <filesystem>

namespace lineseg::cli {

std::filesystem::path DataDir();

}  // namespace lineseg::cli
