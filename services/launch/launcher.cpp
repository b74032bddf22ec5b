#include "launcher.hpp"
#include "deployment.hpp"
#include "profile.hpp"

#include "upwash/dds/participant.hpp"
#include "upwash/service/names.hpp"
#include "upwash/program/paths.hpp"
#include "upwash/service/cli.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fnmatch.h>
#include <fstream>
#include <map>
#include <optional>
#include <poll.h>
#include <random>
#include <set>
#include <sys/file.h>
#include <sched.h>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace upwash::launch {
namespace {

using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_stop_signal = 0;
void on_signal(int sig) { g_stop_signal = sig; }

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string log_name(const std::string& process) {
  std::string s = process;
  for (char& c : s)
    if (c == '/') c = '_';
  return s + ".log";
}

std::string describe_status(int exit_code) {
  if (exit_code >= 128) {
    const int sig = exit_code - 128;
    return "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "exit code " + std::to_string(exit_code);
}

/// Starts `child` with stdout and stderr into `log`; the clock's stdout goes to `pipe_write` instead.
void start(ChildProcess& child, const std::filesystem::path& log, int pipe_write) {
  std::vector<char*> argv;
  for (std::string& a : child.argv) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed: " + std::string(std::strerror(errno)));
  if (pid == 0) {
    // A restarted process appends to its predecessor's log.
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | (child.restarts > 0 ? O_APPEND : O_TRUNC), 0644);
    const int devnull = open("/dev/null", O_RDONLY);
    if (fd >= 0) {
      dup2(pipe_write >= 0 ? pipe_write : fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "cannot start %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  child.pid = pid;
}

/// The DDS vendor `exe` was built with: the word after "DDS vendor:" in its --version; "" when
/// it names none.
std::string program_vendor(const std::string& exe) {
  int out[2];
  if (pipe(out) != 0) return "";
  const pid_t pid = fork();
  if (pid < 0) {
    close(out[0]);
    close(out[1]);
    return "";
  }
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    const int devnull = open("/dev/null", O_RDWR);
    if (devnull >= 0) {
      dup2(devnull, STDIN_FILENO);
      dup2(devnull, STDERR_FILENO);
    }
    close(out[0]);
    close(out[1]);
    execl(exe.c_str(), exe.c_str(), "--version", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  std::string text;
  char buffer[512];
  for (ssize_t n; (n = read(out[0], buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
  close(out[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string key = "DDS vendor:";
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return "";
  const std::size_t begin = text.find_first_not_of(' ', at + key.size());
  const std::size_t end = text.find_first_of(" \n", begin);
  return begin == std::string::npos ? "" : text.substr(begin, end - begin);
}

/// Refuses a run whose processes come from both vendors' builds when a Cyclone DDS participant of
/// it could announce multicast locators (mixed_vendor_refusal): Fast DDS 2.9.1 processes abort
/// next to them. Only the programs of --bin-dir / --bin-dir-of are asked for their vendor.
void check_vendors(const std::vector<ChildProcess>& children, const LaunchOptions& o) {
  if (o.bin_dir.empty() && o.bin_dir_of.empty()) return;
  std::set<std::string> vendors;
  std::map<std::string, std::string> asked;
  for (const ChildProcess& c : children) {
    auto [it, fresh] = asked.try_emplace(c.argv[0]);
    if (fresh) it->second = program_vendor(c.argv[0]);
    if (!it->second.empty()) vendors.insert(it->second);
  }
  if (vendors.size() < 2) return;
  if (const std::string refusal = mixed_vendor_refusal(o.profile); !refusal.empty())
    throw std::invalid_argument(refusal);
}

/// Collects the exit status of `child` if it has ended.
bool reap(ChildProcess& child, bool block) {
  if (child.pid <= 0 || child.finished) return child.finished;
  int status = 0;
  const pid_t r = waitpid(child.pid, &status, block ? 0 : WNOHANG);
  if (r != child.pid) return false;
  child.finished = true;
  child.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return true;
}

/// SIGTERM to every running child (by its pid), then SIGKILL to any still running after `grace_s`.
void stop_all(std::vector<ChildProcess>& children, double grace_s) {
  for (ChildProcess& c : children)
    if (c.pid > 0 && !c.finished) kill(c.pid, SIGTERM);
  const auto t0 = Clock::now();
  for (;;) {
    bool running = false;
    for (ChildProcess& c : children) running |= c.pid > 0 && !reap(c, false);
    if (!running) return;
    if (seconds_since(t0) > grace_s) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (ChildProcess& c : children)
    if (c.pid > 0 && !c.finished) {
      kill(c.pid, SIGKILL);
      reap(c, true);
    }
}

/// Shows "[launch] tick N/M" on stderr: redrawn on a terminal, every quarter otherwise.
class ProgressLine {
 public:
  ProgressLine() : tty_(isatty(STDERR_FILENO) != 0) {}
  void update(unsigned long done, unsigned long total, double elapsed_s) {
    if (total == 0) return;
    const int quarter = static_cast<int>(4 * done / total);
    const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
    if (tty_) {
      std::fprintf(stderr, "\r[launch] tick %lu/%lu (%3lu %%) %6.0f ticks/s ", done, total, 100 * done / total, rate);
    } else if (quarter != last_quarter_) {
      std::fprintf(stderr, "[launch] tick %lu/%lu (%lu %%) %.0f ticks/s\n", done, total, 100 * done / total, rate);
    }
    last_quarter_ = quarter;
    shown_ = true;
  }
  void finish() {
    if (tty_ && shown_) std::fprintf(stderr, "\n");
  }

 private:
  bool tty_;
  bool shown_ = false;
  int last_quarter_ = -1;
};

void print_summary_table(const nlohmann::json& summary) {
  std::printf("%-12s %-9s %9s %26s %10s\n", "follower", "converged", "t_conv[s]", "final offset (x,y,z) [b]",
              "saved [%]");
  for (const auto& [id, f] : summary["followers"].items()) {
    const auto& off = f["final_offset_b"];
    std::printf("%-12s %-9s %9.2f   (%6.2f, %6.3f, %6.3f) %10.1f\n", id.c_str(),
                f["converged"].get<bool>() ? "yes" : "no", f["t_converge_s"].get<double>(), off[0].get<double>(),
                off[1].get<double>(), off[2].get<double>(), f["drag_reduction_pct"].get<double>());
  }
}

/// The clock's stdout, read through a pipe: copied to a log, its "progress DONE/TICKS" lines shown.
class ClockOutput {
 public:
  ClockOutput(const std::filesystem::path& log, unsigned long total_ticks) : log_(log), total_ticks_(total_ticks) {
    if (pipe(fds_) != 0) throw std::runtime_error("pipe failed");
    fcntl(fds_[0], F_SETFD, FD_CLOEXEC);
    fcntl(fds_[1], F_SETFD, FD_CLOEXEC);  // dup2 in the child clears it on its stdout copy
  }
  ~ClockOutput() {
    close(fds_[0]);
    close(fds_[1]);
  }
  ClockOutput(const ClockOutput&) = delete;
  ClockOutput& operator=(const ClockOutput&) = delete;

  /// The end the clock writes its stdout to.
  [[nodiscard]] int write_end() const noexcept { return fds_[1]; }

  /// Waits up to `timeout_ms` for the clock's output and handles every whole line of it.
  void read(int timeout_ms, Clock::time_point t0) {
    pollfd pfd{fds_[0], POLLIN, 0};
    if (poll(&pfd, 1, timeout_ms) <= 0 || !(pfd.revents & POLLIN)) return;
    char buf[4096];
    const ssize_t n = ::read(fds_[0], buf, sizeof buf);
    if (n > 0) pending_.append(buf, static_cast<std::size_t>(n));
    for (std::size_t nl; (nl = pending_.find('\n')) != std::string::npos; pending_.erase(0, nl + 1)) {
      const std::string line = pending_.substr(0, nl);
      log_ << line << "\n";
      unsigned long a = 0, b = 0;
      if (line == "done") done_ = true;
      if (std::sscanf(line.c_str(), "progress %lu/%lu", &a, &b) == 2) {
        done_ticks_ = a;
        total_ticks_ = b;
        progress_.update(done_ticks_, total_ticks_, seconds_since(t0));
      }
    }
  }

  /// Ends the progress line.
  void finish() { progress_.finish(); }
  /// True once the clock said the run is over (it has published the stop).
  [[nodiscard]] bool done() const noexcept { return done_; }
  /// The ticks done as last reported.
  [[nodiscard]] unsigned long done_ticks() const noexcept { return done_ticks_; }
  /// "tick DONE/TICKS" as last reported.
  [[nodiscard]] std::string ticks_text() const {
    return "tick " + std::to_string(done_ticks_) + "/" + std::to_string(total_ticks_);
  }

 private:
  int fds_[2] = {-1, -1};
  std::ofstream log_;
  ProgressLine progress_;
  std::string pending_;
  unsigned long done_ticks_ = 0;
  unsigned long total_ticks_;
  bool done_ = false;
};

/// Where `program` is in `dir`: an installation's bin/ (or any folder) holding it, or a build
/// folder, whose programs are in services/<folder>/ (service::executable_name).
std::filesystem::path program_folder(const std::filesystem::path& dir, service::Program program) {
  const std::string exe(service::executable_name(program));
  if (std::filesystem::exists(dir / exe)) return dir;
  if (std::filesystem::exists(dir / "services"))
    for (const auto& entry : std::filesystem::directory_iterator(dir / "services"))
      if (std::filesystem::exists(entry.path() / exe)) return entry.path();
  return dir;  // check_plan names the missing program
}

/// A run id: 12 random hex digits (one run in 2^48 would share another's by chance).
std::string random_run_id() {
  std::random_device random;
  const std::uint64_t bits = (static_cast<std::uint64_t>(random()) << 32) ^ random();
  char text[16];
  std::snprintf(text, sizeof text, "%012llx", static_cast<unsigned long long>(bits & 0xffffffffffffULL));
  return text;
}

/// A DDS domain no other upwash-launch on this host is using: each holds an flock on
/// $TMPDIR/upwash-domain-N.lock for its life (the kernel drops it when the launcher dies), so the
/// first free one from a pid-derived start is taken. The run id keeps runs apart even on one
/// domain (--domain given to two runs); this keeps their discovery traffic apart too.
int free_domain() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const int first = static_cast<int>(getpid() % 200);
  for (int i = 0; i < 200; ++i) {
    const int domain = 10 + (first + i) % 200;
    const std::string path = (dir / ("upwash-domain-" + std::to_string(domain) + ".lock")).string();
    const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) return domain;  // fd stays open: held until we exit
    close(fd);
  }
  throw std::runtime_error("no free DDS domain: 200 other upwash-launch runs hold domains 10..209");
}

/// Refuses --late delays below zero; fills in the domain, the absolute scenario path and the
/// run folder's logs/ (created).
LaunchOptions resolve_options(const LaunchOptions& given) {
  LaunchOptions o = given;
  for (const auto& [name, delay] : o.late_s)
    if (!(delay >= 0.0)) throw std::invalid_argument("--late " + name + ": delay must be >= 0");
  if (o.domain_id < 0) o.domain_id = free_domain();
  if (o.run_id.empty()) o.run_id = random_run_id();
  o.scenario_path = std::filesystem::absolute(o.scenario_path).string();
  std::filesystem::create_directories(o.out_dir / "logs");
  // A new run: no process may resume from an earlier run's journals in the same folder.
  std::filesystem::remove_all(o.out_dir / "state");
  std::filesystem::create_directories(o.out_dir / "state");
  return o;
}

/// Refuses a --late or --fault for a process the run does not have, and a program not built.
void check_plan(const std::vector<ChildProcess>& children, const LaunchOptions& o) {
  auto find = [&](const std::string& name) {
    return std::find_if(children.begin(), children.end(), [&](const ChildProcess& c) { return c.name == name; });
  };
  for (const auto& [name, unused] : o.late_s)
    if (find(name) == children.end()) throw std::invalid_argument("--late " + name + ": no such process in this run");
  for (const auto& [name, unused] : o.kill_at)
    if (find(name) == children.end()) throw std::invalid_argument("--kill " + name + ": no such process in this run");
  for (const auto& [name, unused] : o.freeze_at)
    if (find(name) == children.end()) throw std::invalid_argument("--freeze " + name + ": no such process in this run");
  for (const auto& [name, unused] : o.faults) {
    const auto it = find(name);
    if (it == children.end() || it->program != service::Program::uav)
      throw std::invalid_argument("--fault " + name + ": faults are for uav/ID only, ID an aircraft of this run");
  }
  for (const auto& [glob, dir] : o.bin_dir_of)
    if (std::none_of(children.begin(), children.end(),
                     [&](const ChildProcess& c) { return fnmatch(glob.c_str(), c.name.c_str(), 0) == 0; }))
      throw std::invalid_argument("--bin-dir-of " + glob + ": matches no process of this run");
  for (const ChildProcess& c : children)
    if (access(c.argv[0].c_str(), X_OK) != 0)
      throw std::runtime_error(c.argv[0] +
                               ": not found (not built with UPWASH_BUILD_DDS, or an incomplete installation?)");
}

/// How long the run may take: the user's --timeout, else from the scenario's length. Lockstep
/// allows 600 / N ticks/s with N aircraft (200 with the paper's three; the cost of a tick grows
/// about linearly with the aircraft on a loaded 2-core machine), plus a minute for discovery.
double run_timeout_s(const config::Scenario& sc, const LaunchOptions& o) {
  if (o.timeout_s > 0) return o.timeout_s;
  if (sc.clock == config::ClockMode::Wall) return sc.duration_s + 60.0;
  return 60.0 + static_cast<double>(sc.ticks()) * static_cast<double>(sc.members()) / 600.0;
}

/// Starts every child whose delay has passed; the clock's stdout goes to `clock_stdout`.
void start_due(std::vector<ChildProcess>& children, const std::filesystem::path& logs, int clock_stdout, double now_s) {
  for (ChildProcess& c : children)
    if (c.pid < 0 && now_s >= c.start_delay_s)
      start(c, logs / log_name(c.name), c.program == service::Program::clock ? clock_stdout : -1);
}

/// Whether the recovery policy restarts a process that ended with `exit_code`: one killed by a
/// signal or failed at run time (1), not one refused its arguments (2) or fatally failed (3: a
/// full disk, a state it cannot resume), which would only fail again.
bool restartable(const config::RecoveryPolicy& policy, const ChildProcess& c) {
  const bool died = c.exit_code >= 128 || c.exit_code == service::kExitFailure;
  return policy.restart == config::RestartPolicy::OnFailure && died && c.restarts < policy.max_restarts;
}

/// The command line of a restart: the same, without a test's injected --fault (it was injected
/// once), plus --resume.
std::vector<std::string> restart_argv(const std::vector<std::string>& argv) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    if (argv[i] == "--fault" && i + 1 < argv.size()) {
      ++i;
      continue;
    }
    if (argv[i] != "--resume") out.push_back(argv[i]);
  }
  out.push_back("--resume");
  return out;
}

/// Reaps what has ended and restarts what the recovery policy restarts; returns why the run
/// failed ("" if nothing failed) and sets `all_done` when every child has been started and has
/// exited.
std::string check_children(std::vector<ChildProcess>& children, const config::RecoveryPolicy& policy,
                           unsigned long tick, bool run_over, double now_s, bool& all_done) {
  std::string failure;
  all_done = true;
  for (ChildProcess& c : children) {
    if (c.pid < 0) {
      all_done = false;
      continue;
    }
    if (!c.finished && reap(c, false) && c.exit_code != 0) {
      c.deaths.push_back({tick, c.exit_code, now_s});
      std::fprintf(stderr, "[launch] %s (pid %d) %s at tick %lu\n", c.name.c_str(), static_cast<int>(c.pid),
                   describe_status(c.exit_code).c_str(), tick);
      // Once the clock has published the stop, nothing is restarted: the others are exiting, and
      // a restarted clock would wait for them for ever.
      if (!run_over && restartable(policy, c)) {
        const double backoff_s = policy.restart_backoff_s * static_cast<double>(1 << c.restarts);
        ++c.restarts;
        std::fprintf(stderr, "[launch] restarting %s (%d of %d) in %.2f s, resuming from its state\n",
                     c.name.c_str(), c.restarts, policy.max_restarts, backoff_s);
        c.argv = restart_argv(c.argv);
        c.start_delay_s = now_s + backoff_s;
        c.pid = -1;
        c.finished = false;
        all_done = false;
        continue;
      }
    }
    all_done &= c.finished;
    // The clock may go once it has published the stop (its death is still recorded).
    const bool after_its_work = run_over && c.program == service::Program::clock;
    if (c.finished && c.exit_code != 0 && !after_its_work && failure.empty())
      failure = c.name + " (pid " + std::to_string(c.pid) + ") failed: " + describe_status(c.exit_code) +
                (c.restarts > 0 ? " after " + std::to_string(c.restarts) + " restarts" : "");
  }
  return failure;
}

/// The tests' signals (--kill, --freeze): each sent once, to our own child by its pid, at the
/// first progress report at or after its tick.
class TestSignals {
 public:
  explicit TestSignals(const LaunchOptions& o) {
    for (const auto& [name, tick] : o.kill_at) plan_.push_back({name, tick, SIGKILL, 0.0});
    for (const auto& [name, freeze] : o.freeze_at) plan_.push_back({name, freeze.first, SIGSTOP, freeze.second});
  }
  void send_due(std::vector<ChildProcess>& children, unsigned long tick, double now_s) {
    for (Planned& p : plan_) {
      ChildProcess* c = find(children, p.name);
      if (!c || c->pid <= 0 || c->finished) continue;
      if (!p.sent && tick >= p.tick) {
        std::fprintf(stderr, "[launch] test: %s to %s (pid %d) at tick %lu\n", strsignal(p.signal), p.name.c_str(),
                     static_cast<int>(c->pid), tick);
        kill(c->pid, p.signal);
        p.sent = true;
        p.sent_at_s = now_s;
      } else if (p.sent && p.signal == SIGSTOP && !p.continued && now_s >= p.sent_at_s + p.freeze_s) {
        kill(c->pid, SIGCONT);
        p.continued = true;
        std::fprintf(stderr, "[launch] test: SIGCONT to %s (pid %d)\n", p.name.c_str(), static_cast<int>(c->pid));
      }
    }
  }

 private:
  struct Planned {
    std::string name;
    unsigned long tick;
    int signal;
    double freeze_s;
    bool sent = false, continued = false;
    double sent_at_s = 0.0;
  };
  static ChildProcess* find(std::vector<ChildProcess>& children, const std::string& name) {
    for (ChildProcess& c : children)
      if (c.name == name) return &c;
    return nullptr;
  }
  std::vector<Planned> plan_;
};

/// Starts the children as their delays pass and watches them until every one has exited 0, one
/// has failed, a signal came or `timeout_s` passed since `t0`; then stops the rest. Returns ""
/// or why the run failed.
std::string supervise(std::vector<ChildProcess>& children, const LaunchOptions& o, const config::Scenario& sc,
                      double timeout_s, Clock::time_point t0) {
  const std::filesystem::path logs = o.out_dir / "logs";
  ClockOutput clock(logs / "clock.stdout.log", sc.ticks());
  TestSignals test_signals(o);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);
  std::string failure;
  for (;;) {
    start_due(children, logs, clock.write_end(), seconds_since(t0));
    clock.read(100, t0);
    if (!clock.done()) test_signals.send_due(children, clock.done_ticks(), seconds_since(t0));
    bool all_done = false;
    // The run is over once the clock has published the stop; on a host without the clock, once
    // one of its processes has exited 0 (a process does so only at the stop).
    const bool run_over = clock.done() || std::any_of(children.begin(), children.end(), [](const ChildProcess& c) {
                            return c.finished && c.exit_code == 0;
                          });
    failure = check_children(children, sc.recovery, clock.done_ticks(), run_over, seconds_since(t0), all_done);
    if (!failure.empty() || all_done) break;
    if (g_stop_signal) {
      failure = std::string("interrupted by ") + strsignal(g_stop_signal);
      break;
    }
    if (seconds_since(t0) > timeout_s) {
      failure = "timed out after " + std::to_string(static_cast<int>(timeout_s)) + " s at " + clock.ticks_text();
      break;
    }
  }
  clock.finish();
  stop_all(children, 5.0);
  return failure;
}

/// Lockstep: why the run folder is not whole ("" when it is): every per-tick CSV has one row per
/// tick and aircraft (poses) or follower (the others), and ends in a whole row. (Wall-clock runs
/// legitimately lack the samples of ticks whose reply came late.)
std::string folder_not_whole(const std::filesystem::path& dir, const config::Scenario& sc) {
  const std::uint64_t ticks = sc.ticks();
  const std::pair<const char*, std::uint64_t> files[] = {{"poses.csv", ticks * sc.members()},
                                                         {"drag_samples.csv", ticks * sc.followers.size()},
                                                         {"esc_commands.csv", ticks * sc.followers.size()},
                                                         {"esc_state.csv", ticks * sc.followers.size()}};
  for (const auto& [name, rows] : files) {
    std::ifstream in(dir / name, std::ios::binary);
    if (!in) return std::string(name) + " is missing";
    std::uint64_t lines = 0;
    char last = '\n';
    for (char buf[65536]; in.read(buf, sizeof buf) || in.gcount() > 0;) {
      const std::streamsize n = in.gcount();
      lines += static_cast<std::uint64_t>(std::count(buf, buf + n, '\n'));
      last = buf[n - 1];
    }
    if (last != '\n') return std::string(name) + " ends in a torn row";
    if (lines != rows + 1)
      return std::string(name) + " has " + std::to_string(lines > 0 ? lines - 1 : 0) + " rows, the run has " +
             std::to_string(rows);
  }
  return "";
}

/// One child's row of summary.json: its exit, restarts and deaths.
nlohmann::json process_row(const ChildProcess& c) {
  nlohmann::json deaths = nlohmann::json::array();
  for (const Death& d : c.deaths) {
    nlohmann::json death{{"tick", d.tick}, {"at_s", d.at_s}, {"exit_code", d.exit_code}};
    if (d.exit_code >= 128) death["signal"] = strsignal(d.exit_code - 128);
    deaths.push_back(death);
  }
  return {{"name", c.name}, {"pid", c.pid}, {"exit_code", c.exit_code}, {"restarts", c.restarts}, {"deaths", deaths}};
}

/// A host without the recorder: its share's report, host-NAME.json in the run folder (the
/// recorder's host lists every process in summary.json; this adds the exits only this host knows).
int report_host(const std::vector<ChildProcess>& children, const LaunchOptions& o, Clock::time_point t0) {
  nlohmann::json report{{"host", o.host}, {"run_id", o.run_id}, {"domain", o.domain_id}, {"wall_s", seconds_since(t0)}};
  report["processes"] = nlohmann::json::array();
  for (const ChildProcess& c : children) report["processes"].push_back(process_row(c));
  const std::filesystem::path path = o.out_dir / ("host-" + o.host + ".json");
  std::ofstream(path) << report.dump(2) << "\n";
  std::fprintf(stderr, "[launch] host %s done in %.1f s, its %zu processes exited 0 (%s)\n", o.host.c_str(),
               seconds_since(t0), children.size(), path.c_str());
  return 0;
}

/// Adds the launch's own facts (vendor, domain, wall time, every process's exit) to the
/// recorder's summary.json and prints its table; returns the exit code. Across hosts, the
/// processes of the other hosts are listed as their participants announced themselves, with
/// their host (their exits are in their host's host-NAME.json).
int collect(const std::vector<ChildProcess>& children, const LaunchOptions& o, const config::Scenario& sc,
            const std::optional<Deployment>& deployment, Clock::time_point t0) {
  const bool recorder_here = std::any_of(children.begin(), children.end(),
                                         [](const ChildProcess& c) { return c.program == service::Program::recorder; });
  if (!recorder_here) return report_host(children, o, t0);
  const std::filesystem::path summary_path = o.out_dir / "summary.json";
  std::ifstream in(summary_path);
  if (!in) {
    std::fprintf(stderr, "upwash-launch: the recorder wrote no %s\n", summary_path.c_str());
    return 1;
  }
  nlohmann::json summary = nlohmann::json::parse(in);
  if (const std::string why = sc.clock == config::ClockMode::Lockstep ? folder_not_whole(o.out_dir, sc) : "";
      !why.empty()) {
    std::fprintf(stderr, "upwash-launch: the run folder %s is not whole: %s\n", o.out_dir.c_str(), why.c_str());
    return 1;
  }
  // Each process's build as the recorder saw its participant announce it (a mixed run has more
  // than one vendor); the launcher adds what only it knows: exits, restarts, deaths.
  std::map<std::string, nlohmann::json> announced;
  for (const nlohmann::json& p : summary.value("processes", nlohmann::json::array()))
    if (p.contains("vendor")) announced[p.at("name").get<std::string>()] = p;
  std::set<std::string> vendors;
  for (const auto& [name, p] : announced) vendors.insert(p.at("vendor").get<std::string>());
  summary["vendor"] = vendors.size() == 1 ? *vendors.begin() : vendors.empty() ? "unknown" : "mixed";
  summary["domain"] = o.domain_id;
  summary["run_id"] = o.run_id;
  summary["wall_s"] = seconds_since(t0);
  const auto host_of = [&](const std::string& name) -> std::string {
    if (!deployment) return "";
    for (const Host& h : deployment->hosts)
      if (std::find(h.processes.begin(), h.processes.end(), name) != h.processes.end()) return h.name;
    return "";
  };
  const auto with_build = [&](nlohmann::json row) {
    const std::string name = row.at("name").get<std::string>();
    if (const auto it = announced.find(name); it != announced.end())
      for (const char* key : {"vendor", "vendor_version", "git_revision"}) row[key] = it->second.at(key);
    if (deployment) row["host"] = host_of(name);
    return row;
  };
  summary["processes"] = nlohmann::json::array();
  for (const ChildProcess& c : children) summary["processes"].push_back(with_build(process_row(c)));
  if (deployment)
    for (const Host& h : deployment->hosts) {
      if (h.name == o.host) continue;
      for (const std::string& name : h.processes) {
        const auto it = announced.find(name);
        summary["processes"].push_back(
            with_build({{"name", name}, {"pid", it != announced.end() ? it->second.at("pid") : nlohmann::json()}}));
      }
    }
  std::ofstream(summary_path) << summary.dump(2) << "\n";
  std::fprintf(stderr, "[launch] done in %.1f s, every process%s exited 0\n", seconds_since(t0),
               deployment ? " of this host" : "");
  print_summary_table(summary);
  return 0;
}

}  // namespace

unsigned usable_cores() noexcept {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return static_cast<unsigned>(CPU_COUNT(&set));
  return std::thread::hardware_concurrency();  // 0 when unknown
}

int shard_count(const config::Scenario& sc, const LaunchOptions& o) {
  return o.shards == kAutoShards ? service::auto_shards(sc.followers.size(), usable_cores()) : o.shards;
}

std::vector<ChildProcess> plan_processes(const config::Scenario& sc, const LaunchOptions& o) {
  const std::filesystem::path own_bin = o.bin_dir.empty() ? program::program_dir() : o.bin_dir;
  std::vector<ChildProcess> plan;
  for (service::ProcessSpec& p : service::process_table(sc, shard_count(sc, o))) {
    ChildProcess c;
    std::filesystem::path bin = own_bin;
    for (const auto& [glob, dir] : o.bin_dir_of)
      if (fnmatch(glob.c_str(), p.name.c_str(), 0) == 0) {
        bin = program_folder(dir, p.program);
        break;
      }
    c.argv = {(bin / service::executable_name(p.program)).string(), "--scenario", o.scenario_path, "--domain",
              std::to_string(o.domain_id), "--state-dir", (o.out_dir / "state").string(), "--run-id", o.run_id};
    c.argv.insert(c.argv.end(), p.arguments.begin(), p.arguments.end());
    if (p.program == service::Program::recorder) c.argv.insert(c.argv.end(), {"--out", o.out_dir.string()});
    if (auto it = o.faults.find(p.name); it != o.faults.end()) c.argv.insert(c.argv.end(), {"--fault", it->second});
    if (auto it = o.late_s.find(p.name); it != o.late_s.end()) c.start_delay_s = it->second;
    c.name = std::move(p.name);
    c.program = p.program;
    plan.push_back(std::move(c));
  }
  if (o.reverse_order) std::reverse(plan.begin(), plan.end());
  return plan;
}

int run_launch(const LaunchOptions& given) {
  const config::Scenario sc = config::load_scenario(given.scenario_path);  // refuse a bad file before starting anything
  std::optional<Deployment> deployment;
  LaunchOptions with_deployment = given;
  if (!given.deployment.empty()) {
    deployment = load_deployment(given.deployment, sc);
    find_host(*deployment, given.host);  // refuse an unknown host before creating anything
    with_deployment.domain_id = deployment->domain_id;
    with_deployment.run_id = deployment->run_id;
    with_deployment.shards = deployment->shards;
  }
  const LaunchOptions o = resolve_options(with_deployment);
  std::vector<ChildProcess> children = plan_processes(sc, o);
  if (deployment) {
    const Host& self = find_host(*deployment, o.host);
    HostNetwork network{self.address, {}};
    for (const Host& h : deployment->hosts) network.peers.push_back(h.address);
    select_hosts_profiles(network, o.out_dir / "dds");
    std::erase_if(children, [&](const ChildProcess& c) {
      return std::find(self.processes.begin(), self.processes.end(), c.name) == self.processes.end();
    });
    const bool clock_here = std::any_of(children.begin(), children.end(),
                                        [](const ChildProcess& c) { return c.program == service::Program::clock; });
    if (!clock_here && (!o.kill_at.empty() || !o.freeze_at.empty()))
      throw std::invalid_argument("--kill and --freeze act at the clock's progress: give them to the clock's host");
  } else {
    select_dds_profile(o.profile, program::data_dir());
  }
  check_plan(children, o);
  if (!deployment) check_vendors(children, o);  // a deployment's profiles are written above, multicast-free
  std::fprintf(stderr, "[launch] %s: %zu processes (%d wake shards)%s on DDS domain %d (%s), run %s, run folder %s\n",
               sc.name.c_str(), children.size(), shard_count(sc, o),
               deployment ? (" on host " + o.host).c_str() : "", o.domain_id,
               std::string(dds::vendor_name()).c_str(), o.run_id.c_str(), o.out_dir.c_str());

  const auto t0 = Clock::now();
  const std::string failure = supervise(children, o, sc, run_timeout_s(sc, o), t0);
  if (!failure.empty()) {
    std::fprintf(stderr, "upwash-launch: %s; stopped the other processes (logs in %s)\n", failure.c_str(),
                 (o.out_dir / "logs").c_str());
    return g_stop_signal ? 130 : 1;
  }
  return collect(children, o, sc, deployment, t0);
}

}  // namespace upwash::launch
