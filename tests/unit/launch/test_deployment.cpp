// The deployment file: every process of the scenario on exactly one host, bad files refused.
#include "deployment.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace fs = std::filesystem;
using upwash::launch::Deployment;
using upwash::launch::load_deployment;

namespace {

const fs::path kShipped = fs::path(UPWASH_SOURCE_DIR) / "deploy/deployments/three-hosts.yaml";

upwash::config::Scenario paper() {
  return upwash::config::load_scenario(UPWASH_SOURCE_DIR "/deploy/scenarios/paper-3uav.yaml");
}

/// The shipped file with `from` replaced by `to`, written to a temporary file.
fs::path edited(const std::string& from, const std::string& to) {
  std::ifstream in(kShipped);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const fs::path path = fs::temp_directory_path() / ("upwash-test-deployment-" + std::to_string(getpid()) + ".yaml");
  std::ofstream(path) << text;
  return path;
}

/// The message load_deployment throws for `path`.
std::string refusal(const fs::path& path) {
  try {
    load_deployment(path, paper());
  } catch (const upwash::config::ScenarioError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Deployment, TheShippedThreeHostsFilePutsEveryProcessOnOneHost) {
  const Deployment d = load_deployment(kShipped, paper());
  EXPECT_EQ(d.domain_id, 40);
  EXPECT_EQ(d.run_id, "3a0b5e1f7c22");
  EXPECT_EQ(d.shards, 2);
  ASSERT_EQ(d.hosts.size(), 3u);
  EXPECT_EQ(d.hosts[1].address, "10.231.0.2");
  EXPECT_EQ(d.hosts[1].processes, (std::vector<std::string>{"uav/follower1", "esc/follower1", "wake/0"}));
  EXPECT_EQ(upwash::launch::find_host(d, "c").name, "c");
  EXPECT_THROW(upwash::launch::find_host(d, "z"), std::invalid_argument);
}

TEST(Deployment, BadFilesAreRefusedNamingFileKeyAndReason) {
  EXPECT_NE(refusal(edited("shards: 2", "shards: 2\nport: 7")).find(": port: unknown key"), std::string::npos);
  EXPECT_NE(refusal(edited("wake/1]", "wake/1, wake/0]")).find("hosts[2].processes: 'wake/0' is on host b already"),
            std::string::npos);
  EXPECT_NE(refusal(edited(", wake/1]", "]")).find("hosts: no host runs wake/1"), std::string::npos);
  EXPECT_NE(refusal(edited("uav/leader]", "uav/leader, uav/ghost]")).find("'uav/ghost' is not a process"),
            std::string::npos);
  EXPECT_NE(refusal(edited("10.231.0.3", "10.231.0.300")).find("hosts[2].address: '10.231.0.300' is not an IPv4"),
            std::string::npos);
  EXPECT_NE(refusal(edited("10.231.0.3", "10.231.0.2")).find("10.231.0.2 used twice"), std::string::npos);
  EXPECT_NE(refusal(edited("domain: 40", "domain: 400")).find("domain: must be 0..232"), std::string::npos);
  EXPECT_NE(refusal(edited("run_id: 3a0b5e1f7c22", "run_id: has space")).find("run_id: "), std::string::npos);
  EXPECT_NE(refusal(edited("shards: 2", "shards: 3")).find("shards: must be 1..2"), std::string::npos);
  EXPECT_NE(refusal(edited("name: b", "name: a")).find("hosts[1].name: empty or used twice"), std::string::npos);
}

}  // namespace
