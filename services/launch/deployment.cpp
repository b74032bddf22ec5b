#include "deployment.hpp"

#include "upwash/dds/participant.hpp"
#include "upwash/service/names.hpp"

#include <arpa/inet.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <stdexcept>

namespace upwash::launch {
namespace {

/// Throws "FILE: KEY: REASON".
[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& key, const std::string& reason) {
  throw config::ScenarioError(file.string() + ": " + key + ": " + reason);
}

/// Refuses any key of `node` not in `known`.
void only_keys(const std::filesystem::path& file, const std::string& where, const YAML::Node& node,
               const std::set<std::string>& known) {
  std::string valid;
  for (const std::string& k : known) valid += (valid.empty() ? "" : ", ") + k;
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    if (!known.count(key)) refuse(file, where + key, "unknown key (valid: " + valid + ")");
  }
}

template <class T>
T required(const std::filesystem::path& file, const YAML::Node& node, const std::string& where,
           const std::string& key) {
  const YAML::Node value = node[key];
  if (!value) refuse(file, where + key, "missing");
  try {
    return value.as<T>();
  } catch (const YAML::Exception&) {
    refuse(file, where + key, "'" + YAML::Dump(value) + "' is not " + (std::is_same_v<T, int> ? "an integer" : "a string"));
  }
}

}  // namespace

Deployment load_deployment(const std::filesystem::path& path, const config::Scenario& scenario) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw config::ScenarioError(path.string() + ": cannot be read");
  } catch (const YAML::Exception& e) {
    throw config::ScenarioError(path.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw config::ScenarioError(path.string() + ": expected a mapping (domain, run_id, shards, hosts)");
  only_keys(path, "", root, {"domain", "run_id", "shards", "hosts"});

  Deployment d;
  d.domain_id = required<int>(path, root, "", "domain");
  if (d.domain_id < 0 || d.domain_id > dds::kMaxDomainId)
    refuse(path, "domain", "must be 0.." + std::to_string(dds::kMaxDomainId));
  d.run_id = required<std::string>(path, root, "", "run_id");
  if (const std::string why = service::run_id_reason(d.run_id); !why.empty()) refuse(path, "run_id", why);
  d.shards = root["shards"] ? required<int>(path, root, "", "shards") : 1;
  if (d.shards < 1 || static_cast<std::size_t>(d.shards) > std::max<std::size_t>(1, scenario.followers.size()))
    refuse(path, "shards", "must be 1.." + std::to_string(std::max<std::size_t>(1, scenario.followers.size())) +
                               " (at most one shard per follower)");

  // Every process of the scenario, and on which host it is put.
  std::map<std::string, std::string> host_of;
  for (const service::ProcessSpec& p : service::process_table(scenario, d.shards)) host_of[p.name];
  std::string all;
  for (const auto& [name, unused] : host_of) all += (all.empty() ? "" : ", ") + name;

  const YAML::Node hosts = root["hosts"];
  if (!hosts || !hosts.IsSequence() || hosts.size() == 0) refuse(path, "hosts", "expected a list of hosts");
  std::set<std::string> names, addresses;
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    const std::string where = "hosts[" + std::to_string(i) + "].";
    const YAML::Node h = hosts[i];
    if (!h.IsMap()) refuse(path, "hosts[" + std::to_string(i) + "]", "expected name, address, processes");
    only_keys(path, where, h, {"name", "address", "processes"});
    Host host{required<std::string>(path, h, where, "name"), required<std::string>(path, h, where, "address"), {}};
    if (host.name.empty() || !names.insert(host.name).second) refuse(path, where + "name", "empty or used twice");
    in_addr unused{};
    if (inet_pton(AF_INET, host.address.c_str(), &unused) != 1)
      refuse(path, where + "address", "'" + host.address + "' is not an IPv4 address");
    if (!addresses.insert(host.address).second) refuse(path, where + "address", host.address + " used twice");
    const YAML::Node processes = h["processes"];
    if (!processes || !processes.IsSequence()) refuse(path, where + "processes", "expected a list of process names");
    for (const YAML::Node& p : processes) {
      const std::string name = p.as<std::string>();
      const auto it = host_of.find(name);
      if (it == host_of.end())
        refuse(path, where + "processes", "'" + name + "' is not a process of this scenario with " +
                                              std::to_string(d.shards) + " shards (valid: " + all + ")");
      if (!it->second.empty()) refuse(path, where + "processes", "'" + name + "' is on host " + it->second + " already");
      it->second = host.name;
      host.processes.push_back(name);
    }
    d.hosts.push_back(std::move(host));
  }
  for (const auto& [name, host] : host_of)
    if (host.empty()) refuse(path, "hosts", "no host runs " + name + " (every process of the scenario needs one)");
  return d;
}

const Host& find_host(const Deployment& deployment, const std::string& name) {
  std::string names;
  for (const Host& h : deployment.hosts) {
    if (h.name == name) return h;
    names += (names.empty() ? "" : ", ") + h.name;
  }
  throw std::invalid_argument("--host " + name + ": no such host in the deployment (hosts: " + names + ")");
}

}  // namespace upwash::launch
