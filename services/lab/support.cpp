#include "lab.hpp"

#include "upwash/program/paths.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sys/wait.h>
#include <unistd.h>

namespace upwash::lab {

bool run_plot(const std::string& script, const std::vector<std::string>& args) {
  const char* dir_env = std::getenv("UPWASH_PLOT_DIR");
  const std::filesystem::path dir = dir_env ? dir_env : program::data_dir() / "plots";
  // Debian's python3-matplotlib lives under /usr/bin/python3; a pyenv python3 first on PATH lacks it.
  const char* py_env = std::getenv("UPWASH_PYTHON");
  const std::string python = py_env ? py_env : "/usr/bin/python3";
  std::vector<std::string> argv_s{python, (dir / script).string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(argv[0], argv.data());
    std::perror(("upwash-lab: " + python).c_str());
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "upwash-lab: figure " << script << " was not drawn (needs " << python
              << " with matplotlib: apt-get install python3-matplotlib); the CSV files are written\n";
    return false;
  }
  return true;
}

Progress::Progress(std::string label) : label_(std::move(label)), tty_(isatty(STDERR_FILENO) != 0) {}

void Progress::update(double fraction) {
  const int pct = static_cast<int>(fraction * 100.0);
  if (!tty_ || pct == last_pct_) return;
  last_pct_ = pct;
  constexpr int kWidth = 30;
  const int filled = std::clamp(pct * kWidth / 100, 0, kWidth);
  std::fprintf(stderr, "\r%s [%s%s] %3d %%", label_.c_str(), std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), pct);
  std::fflush(stderr);
}

Progress::~Progress() {
  if (tty_ && last_pct_ >= 0) std::fprintf(stderr, "\r%*s\r", static_cast<int>(label_.size()) + 40, "");
}

}  // namespace upwash::lab
