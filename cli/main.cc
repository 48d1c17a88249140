// lineseg: the command-line front end. A dispatch table over the libraries.
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "core/error.h"
#include "core/process.h"

namespace {

struct Command {
  const char* name;
  const char* summary;
  std::function<int(int, char**)> run;
};

int RunHelp(int argc, char** argv);

const std::vector<Command>& Commands() {
  using namespace lineseg::cli;
  static const std::vector<Command> commands = {
      {"help", "list the commands, or show one command's options: lineseg help <command>",
       RunHelp},
      {"version", "print the version and the libraries' versions", RunVersion},
      {"render", "render corridor scenes with exact ground truth (polygons, lines)", RunRender},
      {"segment",
       "segment images, folders and @lists: JSON, GeoJSON, overlays, 16-bit label images",
       RunSegment},
      {"methods", "list the segmentation methods and line sources (the method registry)",
       RunMethods},
      {"bench", "compare the speed of methods and line sources over the same frames",
       RunBench},
      {"eval", "score methods against ground truth (eval lines: line detectors on a dataset)",
       RunEval},
      {"golden", "check or update the accuracy goldens of golden/", RunGolden},
      {"report", "illumination sweeps, timing and Fig. 6 panels as plots and index.html",
       RunReport},
  };
  return commands;
}

void PrintUsage(FILE* out) {
  std::fprintf(out,
               "usage: lineseg <command> [options]   (lineseg help <command>: its options)\n"
               "       lineseg --version\n\n");
  for (const Command& c : Commands()) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
}

// lineseg help [COMMAND]: the list of commands, or COMMAND --help.
int RunHelp(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "help")) {
    PrintUsage(stdout);
    return 0;
  }
  if (argc > 2) {
    std::fprintf(stderr, "lineseg help: expected one command, got %d arguments\n", argc - 1);
    return 2;
  }
  for (const Command& c : Commands()) {
    if (c.name != std::string(argv[1])) continue;
    std::string name = c.name, flag = "--help";
    char* args[] = {name.data(), flag.data(), nullptr};
    return c.run(2, args);
  }
  std::fprintf(stderr, "lineseg help: unknown command '%s'\n\n", argv[1]);
  PrintUsage(stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  lineseg::KeepFreedMemoryForReuse();  // a frame's buffers without page faults (process.h)
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    PrintUsage(argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  // lineseg --version: the same as lineseg version.
  std::string verb = argv[1];
  if (verb == "--version" || verb == "-V") {
    if (argc > 2) {
      std::fprintf(stderr, "lineseg: --version takes no arguments\n");
      return 2;
    }
    verb = "version";
  }
  for (const Command& c : Commands()) {
    if (verb != c.name) continue;
    try {
      return c.run(argc - 1, argv + 1);
    } catch (const lineseg::Error& e) {
      std::fprintf(stderr, "lineseg %s: error: %s\n", c.name, e.what());
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "lineseg %s: internal error: %s\n", c.name, e.what());
      return 3;
    }
  }
  std::fprintf(stderr, "lineseg: unknown command '%s'\n\n", verb.c_str());
  PrintUsage(stderr);
  return 2;
}
