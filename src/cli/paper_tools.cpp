#include "cli/paper_tools.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <system_error>

namespace boidloop::cli {

namespace fs = std::filesystem;

#ifndef BOIDLOOP_SOURCE_DIR
#define BOIDLOOP_SOURCE_DIR "."
#endif

namespace {

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

// The exit status of `argv[0] argv[1..]`, run without a shell; -1 when it cannot start.
int run_process(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    execv(args[0], args.data());
    _exit(127);  // the conventional "command not found"
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

PaperTools find_paper_tools(const std::string& source_override) {
  PaperTools t;
  t.source_dir = source_override.empty()
                     ? fs::path(env_or("BOIDLOOP_SOURCE_DIR", BOIDLOOP_SOURCE_DIR))
                     : fs::path(source_override);
  t.python = env_or("BOIDLOOP_PYTHON", "/usr/bin/python3");
  return t;
}

void check_paper_tools(const PaperTools& t) {
  std::error_code ec;
  if (!fs::is_directory(t.presets(), ec))
    throw PaperError("no preset directory " + t.presets().string() +
                     ": give the boidloop source tree with --source-dir or $BOIDLOOP_SOURCE_DIR");
  if (!fs::is_directory(t.scripts(), ec))
    throw PaperError("no plotting scripts in " + t.scripts().string() +
                     ": give the boidloop source tree with --source-dir or $BOIDLOOP_SOURCE_DIR");
  if (access(t.python.c_str(), X_OK) != 0)
    throw PaperError("python " + t.python +
                     " is missing or not executable: install Debian's python3 (apt-get install "
                     "python3 python3-matplotlib) or name another with $BOIDLOOP_PYTHON");
  const int rc = run_process({t.python, "-c", "import matplotlib, numpy"});
  if (rc != 0)
    throw PaperError(t.python + " cannot import matplotlib and numpy (exit status " +
                     std::to_string(rc) +
                     "): install python3-matplotlib and python3-numpy (scripts/install-deps), or "
                     "name a python that has them with $BOIDLOOP_PYTHON");
}

void run_plot_script(const PaperTools& t, const std::string& script,
                     const std::vector<std::string>& args) {
  const fs::path path = t.scripts() / script;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw PaperError("plotting script " + path.string() + " is missing");
  std::vector<std::string> argv{t.python, path.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const int rc = run_process(argv);
  if (rc != 0)
    throw PaperError(path.string() + " failed (exit status " + std::to_string(rc) +
                     "); its message is above");
}

}  // namespace boidloop::cli
