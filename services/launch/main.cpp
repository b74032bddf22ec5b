// upwash-launch: run a scenario as separate DDS processes on a domain of its own.
#include "launcher.hpp"
#include "upwash/params/numbers.hpp"

#include "upwash/program/version.hpp"
#include "upwash/service/names.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  upwash::launch::LaunchOptions o;
  std::string out;
  std::vector<std::string> late, faults, kills, freezes;
  CLI::App app{
      "upwash-launch: start one process per UAV, per ESC, the wake-field service, the clock and the "
      "recorder for a scenario; wait for the run; stop them; write the run folder"};
  app.set_version_flag("--version", upwash::program::version_text("upwash-launch"),
                       "print the version, DDS vendor and git revision");
  app.add_option("--scenario", o.scenario_path, "scenario YAML (deploy/scenarios/*.yaml)")->required();
  app.add_option("--out", out, "run folder to write")->required();
  app.add_option("--domain", o.domain_id, "DDS domain id 0..232 (default: derived from the launcher's pid)");
  std::string shards = "auto";
  app.add_option("--shards", shards,
                 "number of wake-field service instances, or 'auto': min(followers, max(1, (cores - 2) / 2)), "
                 "cores being those this process may run on (1 on a 2-core machine; docs/PROTOCOL.md)")
      ->capture_default_str();
  app.add_option("--bin-dir", o.bin_dir, "folder holding the upwash-* programs to start (default: this program's)");
  app.add_option("--profile", o.profile,
                 "vendor XML profile for every process (default: the vendor's variable if set, else "
                 "PREFIX/share/upwash/dds/<vendor>-loopback.xml; 'none': vendor defaults). A run with programs of both "
                 "vendors (--bin-dir-of) is refused under 'none' or a Cyclone DDS configuration that allows multicast "
                 "(docs/DDS-NOTES.md, \"Foreign participants\")");
  app.add_option("--timeout", o.timeout_s, "give up after this many seconds (default: from the scenario)");
  app.add_flag("--reverse-order", o.reverse_order, "start the processes in reverse order (tests)");
  app.add_option("--late", late, "NAME=SECONDS: start that process late, e.g. uav/follower1=1.5 (tests)");
  app.add_option("--fault", faults,
                 "uav/ID=FAULT: pass --fault FAULT to that aircraft (tests: garbage, crash-at=TICK)");
  app.add_option("--run-id", o.run_id,
                 "the run's identity, given to every process (default: 12 random hex digits); two runs with "
                 "the same id on one domain would mix")
      ->check(upwash::service::run_id_reason);
  app.add_option("--kill", kills,
                 "NAME@TICK: SIGKILL that process once the clock reports TICK done (tests; the recovery "
                 "policy then restarts it)");
  app.add_option("--freeze", freezes,
                 "NAME@TICK:SECONDS: SIGSTOP that process once the clock reports TICK done, SIGCONT it SECONDS "
                 "later (tests: a hung process)");
  std::vector<std::string> bin_dirs_of;
  app.add_option("--bin-dir-of", bin_dirs_of,
                 "GLOB=DIR: processes whose name matches GLOB (e.g. 'esc/*', 'uav/*') run the programs of DIR (a "
                 "build folder of the other DDS vendor, or an installation's bin/): a mixed-vendor run; the first "
                 "match wins");
  std::string deployment;
  app.add_option("--deployment", deployment,
                 "deployment file: which host runs which process, the domain and the run id (docs/PROTOCOL.md, "
                 "\"Several hosts\"); needs --host");
  app.add_option("--host", o.host, "with --deployment: start only this host's share of the run");
  try {
    app.parse(argc, argv);
    o.deployment = deployment;
    if (deployment.empty() != o.host.empty())
      throw CLI::ValidationError("--deployment", "--deployment and --host go together");
    for (const char* flag : {"--domain", "--run-id", "--shards"})
      if (!deployment.empty() && app.count(flag) > 0)
        throw CLI::ValidationError(flag, std::string(flag) + " comes from the deployment file with --deployment");
    o.out_dir = out;
    auto split = [](const std::string& s, const char* flag) {
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0) throw CLI::ValidationError(flag, "expected NAME=VALUE, got '" + s + "'");
      return std::pair{s.substr(0, eq), s.substr(eq + 1)};
    };
    for (const std::string& l : late) {
      auto [name, value] = split(l, "--late");
      try {
        o.late_s[name] = upwash::params::parse_double(value);  // strict: "1.5abc" is refused
      } catch (const std::exception&) {
        throw CLI::ValidationError("--late", "'" + value + "' is not a number of seconds");
      }
    }
    for (const std::string& b : bin_dirs_of) {
      auto [glob, dir] = split(b, "--bin-dir-of");
      o.bin_dir_of.emplace_back(glob, dir);
    }
    for (const std::string& f : faults) {
      auto [name, value] = split(f, "--fault");
      o.faults[name] = value;
    }
    // NAME@TICK[:SECONDS]
    auto at = [](const std::string& s, const char* flag, bool with_seconds) {
      const auto sign = s.rfind('@');
      const auto colon = s.find(':', sign == std::string::npos ? 0 : sign);
      try {
        if (sign == std::string::npos || sign == 0 || (with_seconds != (colon != std::string::npos)))
          throw std::invalid_argument("format");
        const unsigned long tick = upwash::params::parse_uint(s.substr(sign + 1, colon - sign - 1));
        const double seconds = with_seconds ? upwash::params::parse_double(s.substr(colon + 1)) : 0.0;
        if (!(seconds >= 0.0)) throw std::invalid_argument("seconds");
        return std::tuple{s.substr(0, sign), tick, seconds};
      } catch (const std::exception&) {
        throw CLI::ValidationError(flag, std::string("expected NAME@TICK") + (with_seconds ? ":SECONDS" : "") +
                                             ", got '" + s + "'");
      }
    };
    for (const std::string& k : kills) {
      auto [name, tick, unused] = at(k, "--kill", false);
      o.kill_at.emplace(name, tick);
    }
    for (const std::string& f : freezes) {
      auto [name, tick, seconds] = at(f, "--freeze", true);
      o.freeze_at.emplace(name, std::pair{tick, seconds});
    }
    if (shards != "auto") {
      try {
        o.shards = upwash::params::parse_int(shards);  // strict: "2x" is refused
      } catch (const std::exception&) {
        o.shards = 0;
      }
      if (o.shards < 1) throw CLI::ValidationError("--shards", "must be 'auto' or an integer >= 1, got '" + shards + "'");
    }
    if (o.domain_id > 232) throw CLI::ValidationError("--domain", "must be 0..232");
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return upwash::launch::run_launch(o);
  } catch (const upwash::config::ScenarioError& e) {
    std::cerr << "upwash-launch: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "upwash-launch: " << e.what() << "\n";
    return 1;
  }
}
