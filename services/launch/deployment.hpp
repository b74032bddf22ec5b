// A deployment: which host runs which process of a run (docs/PROTOCOL.md, "Several hosts").
// Every host's upwash-launch reads the same file and starts only its own share.
#pragma once

#include "upwash/config/scenario.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace upwash::launch {

/// One host of a deployment.
struct Host {
  std::string name;                    ///< e.g. "a", the value of --host
  std::string address;                 ///< its IPv4 address on the network the hosts share
  std::vector<std::string> processes;  ///< participant names, e.g. "uav/follower1"
};

/// What every host of a run agrees on.
struct Deployment {
  int domain_id = 0;        ///< the run's DDS domain, the same on every host
  std::string run_id;       ///< the run's id, the same on every host
  int shards = 1;           ///< wake-field shards (service::process_table)
  std::vector<Host> hosts;  ///< every process of the scenario on exactly one of them
};

/// Reads and checks a deployment file for `scenario`: the keys are domain, run_id, shards and
/// hosts (each with name, address, processes); every process of the scenario's process table on
/// exactly one host, nothing else. Throws config::ScenarioError "FILE: KEY: REASON".
Deployment load_deployment(const std::filesystem::path& path, const config::Scenario& scenario);

/// The host called `name`; throws std::invalid_argument naming the hosts there are.
const Host& find_host(const Deployment& deployment, const std::string& name);

}  // namespace upwash::launch
