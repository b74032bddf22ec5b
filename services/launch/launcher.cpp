#include "launcher.hpp"

#include "upwash/dds/participant.hpp"
#include "upwash/program/paths.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <poll.h>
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
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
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
  std::printf("%-12s %-9s %9s %26s %10s\n", "follower", "converged", "t_conv[s]", "final offset (x,y,z) [b]", "saved [%]");
  for (const auto& [id, f] : summary["followers"].items()) {
    const auto& off = f["final_offset_b"];
    std::printf("%-12s %-9s %9.2f   (%6.2f, %6.3f, %6.3f) %10.1f\n", id.c_str(), f["converged"].get<bool>() ? "yes" : "no",
                f["t_converge_s"].get<double>(), off[0].get<double>(), off[1].get<double>(), off[2].get<double>(),
                f["drag_reduction_pct"].get<double>());
  }
}

}  // namespace

std::vector<ChildProcess> plan_processes(const config::Scenario& sc, const LaunchOptions& o) {
  const std::filesystem::path bin = o.bin_dir.empty() ? program::program_dir() : o.bin_dir;
  const std::string domain = std::to_string(o.domain_id), shards = std::to_string(o.shards);
  auto base = [&](const char* name) {
    return std::vector<std::string>{(bin / name).string(), "--scenario", o.scenario_path, "--domain", domain};
  };
  std::vector<ChildProcess> plan;
  auto add = [&](std::string name, std::vector<std::string> argv) {
    ChildProcess c;
    c.name = std::move(name);
    c.argv = std::move(argv);
    plan.push_back(std::move(c));
  };
  std::vector<std::string> recorder = base("upwash-recorder");
  recorder.insert(recorder.end(), {"--out", o.out_dir.string()});
  add("recorder", recorder);
  for (int i = 0; i < o.shards; ++i) {
    std::vector<std::string> wake = base("upwash-wake");
    wake.insert(wake.end(), {"--shard", std::to_string(i), "--shards", shards});
    add("wake/" + std::to_string(i), wake);
  }
  for (const config::FollowerSpec& f : sc.followers) {
    std::vector<std::string> esc = base("upwash-esc");
    esc.insert(esc.end(), {"--id", f.id});
    add("esc/" + f.id, esc);
  }
  std::vector<std::string> ids{sc.leader.id};
  for (const config::FollowerSpec& f : sc.followers) ids.push_back(f.id);
  for (const std::string& id : ids) {
    std::vector<std::string> uav = base("upwash-uav");
    uav.insert(uav.end(), {"--id", id});
    if (auto it = o.faults.find("uav/" + id); it != o.faults.end()) uav.insert(uav.end(), {"--fault", it->second});
    add("uav/" + id, uav);
  }
  std::vector<std::string> clock = base("upwash-clock");
  clock.insert(clock.end(), {"--shards", shards});
  add("clock", clock);
  if (o.reverse_order) std::reverse(plan.begin(), plan.end());
  for (ChildProcess& c : plan)
    if (auto it = o.late_s.find(c.name); it != o.late_s.end()) c.start_delay_s = it->second;
  return plan;
}

int run_launch(const LaunchOptions& given) {
  LaunchOptions o = given;
  const config::Scenario sc = config::load_scenario(o.scenario_path);  // refuse a bad file before starting anything
  for (const auto& [name, delay] : o.late_s)
    if (!(delay >= 0.0)) throw std::invalid_argument("--late " + name + ": delay must be >= 0");
  if (o.domain_id < 0) o.domain_id = 10 + static_cast<int>(getpid() % 200);
  o.scenario_path = std::filesystem::absolute(o.scenario_path).string();
  std::filesystem::create_directories(o.out_dir / "logs");

  // Every process gets the loopback-only profile unless the user chose one (DDS-NOTES: default
  // discovery multicasts on every interface).
  const std::string variable(dds::vendor_profile_variable());
  if (o.profile == "none") {
    unsetenv(variable.c_str());
  } else if (!o.profile.empty()) {
    setenv(variable.c_str(), dds::vendor_profile_value(std::filesystem::absolute(o.profile).string()).c_str(), 1);
  } else if (std::getenv(variable.c_str()) == nullptr) {
    const std::filesystem::path shipped = program::data_path("dds/" + std::string(dds::vendor_name()) + "-loopback.xml");
    setenv(variable.c_str(), dds::vendor_profile_value(shipped.string()).c_str(), 1);
  }

  std::vector<ChildProcess> children = plan_processes(sc, o);
  for (const auto& [name, unused] : o.late_s) {
    bool known = false;
    for (const ChildProcess& c : children) known |= c.name == name;
    if (!known) throw std::invalid_argument("--late " + name + ": no such process in this run");
  }
  for (const auto& [name, unused] : o.faults)
    if (name.rfind("uav/", 0) != 0) throw std::invalid_argument("--fault " + name + ": faults are for uav/ID only");
  for (const ChildProcess& c : children)
    if (access(c.argv[0].c_str(), X_OK) != 0)
      throw std::runtime_error(c.argv[0] + ": not found (not built with UPWASH_BUILD_DDS, or an incomplete installation?)");

  const double timeout_s = o.timeout_s > 0 ? o.timeout_s
                           : sc.clock == config::ClockMode::Wall ? sc.duration_s + 60.0
                                                                  : 60.0 + static_cast<double>(sc.ticks()) / 200.0;
  std::fprintf(stderr, "[launch] %s: %zu processes on DDS domain %d (%s), run folder %s\n", sc.name.c_str(),
               children.size(), o.domain_id, std::string(dds::vendor_name()).c_str(), o.out_dir.c_str());

  int clock_pipe[2] = {-1, -1};
  if (pipe(clock_pipe) != 0) throw std::runtime_error("pipe failed");
  fcntl(clock_pipe[0], F_SETFD, FD_CLOEXEC);
  fcntl(clock_pipe[1], F_SETFD, FD_CLOEXEC);  // dup2 in the child clears it on its stdout copy
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGPIPE, SIG_IGN);

  const auto t0 = Clock::now();
  std::ofstream clock_log(o.out_dir / "logs" / "clock.stdout.log");
  ProgressLine progress;
  std::string pending;
  std::string failure;
  unsigned long done_ticks = 0, total_ticks = sc.ticks();
  for (;;) {
    const double now_s = seconds_since(t0);
    for (ChildProcess& c : children)
      if (c.pid < 0 && now_s >= c.start_delay_s)
        start(c, o.out_dir / "logs" / log_name(c.name), c.name == "clock" ? clock_pipe[1] : -1);

    pollfd pfd{clock_pipe[0], POLLIN, 0};
    if (poll(&pfd, 1, 100) > 0 && (pfd.revents & POLLIN)) {
      char buf[4096];
      const ssize_t n = read(clock_pipe[0], buf, sizeof buf);
      if (n > 0) pending.append(buf, static_cast<std::size_t>(n));
      for (std::size_t nl; (nl = pending.find('\n')) != std::string::npos; pending.erase(0, nl + 1)) {
        const std::string line = pending.substr(0, nl);
        clock_log << line << "\n";
        unsigned long a = 0, b = 0;
        if (std::sscanf(line.c_str(), "progress %lu/%lu", &a, &b) == 2) {
          done_ticks = a;
          total_ticks = b;
          progress.update(done_ticks, total_ticks, seconds_since(t0));
        }
      }
    }
    bool all_done = true;
    for (ChildProcess& c : children) {
      if (c.pid < 0) {
        all_done = false;
        continue;
      }
      reap(c, false);
      all_done &= c.finished;
      if (c.finished && c.exit_code != 0 && failure.empty())
        failure = c.name + " (pid " + std::to_string(c.pid) + ") failed: " + describe_status(c.exit_code);
    }
    if (!failure.empty() || all_done) break;
    if (g_stop_signal) {
      failure = std::string("interrupted by ") + strsignal(g_stop_signal);
      break;
    }
    if (seconds_since(t0) > timeout_s) {
      failure = "timed out after " + std::to_string(static_cast<int>(timeout_s)) + " s at tick " +
                std::to_string(done_ticks) + "/" + std::to_string(total_ticks);
      break;
    }
  }
  progress.finish();
  stop_all(children, 5.0);
  close(clock_pipe[0]);
  close(clock_pipe[1]);

  if (!failure.empty()) {
    std::fprintf(stderr, "upwash-launch: %s; stopped the other processes (logs in %s)\n", failure.c_str(),
                 (o.out_dir / "logs").c_str());
    return g_stop_signal ? 130 : 1;
  }
  const std::filesystem::path summary_path = o.out_dir / "summary.json";
  std::ifstream in(summary_path);
  if (!in) {
    std::fprintf(stderr, "upwash-launch: the recorder wrote no %s\n", summary_path.c_str());
    return 1;
  }
  nlohmann::json summary = nlohmann::json::parse(in);
  summary["vendor"] = std::string(dds::vendor_name());
  summary["domain"] = o.domain_id;
  summary["wall_s"] = seconds_since(t0);
  summary["processes"] = nlohmann::json::array();
  for (const ChildProcess& c : children)
    summary["processes"].push_back({{"name", c.name}, {"pid", c.pid}, {"exit_code", c.exit_code}});
  std::ofstream(summary_path) << summary.dump(2) << "\n";
  std::fprintf(stderr, "[launch] done in %.1f s, every process exited 0\n", seconds_since(t0));
  print_summary_table(summary);
  return 0;
}

}  // namespace upwash::launch
