#pragma once
// Running another program (lineseg report runs reports/make_report.py).

#include <string>
#include <vector>

namespace lineseg {

// Runs argv[0] with argv (no shell, no PATH search: argv[0] is a path) and `extra_env`
// ("NAME=value") added to the environment, replacing variables of the same name; waits for
// it and returns its exit code. Throws Error when it cannot be started or dies from a
// signal. Standard output and error are flushed first so the child's output follows ours.
int RunProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env);

}  // namespace lineseg
