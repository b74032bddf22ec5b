// upwash-launch: starts one process per aircraft, per follower ESC, the wake-field shards, the
// clock and the recorder (docs/PROTOCOL.md), watches them, stops them, and reports.
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/service/names.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <sys/types.h>
#include <vector>

namespace upwash::launch {

/// LaunchOptions::shards for `--shards auto`.
inline constexpr int kAutoShards = 0;

/// What to start and how.
struct LaunchOptions {
  std::string scenario_path;
  std::filesystem::path out_dir;
  int domain_id = -1;             ///< -1: a domain no other launcher on this host holds (domain_lock)
  std::string run_id;             ///< "": drawn at random; every process of the run gets it
  int shards = kAutoShards;       ///< wake-field service instances; kAutoShards: service::auto_shards
  std::filesystem::path bin_dir;  ///< folder holding the upwash-* programs; "": this program's
  /// (glob over process names, build or install folder): the processes matching the glob, e.g.
  /// "esc/*", run the programs of that folder instead (the first match wins): a mixed-vendor run.
  std::vector<std::pair<std::string, std::filesystem::path>> bin_dir_of;
  std::string profile;            ///< vendor XML profile; "" = the shipped loopback one; "none" = vendor defaults
  double timeout_s = 0.0;         ///< 0: derived from the scenario
  bool reverse_order = false;     ///< start the clock first and the recorder last (tests)
  std::map<std::string, double> late_s;       ///< process name -> start delay [s] (tests)
  std::map<std::string, std::string> faults;  ///< uav/ID -> --fault value (tests)
  /// Process name -> ticks at which to SIGKILL it (tests: at the clock's first progress report at
  /// or after each tick, which comes every 0.5 s).
  std::multimap<std::string, unsigned long> kill_at;
  /// Process name -> (tick, seconds): SIGSTOP it at that tick, SIGCONT it so long after (tests).
  std::multimap<std::string, std::pair<unsigned long, double>> freeze_at;
  /// A deployment file (deployment.hpp): the run spans hosts and this launcher starts only the
  /// share of `host`; the domain, run id and shards come from the file. "": one host, all here.
  std::filesystem::path deployment;
  std::string host;
};

/// One death of a process during a run.
struct Death {
  unsigned long tick = 0;  ///< the clock's last reported progress when it was noticed
  int exit_code = 0;       ///< exit status, or 128 + signal
  double at_s = 0.0;       ///< since the launch
};

/// One process of the run.
struct ChildProcess {
  std::string name;  ///< e.g. "uav/follower1"
  service::Program program = service::Program::recorder;
  std::vector<std::string> argv;
  double start_delay_s = 0.0;
  pid_t pid = -1;
  int exit_code = -1;  ///< exit status, or 128 + signal
  bool finished = false;
  int restarts = 0;           ///< by the scenario's recovery policy
  std::vector<Death> deaths;  ///< each one, restarted or not
};

/// The processes a scenario needs (service::process_table) with their command lines and start
/// delays, in start order (reversed by `options.reverse_order`).
std::vector<ChildProcess> plan_processes(const config::Scenario& scenario, const LaunchOptions& options);

/// The cores this process may run on (its CPU affinity mask; what taskset and cgroups leave it).
unsigned usable_cores() noexcept;

/// The number of wake-field shards to start: `options.shards`, or for kAutoShards
/// service::auto_shards of the scenario's followers and usable_cores().
int shard_count(const config::Scenario& scenario, const LaunchOptions& options);

/// Runs the whole thing; returns the launcher's exit code (0: every process exited 0).
int run_launch(const LaunchOptions& options);

}  // namespace upwash::launch
