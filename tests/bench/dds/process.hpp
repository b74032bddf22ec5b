// Child processes of the bench: started with posix_spawn, talked to over pipes,
// stopped by their own pid only (SIGTERM, then SIGKILL after a grace period).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace upwash::bench {

/// How to start a child.
struct ProcessOptions {
  std::string name;               ///< for messages, e.g. "wake/0"
  std::string program;            ///< path of the executable
  std::vector<std::string> args;  ///< arguments after argv[0]
  std::string log_path;           ///< stderr (and stdout unless piped) go here; empty: /dev/null
  bool pipe_stdin = false;        ///< send_line() writes to the child's stdin
  bool pipe_stdout = false;       ///< read_line() reads the child's stdout
};

/// One running child. The destructor stops it if it still runs.
class Process {
 public:
  /// Starts the child; throws std::runtime_error if it cannot be started.
  explicit Process(ProcessOptions options);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  [[nodiscard]] pid_t pid() const noexcept { return pid_; }
  [[nodiscard]] const std::string& name() const noexcept { return options_.name; }
  [[nodiscard]] const ProcessOptions& options() const noexcept { return options_; }

  /// Writes `line` and a newline to the child's stdin; false if the pipe is gone.
  bool send_line(std::string_view line);
  /// Closes the child's stdin (it sees end of file).
  void close_stdin();
  /// The next line of the child's stdout, without the newline; nothing when
  /// `timeout` passes first or the child closed its stdout.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout);
  /// Every complete line of stdout that arrives within `timeout`, each with its
  /// arrival time [ns, CLOCK_MONOTONIC]; returns at end of file or timeout.
  struct TimedLine {
    std::int64_t arrival_ns;
    std::string text;
  };
  std::vector<TimedLine> read_lines_until_eof(std::chrono::milliseconds timeout);

  /// The exit code (128 + signal when killed) if the child has ended; never blocks.
  std::optional<int> poll_exit();
  /// Waits up to `timeout` for the child to end; its exit code, if it did.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout);
  /// SIGTERM, up to `grace` to exit, then SIGKILL; the exit code.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds{3000});

  /// CPU time (user + system) the child used [s]: so far while it runs, in all once it ended.
  [[nodiscard]] double cpu_s() const;

  /// The last `max_chars` characters of the child's log, for error messages.
  [[nodiscard]] std::string log_tail(std::size_t max_chars = 600) const;

 private:
  ProcessOptions options_;
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int stdout_fd_ = -1;
  std::string stdout_buffer_;
  bool stdout_eof_ = false;
  std::optional<int> exit_code_;
  double cpu_at_exit_s_ = 0.0;
};

/// True once SIGINT or SIGTERM reached the bench (install_stop_handlers()).
bool stop_requested() noexcept;
/// Makes SIGINT/SIGTERM set stop_requested() instead of killing the bench, so
/// its children are stopped on the way out; SIGPIPE is ignored.
void install_stop_handlers();

}  // namespace upwash::bench
