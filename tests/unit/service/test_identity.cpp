// A process's identity: the user-data text, the scenario digest, what makes two processes conflict.
#include <gtest/gtest.h>

#include "upwash/dds/messages.hpp"
#include "upwash/service/identity.hpp"

namespace upwash::service {
namespace {

TEST(Identity, TheUserDataTextReadsBackFieldByField) {
  const Identity id{"0123456789ab", "00ff00ff00ff00ff", 7, "cyclonedds", "0.10.2", "abc123", 4242};
  const std::string text = encode(id);
  EXPECT_EQ(text.rfind("upwash/1 ", 0), 0u) << text;
  const std::optional<Identity> back = parse_identity(text);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->run_id, id.run_id);
  EXPECT_EQ(back->scenario_digest, id.scenario_digest);
  EXPECT_EQ(back->protocol, 7);
  EXPECT_EQ(back->vendor, "cyclonedds");
  EXPECT_EQ(back->vendor_version, "0.10.2");
  EXPECT_EQ(back->git_revision, "abc123");
  EXPECT_EQ(back->pid, 4242);
}

TEST(Identity, AnotherProgramsUserDataIsNotAnIdentity) {
  EXPECT_FALSE(parse_identity(""));
  EXPECT_FALSE(parse_identity("ros2 enclave=/"));
  EXPECT_FALSE(parse_identity("upwash/1 run=x"));  // fields missing
  EXPECT_FALSE(parse_identity("upwash/1 run=x scenario=y protocol=two vendor=v version=1 git=g pid=1"));
  EXPECT_FALSE(parse_identity("upwash/2 run=x scenario=y protocol=2 vendor=v version=1 git=g pid=1"));
}

TEST(Identity, OwnIdentityCarriesTheIdlProtocolAndTheScenarioDigest) {
  const config::Scenario sc = config::paper_single_scenario();
  const Identity id = own_identity("run1", sc);
  EXPECT_EQ(id.run_id, "run1");
  EXPECT_EQ(id.protocol, dds::protocol::version);
  EXPECT_EQ(id.scenario_digest, scenario_digest(sc));
  EXPECT_EQ(id.scenario_digest.size(), 16u);
  EXPECT_GT(id.pid, 0);
  EXPECT_FALSE(id.vendor.empty());
}

TEST(Identity, TheDigestChangesWithAnyResolvedValue) {
  const config::Scenario a = config::paper_single_scenario();
  config::Scenario b = a;
  EXPECT_EQ(scenario_digest(a), scenario_digest(b));
  b.dt_s *= 2;
  EXPECT_NE(scenario_digest(a), scenario_digest(b));
  config::Scenario c = a;
  c.recovery.max_restarts += 1;
  EXPECT_NE(scenario_digest(a), scenario_digest(c));
}

TEST(Identity, OnlyAnotherScenarioOrProtocolOfTheSameRunConflicts) {
  // Whole identities, not assignments to fields: g++ 12 warns (-Wrestrict, a false positive) on
  // assigning a literal to a copied std::string here.
  const Identity mine{"r", "d1", 2, "cyclonedds", "0.10.2", "g1", 1};
  const Identity other_build{"r", "d1", 2, "fastdds", "2.9.1", "g2", 2};
  EXPECT_EQ(conflict(mine, other_build), "") << "another vendor or build of the same protocol is welcome";
  const Identity scenario{"r", "d2", 2, "cyclonedds", "0.10.2", "g1", 3};
  EXPECT_NE(conflict(mine, scenario).find("scenario digest d2"), std::string::npos);
  const Identity protocol{"r", "d1", 1, "cyclonedds", "0.10.2", "g1", 4};
  EXPECT_NE(conflict(mine, protocol).find("protocol 1"), std::string::npos);
  const Identity other_run{"q", "d2", 1, "cyclonedds", "0.10.2", "g1", 5};
  EXPECT_EQ(conflict(mine, other_run), "") << "another run never meets this one";
}

}  // namespace
}  // namespace upwash::service
