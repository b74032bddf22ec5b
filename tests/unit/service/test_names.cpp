// Participant names, the process table, who the clock waits for, shards, member order, partitions.
#include <gtest/gtest.h>

#include "upwash/service/names.hpp"

namespace upwash::service {
namespace {

config::Scenario three_aircraft() {
  config::Scenario sc = config::paper_single_scenario();
  config::FollowerSpec second = sc.followers.front();
  second.id = "follower2";
  sc.followers.push_back(second);
  return sc;
}

TEST(Names, ParticipantNamesFollowTheProtocol) {
  EXPECT_EQ(uav_name("leader"), "uav/leader");
  EXPECT_EQ(esc_name("follower1"), "esc/follower1");
  EXPECT_EQ(wake_name(3), "wake/3");
  EXPECT_EQ(kClockName, "clock");
  EXPECT_EQ(kRecorderName, "recorder");
}

TEST(Names, TheProcessTableStartsTheRecorderFirstAndTheClockLast) {
  const config::Scenario sc = three_aircraft();
  const std::vector<ProcessSpec> table = process_table(sc, 2);
  std::vector<std::string> names;
  for (const ProcessSpec& p : table) names.push_back(p.name);
  const std::string leader = uav_name(sc.leaders.front().id);
  EXPECT_EQ(names, (std::vector<std::string>{"recorder", "wake/0", "wake/1", "esc/follower1", "esc/follower2", leader,
                                             "uav/follower1", "uav/follower2", "clock"}));
  using Args = std::vector<std::string>;
  ASSERT_EQ(table.size(), 9U);
  EXPECT_EQ(table[0].program, Program::recorder);
  EXPECT_EQ(table[0].arguments, Args{});
  EXPECT_EQ(table[2].program, Program::wake);
  EXPECT_EQ(table[2].arguments, (Args{"--shard", "1", "--shards", "2"}));
  EXPECT_EQ(table[4].program, Program::esc);
  EXPECT_EQ(table[4].arguments, (Args{"--id", "follower2"}));
  EXPECT_EQ(table[5].program, Program::uav);
  EXPECT_EQ(table[5].arguments, (Args{"--id", sc.leaders.front().id}));
  EXPECT_EQ(table[8].program, Program::clock);
  EXPECT_EQ(table[8].arguments, (Args{"--shards", "2"}));
}

TEST(Names, EveryProgramHasAnUpwashExecutableName) {
  EXPECT_EQ(executable_name(Program::wake), "upwash-wake");
  for (Program p : {Program::recorder, Program::wake, Program::esc, Program::uav, Program::clock}) {
    EXPECT_EQ(executable_name(p).rfind("upwash-", 0), 0U);
  }
}

TEST(Names, TheClockWaitsForEveryoneAndTheBarrierIsTheRecorder) {
  const config::Scenario sc = three_aircraft();
  const std::vector<ExpectedParticipant> expected = expected_participants(sc, 2);
  std::vector<std::string> names, barrier;
  for (const ExpectedParticipant& p : expected) {
    names.push_back(p.name);
    if (p.barrier) barrier.push_back(p.name);
  }
  const std::string leader = uav_name(sc.leaders.front().id);
  EXPECT_EQ(names, (std::vector<std::string>{"recorder", "wake/0", "wake/1", "esc/follower1", "esc/follower2", leader,
                                             "uav/follower1", "uav/follower2"}));
  EXPECT_EQ(barrier, (std::vector<std::string>{"recorder"}));
}

TEST(Names, FollowerJIsServedByShardJModN) {
  EXPECT_EQ(shard_of(0, 1), 0);
  EXPECT_EQ(shard_of(5, 1), 0);
  EXPECT_EQ(shard_of(0, 2), 0);
  EXPECT_EQ(shard_of(1, 2), 1);
  EXPECT_EQ(shard_of(2, 2), 0);
  EXPECT_EQ(shard_of(7, 3), 1);
}

TEST(Names, AutoShardsLeaveTwoCoresAndGiveEachShardTwo) {
  EXPECT_EQ(auto_shards(2, 0), 1);   // cores unknown
  EXPECT_EQ(auto_shards(2, 1), 1);
  EXPECT_EQ(auto_shards(15, 2), 1);  // this machine: one shard whatever the formation
  EXPECT_EQ(auto_shards(15, 4), 1);
  EXPECT_EQ(auto_shards(15, 6), 2);
  EXPECT_EQ(auto_shards(15, 16), 7);
  EXPECT_EQ(auto_shards(15, 64), 15);  // never more than the followers
  EXPECT_EQ(auto_shards(2, 64), 2);
  EXPECT_EQ(auto_shards(0, 64), 1);  // never fewer than one
}

TEST(Names, AircraftIndexIsLeaderThenFollowersInScenarioOrder) {
  const config::Scenario sc = three_aircraft();
  const AircraftIndex index(sc);
  ASSERT_EQ(index.size(), 3U);
  EXPECT_EQ(index.followers(), 2U);
  EXPECT_EQ(index.id(0), sc.leaders.front().id);
  EXPECT_EQ(index.find(sc.leaders.front().id), 0);
  EXPECT_EQ(index.find("follower2"), 2);
  EXPECT_EQ(index.find("nobody"), -1);
  EXPECT_EQ(index.find_follower(sc.leaders.front().id), -1) << "the leader is not a follower";
  EXPECT_EQ(index.find_follower("follower1"), 0);
  EXPECT_EQ(index.find_follower("follower2"), 1);
  EXPECT_EQ(index.follower_id(1), "follower2");
}

TEST(Names, FollowerPartitionsAreMatchedByTheRecordersPattern) {
  EXPECT_EQ(follower_partition("follower1"), "upwash.follower.follower1");
  const std::string_view pattern = kAllFollowerPartitions;
  ASSERT_EQ(pattern.back(), '*');
  EXPECT_EQ(follower_partition("x").rfind(pattern.substr(0, pattern.size() - 1), 0), 0U);
}

}  // namespace
}  // namespace upwash::service
