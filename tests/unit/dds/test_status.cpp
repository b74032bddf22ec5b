// Status: matched counts, deadline misses and a writer process that dies.
#include <gtest/gtest.h>

#include <memory>

#include "child_process.hpp"
#include "support.hpp"

namespace upwash::dds::testing {
namespace {

using Clock = std::chrono::steady_clock;

TEST(Status, MatchedCountFollowsReadersComingAndGoing) {
  const std::int32_t domain = test_domain(15);
  Participant wake(options(domain, "test/wake"));
  Participant recorder(options(domain, "test/recorder"));
  Writer<Pose> writer(wake);
  EXPECT_EQ(writer.status().matched_readers, 0);

  auto first = std::make_unique<Reader<Pose>>(recorder);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  Reader<Pose> second(recorder);
  ASSERT_TRUE(writer.wait_for_matched(2, kDiscoveryTimeout));
  EXPECT_EQ(writer.status().matched_readers, 2);
  ASSERT_TRUE(second.wait_for_matched(1, kDiscoveryTimeout));
  EXPECT_EQ(second.status().matched_writers, 1);

  first.reset();
  EXPECT_TRUE(eventually(kDiscoveryTimeout, [&] { return writer.status().matched_readers == 1; }))
      << "matched readers stayed at " << writer.status().matched_readers;
}

TEST(Status, DeadlineMissesAreCountedOnBothSidesWhenSet) {
  const std::int32_t domain = test_domain(17);
  const QosOptions wall{.deadline = 20ms, .liveliness_lease = 1s};
  Participant a(options(domain, "test/uav", wall));
  Participant b(options(domain, "test/wake", wall));
  Writer<Pose> writer(a);
  Reader<Pose> reader(b);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  ASSERT_TRUE(reader.wait_for_matched(1, kDiscoveryTimeout));
  writer.write(make_sample<Pose>(1));
  ASSERT_EQ(take_until(reader, 1, 2s).size(), 1U);
  std::this_thread::sleep_for(150ms);  // seven deadline periods without a sample
  EXPECT_GE(reader.status().deadline_missed_count, 2);
  EXPECT_GE(writer.status().deadline_missed_count, 2);
  EXPECT_EQ(reader.status().incompatible_qos_count, 0);
}

TEST(Status, NoDeadlineMeansNoMisses) {
  const std::int32_t domain = test_domain(17);
  Participant a(options(domain, "test/uav-lockstep"));
  Participant b(options(domain, "test/wake-lockstep"));
  Writer<Pose> writer(a);
  Reader<Pose> reader(b);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  writer.write(make_sample<Pose>(1));
  ASSERT_EQ(take_until(reader, 1, 2s).size(), 1U);
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(reader.status().deadline_missed_count, 0);
  EXPECT_EQ(writer.status().deadline_missed_count, 0);
}

TEST(Status, MismatchedDeadlinesAreReportedAsIncompatible) {
  const std::int32_t domain = test_domain(17);
  Participant lockstep(options(domain, "test/lockstep-writer"));  // offers no deadline
  Participant wall(options(domain, "test/wall-reader", {.deadline = 10ms}));
  Writer<Pose> writer(lockstep);
  Reader<Pose> reader(wall);
  EXPECT_TRUE(eventually(kDiscoveryTimeout, [&] { return reader.status().incompatible_qos_count > 0; }));
  EXPECT_EQ(reader.status().matched_writers, 0);
}

TEST(Status, AKilledWriterProcessIsNoticedByLivelinessAndDeadline) {
  const std::int32_t domain = test_domain(16);
  const QosOptions qos{.deadline = 50ms, .liveliness_lease = 300ms};
  Participant participant(options(domain, "test/watcher", qos));
  Reader<Pose> reader(participant);
  ChildProcess peer(peer_program(), {"publish-pose", "--domain", std::to_string(domain), "--id", "uav9", "--period-ms",
                                     "10", "--deadline-ms", "50", "--lease-ms", "300"});
  ASSERT_TRUE(reader.wait_for_matched(1, kDiscoveryTimeout));
  ASSERT_GE(take_until(reader, 5, 5s).size(), 5U);
  ASSERT_TRUE(eventually(2s, [&] { return reader.status().alive_writers == 1; }));
  const ReaderStatus before = reader.status();
  EXPECT_EQ(before.liveliness_lost_count, 0);

  peer.kill();
  const auto killed_at = Clock::now();
  ASSERT_TRUE(peer.wait_for_exit(5s).has_value());
  const bool noticed = eventually(5s, [&] {
    const ReaderStatus s = reader.status();
    return s.liveliness_lost_count >= 1 && s.deadline_missed_count > before.deadline_missed_count;
  });
  const auto noticed_after = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - killed_at);
  const ReaderStatus after = reader.status();
  EXPECT_TRUE(noticed) << "liveliness lost " << after.liveliness_lost_count << ", deadline missed "
                       << after.deadline_missed_count << " (before: " << before.deadline_missed_count << ")";
  EXPECT_EQ(after.alive_writers, 0);
  EXPECT_LT(noticed_after, 3s) << "a 300 ms lease should expire well within 3 s";
  RecordProperty("noticed_after_ms", static_cast<int>(noticed_after.count()));
}

}  // namespace
}  // namespace upwash::dds::testing
