#include "process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "timing.hpp"

extern char** environ;

namespace upwash::bench {
namespace {

std::atomic<bool> g_stop{false};

void on_stop_signal(int /*signal*/) { g_stop.store(true); }

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

/// A pipe whose ends are closed in children unless dup2'ed onto 0/1.
std::pair<int, int> make_pipe() {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  return {fds[0], fds[1]};
}

}  // namespace

bool stop_requested() noexcept { return g_stop.load(); }

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  signal(SIGPIPE, SIG_IGN);
}

Process::Process(ProcessOptions options) : options_(std::move(options)) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = options_.log_path.empty() ? std::string("/dev/null") : options_.log_path;
  int child_stdin = -1;
  int child_stdout = -1;
  if (options_.pipe_stdin) {
    std::tie(child_stdin, stdin_fd_) = make_pipe();
    posix_spawn_file_actions_adddup2(&actions, child_stdin, STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  if (options_.pipe_stdout) {
    std::tie(stdout_fd_, child_stdout) = make_pipe();
    posix_spawn_file_actions_adddup2(&actions, child_stdout, STDOUT_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  }
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);

  std::vector<std::string> argv_strings{options_.program};
  argv_strings.insert(argv_strings.end(), options_.args.begin(), options_.args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid_, options_.program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close_fd(child_stdin);
  close_fd(child_stdout);
  if (rc != 0) {
    close_fd(stdin_fd_);
    close_fd(stdout_fd_);
    throw std::runtime_error("cannot start " + options_.program + ": " + std::strerror(rc));
  }
  if (stdout_fd_ >= 0) fcntl(stdout_fd_, F_SETFL, fcntl(stdout_fd_, F_GETFL) | O_NONBLOCK);
}

Process::~Process() {
  if (!exit_code_) stop();
  close_fd(stdin_fd_);
  close_fd(stdout_fd_);
}

bool Process::send_line(std::string_view line) {
  if (stdin_fd_ < 0) return false;
  std::string text(line);
  text.push_back('\n');
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(stdin_fd_, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  return true;
}

void Process::close_stdin() { close_fd(stdin_fd_); }

std::optional<std::string> Process::read_line(std::chrono::milliseconds timeout) {
  const std::int64_t deadline_ns = monotonic_now_ns() + std::chrono::nanoseconds(timeout).count();
  while (true) {
    if (const auto newline = stdout_buffer_.find('\n'); newline != std::string::npos) {
      std::string line = stdout_buffer_.substr(0, newline);
      stdout_buffer_.erase(0, newline + 1);
      return line;
    }
    if (stdout_fd_ < 0 || stdout_eof_ || stop_requested()) return std::nullopt;
    const std::int64_t left_ns = deadline_ns - monotonic_now_ns();
    if (left_ns <= 0) return std::nullopt;
    pollfd p{stdout_fd_, POLLIN, 0};
    // Short slices so that a stop request is seen promptly.
    const int slice_ms = static_cast<int>(std::min<std::int64_t>(left_ns / 1'000'000 + 1, 100));
    if (::poll(&p, 1, slice_ms) <= 0) continue;
    char chunk[65536];
    const ssize_t n = ::read(stdout_fd_, chunk, sizeof chunk);
    if (n > 0)
      stdout_buffer_.append(chunk, static_cast<std::size_t>(n));
    else if (n == 0)
      stdout_eof_ = true;
  }
}

std::vector<Process::TimedLine> Process::read_lines_until_eof(std::chrono::milliseconds timeout) {
  std::vector<TimedLine> lines;
  const std::int64_t deadline_ns = monotonic_now_ns() + std::chrono::nanoseconds(timeout).count();
  while (true) {
    const std::int64_t left_ns = deadline_ns - monotonic_now_ns();
    if (left_ns <= 0) break;
    std::optional<std::string> line = read_line(std::chrono::milliseconds{left_ns / 1'000'000 + 1});
    if (!line) break;
    lines.push_back({monotonic_now_ns(), std::move(*line)});
  }
  return lines;
}

std::optional<int> Process::poll_exit() {
  if (exit_code_ || pid_ <= 0) return exit_code_;
  int status = 0;
  rusage usage{};
  const pid_t done = wait4(pid_, &status, WNOHANG, &usage);
  if (done == pid_) {
    exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const auto seconds = [](const timeval& t) {
      return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) / 1e6;
    };
    cpu_at_exit_s_ = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  }
  return exit_code_;
}

std::optional<int> Process::wait_exit(std::chrono::milliseconds timeout) {
  const std::int64_t deadline_ns = monotonic_now_ns() + std::chrono::nanoseconds(timeout).count();
  while (!poll_exit() && monotonic_now_ns() < deadline_ns) std::this_thread::sleep_for(std::chrono::milliseconds{2});
  return exit_code_;
}

int Process::stop(std::chrono::milliseconds grace) {
  if (poll_exit()) return *exit_code_;
  ::kill(pid_, SIGTERM);
  if (wait_exit(grace)) return *exit_code_;
  ::kill(pid_, SIGKILL);
  wait_exit(std::chrono::milliseconds{5000});
  return exit_code_.value_or(128 + SIGKILL);
}

double Process::cpu_s() const { return exit_code_ ? cpu_at_exit_s_ : process_cpu_s(pid_); }

std::string Process::log_tail(std::size_t max_chars) const {
  std::ifstream in(options_.log_path);
  std::stringstream text;
  text << in.rdbuf();
  std::string all = text.str();
  if (all.size() > max_chars) all = "..." + all.substr(all.size() - max_chars);
  return all;
}

}  // namespace upwash::bench
