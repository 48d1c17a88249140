#pragma once
// One function per `lineseg <verb>`. Each parses its own flags (CLI11) into the options of
// the library it calls, calls their Check(), runs the library, writes files, and returns
// the process exit status. No algorithm lives in cli/.

namespace lineseg::cli {

int RunVersion(int argc, char** argv);
int RunSegment(int argc, char** argv);
int RunMethods(int argc, char** argv);
int RunBench(int argc, char** argv);
int RunEval(int argc, char** argv);
int RunRender(int argc, char** argv);
int RunGolden(int argc, char** argv);
int RunReport(int argc, char** argv);

}  // namespace lineseg::cli
