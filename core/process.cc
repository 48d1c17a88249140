#include "core/process.h"

#include <malloc.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

extern char** environ;

namespace lineseg {

int RunProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    bool overridden = false;
    for (const std::string& x : extra_env)
      if (std::strncmp(*e, x.c_str(), x.find('=') + 1) == 0) overridden = true;
    if (!overridden) env_strings.emplace_back(*e);
  }
  for (const std::string& x : extra_env) env_strings.push_back(x);
  std::vector<char*> env;
  for (std::string& s : env_strings) env.push_back(s.data());
  env.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), env.data());
  if (rc != 0) throw Error("cannot start " + argv[0] + ": " + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error("waitpid for " + argv[0] + ": " + std::strerror(errno));
  }
  if (WIFSIGNALED(status))
    throw Error(argv[0] + " " + argv[1] + " was killed by signal " +
                std::to_string(WTERMSIG(status)));
  return WEXITSTATUS(status);
}

void KeepFreedMemoryForReuse() {
#if defined(__GLIBC__)
  // Setting either disables glibc's dynamic threshold, which starts at 128 kB and only grows
  // as mmapped blocks are freed; the return values are ignored (0 under ASan).
  mallopt(M_MMAP_THRESHOLD, kKeptBlockBytes);
  mallopt(M_TRIM_THRESHOLD, kKeptTopBytes);
#endif
}

}  // namespace lineseg
