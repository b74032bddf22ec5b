// The topic table and QoS choices (no DDS entity is created here).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "upwash/dds/dds.hpp"

namespace upwash::dds {
namespace {

using namespace std::chrono_literals;

TEST(Qos, BuiltAgainstTheConfiguredVendor) { EXPECT_EQ(vendor_name(), UPWASH_TEST_EXPECTED_VENDOR); }

TEST(Qos, EveryTopicHasItsOwnNameAndTheQualifiedIdlTypeName) {
  std::set<std::string> names;
  for (Topic topic : kAllTopics) {
    const std::string name(topic_name(topic));
    EXPECT_EQ(name.rfind("upwash/", 0), 0U) << name;
    EXPECT_TRUE(names.insert(name).second) << name << " is used twice";
    EXPECT_EQ(std::string(type_name(topic)).rfind("upwash::msg::", 0), 0U) << type_name(topic);
  }
  EXPECT_EQ(topic_name(topic_of<Pose>), "upwash/Pose");
  EXPECT_EQ(type_name(topic_of<ClockTick>), "upwash::msg::ClockTick");
}

TEST(Qos, EveryTopicIsReliableKeepLastWithRoomForManyAircraft) {
  for (Topic topic : kAllTopics) {
    const TopicQos qos = topic_qos(topic, {});
    SCOPED_TRACE(std::string(topic_name(topic)));
    EXPECT_EQ(qos.reliability, Reliability::reliable);
    EXPECT_GE(qos.history_depth, 1);
    EXPECT_EQ(qos.max_samples(), qos.max_instances * qos.history_depth);
    if (topic_is_keyed(topic)) {
      EXPECT_GT(qos.max_instances, 10) << "Fast DDS's default of 10 instances would stop a formation of 11";
    } else {
      EXPECT_EQ(qos.max_instances, 1);
    }
    EXPECT_GT(qos.max_blocking, 0ns);
  }
}

TEST(Qos, TheFormationAndTheRunStateReachLateJoiners) {
  EXPECT_EQ(topic_qos(Topic::AircraftInfo, {}).durability, Durability::transient_local);
  EXPECT_EQ(topic_qos(Topic::RunControl, {}).durability, Durability::transient_local);
}

TEST(Qos, PerTickDataReachesLateAndRestartedReadersFromHistory) {
  // Every per-tick topic but Progress (repeated every 50 ms instead): docs/PROTOCOL.md, Faults.
  for (Topic topic : kAllTopics) {
    const TopicQos qos = topic_qos(topic, {});
    if (topic == Topic::Progress) {
      EXPECT_EQ(qos.durability, Durability::volatile_);
    } else {
      EXPECT_EQ(qos.durability, Durability::transient_local) << topic_name(topic);
      // The clock's window never lets a writer get further ahead of a reader than its Tick depth
      // (AircraftInfo and RunControl are states, not streams: their latest sample is all).
      if (topic != Topic::AircraftInfo && topic != Topic::RunControl) {
        EXPECT_GE(qos.history_depth, kTickHistoryDepth) << topic_name(topic);
      }
    }
  }
}

TEST(Qos, RequestTopicsAreKeyedByFollower) {
  EXPECT_TRUE(topic_is_keyed(Topic::DragRequest));
  EXPECT_TRUE(topic_is_keyed(Topic::DragReply));
  EXPECT_TRUE(topic_is_keyed(Topic::EscCommand));
  EXPECT_FALSE(topic_is_keyed(Topic::ClockTick));
}

TEST(Qos, DeadlineIsOffUnlessTheDeploymentSetsOneAndOnlyForPerTickTopics) {
  for (Topic topic : kAllTopics) EXPECT_EQ(topic_qos(topic, {}).deadline, 0ns) << topic_name(topic);
  const QosOptions wall{.deadline = 5ms, .liveliness_lease = 2s};
  EXPECT_EQ(topic_qos(Topic::Pose, wall).deadline, 5ms);
  EXPECT_EQ(topic_qos(Topic::EscCommand, wall).deadline, 5ms);
  EXPECT_EQ(topic_qos(Topic::AircraftInfo, wall).deadline, 0ns);
  EXPECT_EQ(topic_qos(Topic::RunControl, wall).deadline, 0ns);
}

TEST(Qos, TheLeaseIsInfiniteByDefaultAndTheDeploymentsOnEveryTopicWhenSet) {
  const QosOptions leased{.liveliness_lease = 2s};
  for (Topic topic : kAllTopics) {
    EXPECT_EQ(topic_qos(topic, {}).liveliness_lease, 0ns) << topic_name(topic) << ": infinite by default";
    EXPECT_EQ(topic_qos(topic, leased).liveliness_lease, 2s) << topic_name(topic);
  }
}

TEST(Qos, ReplyPartitionsAreCoveredByTheWildcard) {
  const std::string partition = reply_partition("uav2");
  const std::string wildcard(kAllReplyPartitions);
  EXPECT_EQ(partition, "upwash.reply.uav2");
  EXPECT_EQ(partition.rfind(wildcard.substr(0, wildcard.size() - 1), 0), 0U);
  EXPECT_NE(reply_partition("uav2"), reply_partition("uav3"));
}

TEST(Qos, ProfileVariableFitsTheVendor) {
  if (vendor_name() == "fastdds") {
    EXPECT_EQ(vendor_profile_variable(), "FASTRTPS_DEFAULT_PROFILES_FILE");
    EXPECT_EQ(vendor_profile_value("/a/b.xml"), "/a/b.xml");
  } else {
    EXPECT_EQ(vendor_profile_variable(), "CYCLONEDDS_URI");
    EXPECT_EQ(vendor_profile_value("/a/b.xml"), "file:///a/b.xml");
  }
}

}  // namespace
}  // namespace upwash::dds
