// upwash-dds-bench: how fast the formation's DDS services are, measured in one run on this
// machine with the vendor the build uses, each figure beside a raw DDS ping-pong of the same
// messages. `--json` prints one JSON object (see --help and tests/bench/dds/README.md).
//
// Every measurement runs on a DDS domain of its own; every process runs inside the caller's
// private network namespace (tests/netns-run; run-dds-bench does it) and is stopped by its pid.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "peer_protocol.hpp"
#include "process.hpp"
#include "profile.hpp"
#include "timing.hpp"
#include "upwash/config/scenario.hpp"
#include "upwash/dds/participant.hpp"
#include "upwash/program/paths.hpp"
#include "upwash/service/names.hpp"

namespace {

using namespace upwash;
using namespace upwash::bench;
using nlohmann::json;
namespace fs = std::filesystem;
using std::chrono::milliseconds;

/// Every measurement, by the name --only takes.
const std::vector<std::string> kMeasurements{"raw_rtt", "rtt", "raw_rps", "rps", "lockstep"};

struct Options {
  bool json_output = false;
  std::uint64_t round_trips = 20'000;
  double warmup_s = 1.0;
  double seconds = 3.0;
  std::vector<int> rps_followers{8, 64};
  int client_processes = 8;
  std::string formation = "abreast";
  int domain = 120;
  std::string scenario = UPWASH_BENCH_SOURCE_DIR "/deploy/scenarios/paper-3uav.yaml";
  std::string lockstep_scenario = UPWASH_BENCH_SOURCE_DIR "/deploy/scenarios/paper-3uav.yaml";
  double lockstep_timeout_s = 300.0;
  std::vector<std::string> only = kMeasurements;
  std::string bin_dir = UPWASH_BENCH_BUILD_DIR;
  std::string wake;
  std::string peer = UPWASH_BENCH_PEER;
  std::string profile;
  std::string temp_dir;
  bool keep_temp = false;
  int resend_ms = 200;
  double ready_timeout_s = 60.0;
};

/// A measurement that could not be made; the others still are.
class MeasurementError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// XCDR1 size [bytes] of a DragRequest / DragReply with a follower id of `id_chars`
/// characters: 4-byte encapsulation, the string (length, characters, NUL), padding
/// to the 8-byte alignment of what follows.
std::size_t cdr_size(std::size_t id_chars, std::size_t fixed_bytes) {
  const std::size_t string_bytes = 4 + id_chars + 1;
  return 4 + (string_bytes + 7) / 8 * 8 + fixed_bytes;
}
constexpr std::size_t kDragRequestFixedBytes = 6 * 8;        // tick, request_id, x, y, z, yaw
constexpr std::size_t kDragReplyFixedBytes = 4 * 8 + 2 * 4;  // tick, request_id, dCL, dCD, status, shard

std::string join(const std::vector<std::string>& items, const char* separator = ",") {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

/// What every measurement shares: options, paths, a scratch folder, the next domain id.
class Context {
 public:
  explicit Context(const Options& options) : options_(options) {
    std::string pattern =
        (options.temp_dir.empty() ? fs::temp_directory_path().string() : options.temp_dir) + "/upwash-dds-bench.XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot make a folder under " + pattern);
    dir_ = pattern;
  }
  ~Context() {
    std::error_code ignored;
    if (!options_.keep_temp) fs::remove_all(dir_, ignored);
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  [[nodiscard]] const Options& options() const { return options_; }
  [[nodiscard]] const fs::path& dir() const { return dir_; }
  /// A DDS domain id no earlier measurement of this run used.
  int next_domain() {
    const int domain = options_.domain + used_domains_++;
    if (domain > dds::kMaxDomainId) throw MeasurementError("out of DDS domain ids (lower --domain)");
    return domain;
  }
  /// build/services/FOLDER/NAME, or the path a flag gave.
  /// The program `name` of the build (the programs are linked beside upwash-launch), or --wake's.
  [[nodiscard]] std::string program(const std::string& name) const {
    if (name == "upwash-wake" && !options_.wake.empty()) return options_.wake;
    return (fs::path(options_.bin_dir) / "services" / "launch" / name).string();
  }
  /// A log file for one process of one measurement.
  [[nodiscard]] std::string log_path(const std::string& measurement, std::string process) const {
    std::replace(process.begin(), process.end(), '/', '_');
    fs::create_directories(dir_ / "logs" / measurement);
    return (dir_ / "logs" / measurement / (process + ".log")).string();
  }

 private:
  const Options& options_;
  fs::path dir_;
  int used_domains_ = 0;
};

void require_executable(const std::string& path) {
  if (access(path.c_str(), X_OK) != 0) throw MeasurementError(path + ": not built");
}

/// Writes `base` with its followers replaced by `followers` generated ones (0: its first follower
/// only) and a duration long enough for any measurement, validates it by reading it back, returns
/// its path. One follower only, because upwash-wake answers nothing beyond 64 ticks past its
/// slowest follower's, so every follower of the scenario must ask.
std::string write_scenario(const Context& ctx, const std::string& base_path, int followers,
                           const std::string& formation, const std::string& file_name) {
  config::Scenario sc = config::load_scenario(base_path);
  sc.duration_s = std::max(sc.duration_s, 3600.0);  // the wake drops ticks past the scenario's end
  if (followers == 0) {
    sc.followers.resize(1);
  } else {
    const config::FollowerSpec prototype = sc.followers.front();
    const double b = sc.span_m();
    const int per_side = (followers + 1) / 2;
    sc.followers.clear();
    for (int j = 0; j < followers; ++j) {
      // Alternating sides; "abreast": all at x = -3b (each behind the leader only, one wake per
      // request); "v": one rank of two every 3b further back (behind every rank ahead).
      const double side = j % 2 == 0 ? 1.0 : -1.0;
      const int rank = j / 2;
      const double x_b = formation == "v" ? -3.0 * (rank + 1) : -3.0;
      const double y_b = 0.9 + 3.0 * rank / std::max(1, per_side - 1);
      config::FollowerSpec f = prototype;
      f.id = "follower" + std::to_string(j + 1);
      f.start_m = Eigen::Vector3d(x_b * b, side * y_b * b, 0.24 * b);
      f.envelope = config::default_envelope(f.start_m, b);
      sc.followers.push_back(f);
    }
    sc.name = "bench-" + std::to_string(followers) + "-" + formation;
  }
  const std::string path = (ctx.dir() / file_name).string();
  std::ofstream(path) << config::to_yaml(sc);
  config::load_scenario(path);  // throws if what was written is not a valid scenario
  return path;
}

json summary_json(const LatencySummary& s) {
  return {{"samples", s.samples}, {"p50_us", s.p50_us}, {"p90_us", s.p90_us},
          {"p99_us", s.p99_us},   {"max_us", s.max_us}, {"mean_us", s.mean_us}};
}

/// One request/reply measurement: which server, who asks, for how long.
struct RequestReplySetup {
  std::string label;  ///< "raw_rtt", "rtt", "raw_rps_8", "rps_64", ...
  bool raw = false;   ///< the echo peer instead of upwash-wake
  std::string scenario_path;
  std::vector<std::string> askers;         ///< followers that ask
  std::vector<std::string> idle_aircraft;  ///< posed (by client 0) but not asking: the leader, ...
  int client_processes = 1;
  std::uint64_t max_samples = 0;  ///< stop after this many round trips; 0: after --seconds
};

/// Starts the server and the clients, lets them warm up, records a window, stops them all.
json measure_request_reply(Context& ctx, const RequestReplySetup& setup) {
  const Options& o = ctx.options();
  const int domain = ctx.next_domain();
  const std::string d = std::to_string(domain);
  json result = {{"domain", domain},
                 {"server", setup.raw ? "echo" : "upwash-wake"},
                 {"followers", setup.askers.size()},
                 {"load_1m_before", load_average()[0]}};

  ProcessOptions server;
  server.name = setup.raw ? "echo" : "wake/0";
  if (setup.raw) {
    server.program = o.peer;
    server.args = {"echo", "--domain", d};
  } else {
    server.program = ctx.program("upwash-wake");
    server.args = {"--scenario", setup.scenario_path, "--domain", d, "--shard", "0", "--shards", "1"};
  }
  require_executable(server.program);
  require_executable(o.peer);
  server.log_path = ctx.log_path(setup.label, server.name);
  Process server_process(server);
  // upwash-wake answers only once each reply writer has matched two readers: the follower's and
  // the recorder's. This process is the recorder's reader (every reply partition, taken, dropped).
  std::optional<Process> reply_sink;
  if (!setup.raw) {
    ProcessOptions sink;
    sink.name = "reply-sink";
    sink.program = o.peer;
    sink.args = {"sink", "--domain", d};
    sink.log_path = ctx.log_path(setup.label, sink.name);
    reply_sink.emplace(sink);
  }

  const int processes = std::clamp<int>(setup.client_processes, 1, static_cast<int>(setup.askers.size()));
  std::vector<std::unique_ptr<Process>> clients;
  for (int p = 0; p < processes; ++p) {
    const auto first = setup.askers.size() * p / processes, last = setup.askers.size() * (p + 1) / processes;
    const std::vector<std::string> asks(setup.askers.begin() + first, setup.askers.begin() + last);
    std::vector<std::string> poses;
    if (!setup.raw) {
      poses = asks;
      if (p == 0) poses.insert(poses.end(), setup.idle_aircraft.begin(), setup.idle_aircraft.end());
    }
    ProcessOptions client;
    client.name = "client-" + std::to_string(p);
    client.program = o.peer;
    client.args = {"client",
                   "--domain",
                   d,
                   "--ask",
                   join(asks),
                   "--scenario",
                   setup.scenario_path,
                   "--name",
                   "bench/client-" + std::to_string(p),
                   "--resend-ms",
                   std::to_string(o.resend_ms)};
    if (!poses.empty()) client.args.insert(client.args.end(), {"--pose", join(poses)});
    client.log_path = ctx.log_path(setup.label, client.name);
    client.pipe_stdin = client.pipe_stdout = true;
    clients.push_back(std::make_unique<Process>(client));
  }
  const auto fail = [&](const std::string& what, const Process& process) {
    const std::optional<int> server_exit = server_process.poll_exit();
    throw MeasurementError(setup.label + ": " + what + " (" + process.name() + " log: " + process.log_tail() + ")" +
                           (server_exit ? "; server exited with " + std::to_string(*server_exit) : ""));
  };

  const std::int64_t ready_by_ns = monotonic_now_ns() + s_to_ns(o.ready_timeout_s);
  for (auto& client : clients) {
    const std::int64_t left_ns = std::max<std::int64_t>(ready_by_ns - monotonic_now_ns(), 0);
    const std::optional<std::string> line = client->read_line(milliseconds{left_ns / 1'000'000});
    if (!line || *line != protocol::kReady)
      fail("no first reply within " + std::to_string(o.ready_timeout_s) + " s", *client);
  }
  const std::int64_t from_ns = monotonic_now_ns() + s_to_ns(o.warmup_s);
  const std::int64_t until_ns = from_ns + s_to_ns(setup.max_samples > 0 ? 120.0 : o.seconds);
  const std::string go = std::string(protocol::kGo) + " " + std::to_string(from_ns) + " " + std::to_string(until_ns) +
                         " " + std::to_string(setup.max_samples);
  for (auto& client : clients) client->send_line(go);

  // Who uses the CPU during the window: read at its start and when the first result comes.
  struct CpuReading {
    std::int64_t at_ns = 0;
    MachineCpu machine;
    double server_s = 0.0, clients_s = 0.0, sink_s = 0.0;
  };
  const auto read_cpu = [&] {
    CpuReading r{monotonic_now_ns(), machine_cpu(), server_process.cpu_s(), 0.0,
                 reply_sink ? reply_sink->cpu_s() : 0.0};
    for (auto& client : clients) r.clients_s += client->cpu_s();
    return r;
  };
  std::this_thread::sleep_for(std::chrono::nanoseconds{std::max<std::int64_t>(from_ns - monotonic_now_ns(), 0)});
  const CpuReading cpu_start = read_cpu();
  CpuReading cpu_end;

  std::vector<std::int64_t> rtt_ns, request_rtt_ns;
  std::uint64_t replies_in_window = 0, resends = 0, stale = 0, bad_status = 0;
  std::int64_t stopped_ns = 0;
  for (auto& client : clients) {
    const std::int64_t left_ns = until_ns - monotonic_now_ns() + s_to_ns(30.0);
    const std::optional<std::string> line =
        client->read_line(milliseconds{std::max<std::int64_t>(left_ns, 0) / 1'000'000});
    const std::string prefix = std::string(protocol::kResult) + " ";
    if (!line || line->rfind(prefix, 0) != 0) fail("no result", *client);
    if (cpu_end.at_ns == 0) cpu_end = read_cpu();
    const json r = json::parse(line->substr(prefix.size()));
    const auto& rtts = r.at("rtt_ns").get_ref<const json::array_t&>();
    for (const json& v : rtts) rtt_ns.push_back(v.get<std::int64_t>());
    for (const json& v : r.at("request_rtt_ns")) request_rtt_ns.push_back(v.get<std::int64_t>());
    replies_in_window += r.at("replies_in_window").get<std::uint64_t>();
    resends += r.at("resends").get<std::uint64_t>();
    stale += r.at("stale_replies").get<std::uint64_t>();
    bad_status += r.at("bad_status").get<std::uint64_t>();
    stopped_ns = std::max(stopped_ns, r.at("stopped_ns").get<std::int64_t>());
  }
  for (auto& client : clients) {
    client->close_stdin();
    if (!client->wait_exit(milliseconds{5000})) client->stop();
  }
  const int server_exit = server_process.stop();
  if (reply_sink) reply_sink->stop();
  const double window_s = static_cast<double>(std::min(until_ns, stopped_ns) - from_ns) / 1e9;
  result["client_processes"] = processes;
  result["rtt"] = summary_json(summarize(rtt_ns));
  result["rtt_from_request"] = summary_json(summarize(request_rtt_ns));
  result["window_s"] = window_s;
  result["replies_per_s"] = window_s > 0 ? static_cast<double>(replies_in_window) / window_s : 0.0;
  const double cpu_window_s = static_cast<double>(cpu_end.at_ns - cpu_start.at_ns) / 1e9;
  const auto cores = [&](double used_s) { return cpu_window_s > 0 ? used_s / cpu_window_s : 0.0; };
  const double ours_cores = cores(cpu_end.server_s - cpu_start.server_s) +
                            cores(cpu_end.clients_s - cpu_start.clients_s) + cores(cpu_end.sink_s - cpu_start.sink_s);
  const double machine_busy = busy_fraction(cpu_start.machine, cpu_end.machine);
  result["cpu"] = {{"server_cores", cores(cpu_end.server_s - cpu_start.server_s)},
                   {"clients_cores", cores(cpu_end.clients_s - cpu_start.clients_s)},
                   {"reply_sink_cores", cores(cpu_end.sink_s - cpu_start.sink_s)},
                   {"machine_busy", machine_busy},
                   {"others_cores", std::max(0.0, machine_busy * cpu_count() - ours_cores)},
                   {"steal", steal_fraction(cpu_start.machine, cpu_end.machine)},
                   {"server_cpu_us_per_reply", replies_in_window > 0 ? (cpu_end.server_s - cpu_start.server_s) * 1e6 /
                                                                           static_cast<double>(replies_in_window)
                                                                     : 0.0}};
  result["resends"] = resends;
  result["stale_replies"] = stale;
  result["bad_status"] = bad_status;
  result["server_exit_code"] = server_exit;
  result["load_1m_after"] = load_average()[0];
  if (bad_status > 0)
    throw MeasurementError(setup.label + ": " + std::to_string(bad_status) + " replies with an error status");
  return result;
}

/// The lockstep run of a scenario with all its processes (docs/PROTOCOL.md), started here as
/// upwash-launch would; ticks per second from the clock's "progress TICK/TICKS" lines.
json measure_lockstep(Context& ctx) {
  const Options& o = ctx.options();
  const config::Scenario sc = config::load_scenario(o.lockstep_scenario);
  const int domain = ctx.next_domain();
  const std::string d = std::to_string(domain);
  const fs::path out = ctx.dir() / "lockstep-run";
  json result = {{"domain", domain},
                 {"scenario", o.lockstep_scenario},
                 {"ticks", sc.ticks()},
                 {"load_1m_before", load_average()[0]}};

  // The processes as upwash-launch starts them (service::process_table), one wake shard.
  std::vector<ProcessOptions> plan;
  for (const service::ProcessSpec& spec : service::process_table(sc, 1)) {
    ProcessOptions p;
    p.name = spec.name;
    p.program = ctx.program(std::string(service::executable_name(spec.program)));
    p.args = {"--scenario", o.lockstep_scenario, "--domain", d};
    p.args.insert(p.args.end(), spec.arguments.begin(), spec.arguments.end());
    if (spec.program == service::Program::recorder) p.args.insert(p.args.end(), {"--out", out.string()});
    require_executable(p.program);
    plan.push_back(std::move(p));
  }
  plan.back().pipe_stdout = true;

  const std::int64_t start_ns = monotonic_now_ns();
  const MachineCpu machine_start = machine_cpu();
  std::vector<std::unique_ptr<Process>> processes;
  for (ProcessOptions& p : plan) {
    p.log_path = ctx.log_path("lockstep", p.name);
    processes.push_back(std::make_unique<Process>(p));
  }
  Process& clock = *processes.back();
  const std::vector<Process::TimedLine> lines =
      clock.read_lines_until_eof(milliseconds{static_cast<std::int64_t>(o.lockstep_timeout_s * 1000)});
  struct ProgressPoint {
    std::int64_t arrival_ns;
    unsigned long done;
  };
  std::vector<ProgressPoint> progress;
  for (const Process::TimedLine& line : lines) {
    unsigned long done = 0, total = 0;
    if (std::sscanf(line.text.c_str(), "progress %lu/%lu", &done, &total) == 2)
      progress.push_back({line.arrival_ns, done});
  }
  const std::int64_t clock_done_ns = monotonic_now_ns();
  const MachineCpu machine_end = machine_cpu();

  // After the clock's "done" every process exits by itself (RunControl stop); if the clock
  // never got there, stop them all now.
  const bool clock_finished = clock.wait_exit(milliseconds{5'000}).has_value();
  const std::int64_t exit_by_ns = monotonic_now_ns() + (clock_finished ? s_to_ns(15.0) : 0);
  json exits = json::array();
  bool all_zero = true;
  double cpu_total_s = 0.0;
  for (auto& p : processes) {
    const std::int64_t left_ns = std::max<std::int64_t>(exit_by_ns - monotonic_now_ns(), 0);
    std::optional<int> code = p->wait_exit(milliseconds{left_ns / 1'000'000});
    const bool stopped_by_bench = !code;
    if (!code) code = p->stop();
    all_zero &= *code == 0 && !stopped_by_bench;
    exits.push_back({{"name", p->name()},
                     {"pid", p->pid()},
                     {"exit_code", *code},
                     {"stopped_by_bench", stopped_by_bench},
                     {"cpu_s", p->cpu_s()}});
    cpu_total_s += p->cpu_s();
  }
  const double run_wall_s = static_cast<double>(clock_done_ns - start_ns) / 1e9;
  const double machine_busy = busy_fraction(machine_start, machine_end);
  result["cpu"] = {{"processes_cores", cpu_total_s / run_wall_s},
                   {"cpu_us_per_tick", cpu_total_s * 1e6 / static_cast<double>(sc.ticks())},
                   {"machine_busy", machine_busy},
                   {"others_cores", std::max(0.0, machine_busy * cpu_count() - cpu_total_s / run_wall_s)},
                   {"steal", steal_fraction(machine_start, machine_end)}};
  result["processes"] = exits;
  result["process_count"] = processes.size();
  result["wall_s"] = run_wall_s;
  result["load_1m_after"] = load_average()[0];
  const bool completed = !progress.empty() && progress.back().done == sc.ticks();
  result["completed"] = completed && all_zero;
  if (progress.size() >= 2 && progress.back().arrival_ns > progress.front().arrival_ns) {
    // Between the first and the last progress line: ticking only, no start-up or discovery.
    const double ticks = static_cast<double>(progress.back().done - progress.front().done);
    result["ticks_per_s"] =
        ticks / (static_cast<double>(progress.back().arrival_ns - progress.front().arrival_ns) / 1e9);
    result["progress_lines"] = progress.size();
  }
  if (completed) result["ticks_per_s_whole_run"] = static_cast<double>(sc.ticks()) / run_wall_s;
  if (!completed || !all_zero)
    throw MeasurementError("lockstep: the run did not finish cleanly (" + exits.dump() +
                           "); clock log: " + clock.log_tail());
  if (!result.contains("ticks_per_s")) result["ticks_per_s"] = result["ticks_per_s_whole_run"];
  return result;
}

/// The vendor profile every process gets (launch::select_dds_profile set it), or the vendor defaults.
std::string profile_in_use() {
  const char* value = std::getenv(std::string(dds::vendor_profile_variable()).c_str());
  return value != nullptr ? value : "vendor defaults (--profile none, inside a private network namespace)";
}

bool selected(const Options& o, const std::string& name) {
  return std::find(o.only.begin(), o.only.end(), name) != o.only.end();
}

/// Runs the selected measurements; the JSON report.
json run_all(const Options& o) {
  Context ctx(o);
  const config::Scenario sc = config::load_scenario(o.scenario);
  const std::string asker = sc.followers.front().id;
  const std::vector<std::string> idle{sc.leaders.front().id};

  // How quiet the machine is before anything starts (the load average lags by a minute).
  const MachineCpu quiet_start = machine_cpu();
  std::this_thread::sleep_for(std::chrono::seconds{2});
  const double busy_before = busy_fraction(quiet_start, machine_cpu());
  const auto load = load_average();
  json report = {{"vendor", std::string(dds::vendor_name())},
                 {"machine_busy_before", busy_before},
                 {"profile", profile_in_use()},
                 {"cpus", cpu_count()},
                 {"load_avg_start", {load[0], load[1], load[2]}},
                 {"request_bytes", cdr_size(asker.size(), kDragRequestFixedBytes)},
                 {"reply_bytes", cdr_size(asker.size(), kDragReplyFixedBytes)},
                 {"round_trips", o.round_trips},
                 {"warmup_s", o.warmup_s},
                 {"rps_window_s", o.seconds},
                 {"formation", o.formation}};
  json measurements = json::object();
  json errors = json::array();
  const auto attempt = [&](const std::string& label, auto&& measure) {
    if (stop_requested()) return;
    std::fprintf(stderr, "[dds-bench] %s ...\n", label.c_str());
    try {
      measurements[label] = measure();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "[dds-bench] %s failed: %s\n", label.c_str(), e.what());
      errors.push_back(label + ": " + e.what());
    }
  };
  const auto rtt_scenario = [&] { return write_scenario(ctx, o.scenario, 0, o.formation, "rtt-scenario.yaml"); };

  for (const bool raw : {true, false}) {
    const std::string label = raw ? "raw_rtt" : "rtt";
    if (!selected(o, label)) continue;
    attempt(label, [&] {
      return measure_request_reply(ctx, {.label = label,
                                         .raw = raw,
                                         .scenario_path = rtt_scenario(),
                                         .askers = {asker},
                                         .idle_aircraft = idle,
                                         .client_processes = 1,
                                         .max_samples = o.round_trips});
    });
  }
  for (const int n : o.rps_followers) {
    for (const bool raw : {true, false}) {
      const std::string label = std::string(raw ? "raw_rps_" : "rps_") + std::to_string(n);
      if (!selected(o, raw ? "raw_rps" : "rps")) continue;
      attempt(label, [&] {
        const std::string path = write_scenario(ctx, o.scenario, n, o.formation, "rps-" + std::to_string(n) + ".yaml");
        const config::Scenario generated = config::load_scenario(path);
        std::vector<std::string> askers;
        for (const config::FollowerSpec& f : generated.followers) askers.push_back(f.id);
        return measure_request_reply(ctx, {.label = label,
                                           .raw = raw,
                                           .scenario_path = path,
                                           .askers = askers,
                                           .idle_aircraft = {generated.leaders.front().id},
                                           .client_processes = o.client_processes});
      });
    }
  }
  if (selected(o, "lockstep")) attempt("lockstep", [&] { return measure_lockstep(ctx); });

  // The headline figures (null where a measurement failed or was not selected).
  const auto figure = [&](const std::string& label, const char* key, const char* field = nullptr) -> json {
    if (!measurements.contains(label)) return nullptr;
    const json& m = measurements[label];
    return field ? m[key][field] : m[key];
  };
  report["rtt_p50_us"] = figure("rtt", "rtt", "p50_us");
  report["rtt_p99_us"] = figure("rtt", "rtt", "p99_us");
  report["raw_rtt_p50_us"] = figure("raw_rtt", "rtt", "p50_us");
  report["raw_rtt_p99_us"] = figure("raw_rtt", "rtt", "p99_us");
  report["rtt_from_request_p50_us"] = figure("rtt", "rtt_from_request", "p50_us");
  report["rtt_from_request_p99_us"] = figure("rtt", "rtt_from_request", "p99_us");
  for (const int n : o.rps_followers) {
    report["rps_" + std::to_string(n)] = figure("rps_" + std::to_string(n), "replies_per_s");
    report["raw_rps_" + std::to_string(n)] = figure("raw_rps_" + std::to_string(n), "replies_per_s");
  }
  report["lockstep_ticks_per_s"] = figure("lockstep", "ticks_per_s");
  json targets = json::object();
  if (report["rtt_p99_us"].is_number() && report["raw_rtt_p99_us"].is_number()) {
    const double ratio = report["rtt_p99_us"].get<double>() / report["raw_rtt_p99_us"].get<double>();
    report["rtt_p99_over_raw"] = ratio;
    targets["rtt_p99_within_1.5x_raw"] = ratio <= 1.5;
  }
  if (report["lockstep_ticks_per_s"].is_number())
    targets["lockstep_at_least_2000_ticks_per_s"] = report["lockstep_ticks_per_s"].get<double>() >= 2000.0;
  report["targets"] = targets;
  const auto load_end = load_average();
  report["load_avg_end"] = {load_end[0], load_end[1], load_end[2]};
  report["measurements"] = measurements;
  report["errors"] = errors;
  if (o.keep_temp) report["temp_dir"] = ctx.dir().string();
  return report;
}

std::string number_or_dash(const json& value, const char* format) {
  if (!value.is_number()) return "-";
  char text[64];
  std::snprintf(text, sizeof text, format, value.get<double>());
  return text;
}

void print_table(const json& r, const Options& o) {
  std::printf(
      "upwash-dds-bench: vendor %s, %s CPUs, %.0f %% busy before the start, load average %.2f at start, "
      "%.2f at end\n",
      r["vendor"].get<std::string>().c_str(), r["cpus"].dump().c_str(), 100.0 * r["machine_busy_before"].get<double>(),
      r["load_avg_start"][0].get<double>(), r["load_avg_end"][0].get<double>());
  std::printf("  %-34s %12s %12s\n", "", "p50 [us]", "p99 [us]");
  std::printf("  %-34s %12s %12s\n", "raw ping-pong (echo)", number_or_dash(r["raw_rtt_p50_us"], "%.1f").c_str(),
              number_or_dash(r["raw_rtt_p99_us"], "%.1f").c_str());
  std::printf("  %-34s %12s %12s   p99/raw %s (target <= 1.5)\n", "wake request/reply, 1 follower",
              number_or_dash(r["rtt_p50_us"], "%.1f").c_str(), number_or_dash(r["rtt_p99_us"], "%.1f").c_str(),
              number_or_dash(r.value("rtt_p99_over_raw", json()), "%.2f").c_str());
  std::printf("  %-34s %12s %12s\n", "  same, from DragRequest(k) only",
              number_or_dash(r["rtt_from_request_p50_us"], "%.1f").c_str(),
              number_or_dash(r["rtt_from_request_p99_us"], "%.1f").c_str());
  std::printf("  %-34s %12s %12s\n", "", "wake [req/s]", "raw [req/s]");
  for (const int n : o.rps_followers) {
    const std::string k = std::to_string(n);
    std::printf("  %-34s %12s %12s\n", (k + " followers asking").c_str(), number_or_dash(r["rps_" + k], "%.0f").c_str(),
                number_or_dash(r["raw_rps_" + k], "%.0f").c_str());
  }
  std::printf("  %-34s %12s   (target >= 2000)\n", "lockstep ticks/s",
              number_or_dash(r["lockstep_ticks_per_s"], "%.0f").c_str());
  for (const json& e : r["errors"]) std::printf("  error: %s\n", e.get<std::string>().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string only = join(o.only);
  CLI::App app{
      "upwash-dds-bench: DDS performance of the formation services with the vendor of this build, each figure "
      "beside a raw DDS ping-pong of the same messages, measured in one run. Runs inside a private network "
      "namespace only (tests/bench/dds/run-dds-bench does that). Measurements (--only):\n"
      "  raw_rtt   DragRequest -> DragReply ping-pong against an echo process (same types, QoS, reply partition)\n"
      "  rtt       the same against upwash-wake: a client plays the scenario's first follower (the scenario cut\n"
      "            to the leader and that follower): AircraftInfo, Pose(k) of both, DragRequest(k), reply on its\n"
      "            partition; a sink process holds the recorder's reply reader. Timed from the first Pose(k)\n"
      "            written (rtt_from_request: from the DragRequest(k) written)\n"
      "  raw_rps / rps  replies per second with N followers asking, one request outstanding each, spread over\n"
      "            min(N, --client-processes) client processes; generated N-follower scenarios\n"
      "  lockstep  ticks per second of the lockstep scenario with all its processes (uav, esc, wake, clock,\n"
      "            recorder), from the clock's progress lines"};
  app.add_flag("--json", o.json_output, "print one JSON object instead of a table");
  app.add_option("--round-trips", o.round_trips, "round trips recorded for the RTT percentiles")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--warmup-s", o.warmup_s, "warm-up before recording, after the first reply")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seconds", o.seconds, "recording window of each req/s measurement")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--rps-followers", o.rps_followers, "follower counts of the req/s measurements")
      ->capture_default_str()
      ->delimiter(',');
  app.add_option("--client-processes", o.client_processes, "most client processes per req/s measurement")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--formation", o.formation, "generated followers: abreast (all at x = -3b) or v (a rank every 3b)")
      ->capture_default_str()
      ->check(CLI::IsMember({"abreast", "v"}));
  app.add_option("--domain", o.domain, "first DDS domain id; each measurement takes the next")
      ->capture_default_str()
      ->check(CLI::Range(0, upwash::dds::kMaxDomainId));
  app.add_option("--scenario", o.scenario, "scenario of the RTT measurements and base of the generated ones")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  app.add_option("--lockstep-scenario", o.lockstep_scenario, "scenario of the lockstep run")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  app.add_option("--lockstep-timeout-s", o.lockstep_timeout_s, "give up the lockstep run after this long")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--only", only, "comma-separated measurements to run")->capture_default_str();
  app.add_option("--bin-dir", o.bin_dir, "build folder holding services/*/upwash-*")->capture_default_str();
  app.add_option("--wake", o.wake, "upwash-wake executable (default: BIN_DIR/services/wake_field/upwash-wake)");
  app.add_option("--peer", o.peer, "upwash-dds-bench-peer executable")->capture_default_str();
  app.add_option("--profile", o.profile,
                 "vendor XML profile for every process, chosen as upwash-launch --profile does (default: the "
                 "environment's, else the shipped deploy/dds/<vendor>-loopback.xml; 'none': vendor defaults)")
      ->check(CLI::ExistingFile | CLI::IsMember({"none"}));
  app.add_option("--resend-ms", o.resend_ms, "clients resend an unanswered request after this long")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--ready-timeout-s", o.ready_timeout_s, "longest wait for discovery and the first replies")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--temp-dir", o.temp_dir, "where the scratch folder goes (default: TMPDIR or /tmp)");
  app.add_flag("--keep-temp", o.keep_temp, "keep the scratch folder (scenarios, logs, the lockstep run folder)");
  try {
    app.parse(argc, argv);
    std::stringstream words(only);
    o.only.clear();
    for (std::string word; std::getline(words, word, ',');) {
      if (std::find(kMeasurements.begin(), kMeasurements.end(), word) == kMeasurements.end())
        throw CLI::ValidationError("--only", "unknown measurement '" + word + "' (valid: " + join(kMeasurements) + ")");
      o.only.push_back(word);
    }
    for (const int n : o.rps_followers)
      if (n < 1 || n > 120) throw CLI::ValidationError("--rps-followers", "each count must be 1..120");
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  const char* netns = std::getenv("UPWASH_NETNS");
  if (netns == nullptr || std::string(netns) != "1") {
    std::fprintf(stderr,
                 "upwash-dds-bench: refusing to run outside a private network namespace; use "
                 "tests/bench/dds/run-dds-bench BUILD_DIR (or tests/netns-run)\n");
    return 2;
  }
  try {
    // As upwash-launch does, with the data folder of the programs the bench starts.
    upwash::launch::select_dds_profile(o.profile, upwash::program::data_dir(fs::path(o.bin_dir) / "services" / "launch"));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "upwash-dds-bench: %s\n", e.what());
    return 2;
  }
  install_stop_handlers();
  try {
    const json report = run_all(o);
    if (o.json_output)
      std::printf("%s\n", report.dump(2).c_str());
    else
      print_table(report, o);
    if (stop_requested()) return 130;
    return report["errors"].empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "upwash-dds-bench: %s\n", e.what());
    return 1;
  }
}
