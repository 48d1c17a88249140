#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <OpenImageIO/oiioversion.h>
#include <cstdio>
#include <opencv2/core/version.hpp>

#include "cli/commands.h"

namespace lineseg::cli {

int RunVersion(int argc, char** argv) {
  CLI::App app{"Print lineseg's version and the versions of the libraries it was built with."};
  app.name("lineseg version");
  CLI11_PARSE(app, argc, argv);
  std::printf("lineseg %s\nOpenCV %s\nEigen %d.%d.%d\nOpenImageIO %s\n", LINESEG_VERSION,
              CV_VERSION, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION,
              OIIO_VERSION_STRING);
  return 0;
}

}  // namespace lineseg::cli
