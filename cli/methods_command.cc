// lineseg methods: the method registry (baselines/registry/registry.h) as a table.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "baselines/registry/registry.h"
#include "cli/commands.h"

namespace lineseg::cli {

int RunMethods(int argc, char** argv) {
  CLI::App app{"List every segmentation method and line source lineseg can run, with its "
               "kind, its line source and the options section it reads."};
  app.name("lineseg methods");
  CLI11_PARSE(app, argc, argv);
  std::printf("%s", FormatRegistry().c_str());
  return 0;
}

}  // namespace lineseg::cli
