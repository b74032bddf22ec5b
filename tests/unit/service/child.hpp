// Runs a service executable as a child process with its output in files (tests only; only our own
// children, by pid).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace upwash::service::testing {

/// A temporary file path, removed on destruction.
class TempPath {
 public:
  explicit TempPath(const std::string& stem) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            (stem + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  }
  ~TempPath() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempPath(const TempPath&) = delete;
  TempPath& operator=(const TempPath&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// One child with stdout and stderr in files; SIGKILLed and reaped on destruction if still running.
class Child {
 public:
  Child(const std::string& program, const std::vector<std::string>& arguments)
      : out_("upwash-child-out"), err_("upwash-child-err") {
    std::vector<std::string> strings{program};
    strings.insert(strings.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& a : strings) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_.path().c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_.path().c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int failed = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (failed != 0) throw std::runtime_error("cannot start " + program);
  }
  ~Child() {
    if (!exit_code_) {
      ::kill(pid_, SIGKILL);
      wait(std::chrono::seconds{5});
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  /// Sends `signal` to this child.
  void signal(int sig) const { ::kill(pid_, sig); }
  /// Waits up to `timeout`; the exit code (128 + signal if killed), or nothing if still running.
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!exit_code_) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (std::chrono::steady_clock::now() >= deadline) break;
      std::this_thread::sleep_for(std::chrono::milliseconds{5});
    }
    return exit_code_;
  }
  [[nodiscard]] std::string out() const { return read_file(out_.path()); }
  [[nodiscard]] std::string err() const { return read_file(err_.path()); }

 private:
  TempPath out_, err_;
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

/// A scenario file for the tests: the paper's single-follower setup, or `yaml` as given.
class ScenarioFile {
 public:
  explicit ScenarioFile(const std::string& yaml) : path_("upwash-scenario") { std::ofstream(path_.path()) << yaml; }
  [[nodiscard]] std::string str() const { return path_.str(); }

 private:
  TempPath path_;
};

}  // namespace upwash::service::testing
