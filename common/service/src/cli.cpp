#include "upwash/service/cli.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>

#include "upwash/dds/error.hpp"
#include "upwash/dds/participant.hpp"
#include "upwash/program/version.hpp"
#include "upwash/service/journal.hpp"
#include "upwash/service/names.hpp"
#include "upwash/service/shutdown.hpp"

namespace upwash::service {

ServiceCli::ServiceCli(std::string program, const std::string& description)
    : program_(std::move(program)), app_(program_ + ": " + description, program_) {
  app_.set_version_flag("--version", program::version_text(program_), "print the version, DDS vendor and git revision");
  app_.add_option("--scenario", scenario_path_,
                  "scenario YAML (deploy/scenarios/*.yaml), the same for every process of the run")
      ->required();
  app_.add_option("--domain", domain_, "DDS domain id 0.." + std::to_string(dds::kMaxDomainId) + ", one per run")
      ->capture_default_str()
      ->check(CLI::Range(0, static_cast<int>(dds::kMaxDomainId)));
  app_.add_option("--state-dir", state_dir_,
                  "folder for this process's journal, so that a restart can resume it (upwash-launch gives "
                  "RUN/state); without it the process cannot be resumed");
  app_.add_option("--run-id", run_id_,
                  "the run's identity, the same for every process of the run (upwash-launch draws one): runs "
                  "that share a DDS domain then never see each other's samples")
      ->check(run_id_reason);
  app_.add_flag("--resume", resume_,
                "resume from the journal in --state-dir (a restart after a crash) instead of starting afresh");
  app_.footer(
      "Exit codes: 0 clean run or SIGINT/SIGTERM, 1 runtime failure, 2 bad arguments or scenario, 3 a failure\n"
      "a restart cannot mend (full disk, unresumable state).\n"
      "The DDS vendor profile in " +
      std::string(dds::vendor_profile_variable()) + " is honoured. Protocol: docs/PROTOCOL.md.");
}

int ServiceCli::run(int argc, char** argv, const std::function<int(const ServiceContext&)>& body) {
  Shutdown::install();
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app_.help();
    return kExitOk;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app_.help("", CLI::AppFormatMode::All);
    return kExitOk;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << "\n";
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    std::cerr << program_ << ": " << e.what() << " (see --help)\n";
    return kExitUsage;
  }
  try {
    ServiceContext context{program_,   scenario_path_, config::load_scenario(scenario_path_), domain_,
                           state_dir_, resume_,  run_id_};
    return body(context);
  } catch (const config::ScenarioError& e) {
    std::cerr << program_ << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << program_ << ": " << e.what() << " (see --help)\n";
    return kExitUsage;
  } catch (const ResumeError& e) {
    std::cerr << program_ << ": " << e.what() << "\n";
    return kExitFatal;
  } catch (const dds::Error& e) {
    std::cerr << program_ << ": DDS error: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << program_ << ": " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace upwash::service
