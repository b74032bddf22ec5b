// Replies travel in their follower's partition: no fan-out to every client.
#include <gtest/gtest.h>

#include "support.hpp"

namespace upwash::dds::testing {
namespace {

TEST(Partition, AReplyReachesOnlyItsFollowerAndTheRecorder) {
  const std::int32_t domain = test_domain(18);
  Participant wake(options(domain, "test/wake"));
  Participant follower_processes(options(domain, "test/followers"));
  Participant recorder(options(domain, "test/recorder"));
  Writer<DragReply> to_f1(wake, {.partition = reply_partition("f1")});
  Writer<DragReply> to_f2(wake, {.partition = reply_partition("f2")});
  Reader<DragReply> f1(follower_processes, {.partition = reply_partition("f1")});
  Reader<DragReply> f2(follower_processes, {.partition = reply_partition("f2")});
  Reader<DragReply> all(recorder, {.partition = std::string(kAllReplyPartitions)});
  Reader<DragReply> default_partition(recorder);

  ASSERT_TRUE(to_f1.wait_for_matched(2, kDiscoveryTimeout));  // f1 and the recorder
  ASSERT_TRUE(to_f2.wait_for_matched(2, kDiscoveryTimeout));
  DragReply r1 = make_sample<DragReply>(1);
  r1.follower_id = "f1";
  DragReply r2 = make_sample<DragReply>(2);
  r2.follower_id = "f2";
  to_f1.write(r1);
  to_f2.write(r2);

  EXPECT_TRUE(same_samples(take_until(all, 2, 5s), {r1, r2}));
  const std::vector<DragReply> got1 = take_until(f1, 2, 300ms);
  const std::vector<DragReply> got2 = take_until(f2, 2, 300ms);
  EXPECT_TRUE(same_samples(got1, {r1})) << "f1 received " << got1.size();
  EXPECT_TRUE(same_samples(got2, {r2})) << "f2 received " << got2.size();
  EXPECT_TRUE(default_partition.take().empty());
  EXPECT_EQ(to_f1.status().matched_readers, 2) << "f2's reader must not match f1's reply writer";
  EXPECT_EQ(default_partition.status().matched_writers, 0);
}

TEST(Partition, TwoRunsOnOneDomainNeverMeet) {
  const std::int32_t domain = test_domain(18);
  auto in_run = [&](const char* name, const char* run) {
    ParticipantOptions o = options(domain, name);
    o.run_id = run;
    return o;
  };
  Participant a_clock(in_run("test/a-clock", "run-a"));
  Participant a_uav(in_run("test/a-uav", "run-a"));
  Participant b_uav(in_run("test/b-uav", "run-b"));
  Writer<ClockTick> ticks(a_clock);  // the default partition, inside run a's
  Reader<ClockTick> a_ticks(a_uav);
  Reader<ClockTick> b_ticks(b_uav);
  Writer<Pose> poses(a_uav, {.partition = "upwash.aircraft.leader"});
  Reader<Pose> a_poses(a_clock, {.partition = "upwash.aircraft.*"});  // wildcards still work
  Reader<Pose> b_poses(b_uav, {.partition = "upwash.aircraft.*"});

  ASSERT_TRUE(ticks.wait_for_matched(1, kDiscoveryTimeout));
  ASSERT_TRUE(poses.wait_for_matched(1, kDiscoveryTimeout));
  const ClockTick tick = make_sample<ClockTick>(1);
  const Pose pose = make_sample<Pose>(1);
  ticks.write(tick);
  poses.write(pose);
  EXPECT_TRUE(same_samples(take_until(a_ticks, 1, 5s), {tick}));
  EXPECT_TRUE(same_samples(take_until(a_poses, 1, 5s), {pose}));
  EXPECT_TRUE(take_until(b_ticks, 1, 300ms).empty()) << "run b got run a's tick";
  EXPECT_TRUE(take_until(b_poses, 1, 300ms).empty()) << "run b got run a's pose";
  EXPECT_EQ(ticks.status().matched_readers, 1);
  EXPECT_EQ(poses.status().matched_readers, 1);
  EXPECT_EQ(run_partition("r1", ""), "upwash.run.r1");
  EXPECT_EQ(run_partition("r1", "upwash.reply.f1"), "upwash.run.r1.upwash.reply.f1");
  EXPECT_EQ(run_partition("", "upwash.reply.f1"), "upwash.reply.f1");
}

}  // namespace
}  // namespace upwash::dds::testing
