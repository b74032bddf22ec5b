// The command line every DDS service shares: --scenario, --domain, --help, exit codes.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include "upwash/config/scenario.hpp"

namespace upwash::service {

/// Exit codes of every service (docs/PROTOCOL.md, "Exit codes").
inline constexpr int kExitOk = 0;       ///< clean run, or SIGINT/SIGTERM
inline constexpr int kExitFailure = 1;  ///< runtime failure: DDS error, a peer lost after the start
inline constexpr int kExitUsage = 2;    ///< bad arguments or a bad scenario
/// A failure that a restart cannot mend (a full disk, a state that cannot be resumed): the
/// launcher's restart policy does not restart a process that exits with it.
inline constexpr int kExitFatal = 3;

/// A flag value that is wrong given the scenario (e.g. an --id that is not in it): exit 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a service knows once its command line is parsed.
struct ServiceContext {
  std::string program;        ///< e.g. "upwash-uav"
  std::string scenario_path;  ///< as given
  config::Scenario scenario;  ///< loaded and validated
  std::int32_t domain = 0;    ///< DDS domain id
  /// Where the process keeps what it needs to resume after a crash (its journal); "" = nowhere,
  /// the process cannot be resumed. The recorder's state is its run folder (--out).
  std::filesystem::path state_dir;
  /// Resume from the state in state_dir (a restart); false: start afresh, discarding it.
  bool resume = false;
  /// The run's identity, the same for all its processes ("" = none): every endpoint's partition
  /// lies inside the run's (dds::run_partition), so runs sharing a domain never mix.
  std::string run_id;
};

/// The common flags plus the service's own, and the mapping of failures to exit codes.
///
///     ServiceCli cli("upwash-esc", "one follower's extremum seeking controller");
///     cli.app().add_option("--id", id, "follower id")->required();
///     return cli.run(argc, argv, [&](const ServiceContext& ctx) { return EscNode(ctx, id).run(); });
class ServiceCli {
 public:
  /// `program` names the executable in messages; `description` heads --help.
  ServiceCli(std::string program, const std::string& description);

  /// The parser, to add the service's own flags to.
  CLI::App& app() { return app_; }

  /// Installs the SIGINT/SIGTERM handling (first, before any DDS thread exists), parses `argv`,
  /// loads the scenario and runs `body`. Returns the process exit code: --help, --version 0; a bad flag, a bad
  /// scenario or a UsageError 2 with one line on stderr; a DDS or other runtime error 1 with one
  /// line; otherwise what `body` returns.
  int run(int argc, char** argv, const std::function<int(const ServiceContext&)>& body);

 private:
  std::string program_;
  CLI::App app_;
  std::string scenario_path_;
  std::int32_t domain_ = 0;
  std::string state_dir_;
  bool resume_ = false;
  std::string run_id_;
};

}  // namespace upwash::service
