// Blocking and notification: a reader's own wait, a wait set over several readers, and the
// data-available callback.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <thread>

#include "child_process.hpp"
#include "support.hpp"

namespace upwash::dds::testing {
namespace {

using Clock = std::chrono::steady_clock;

TEST(WaitSet, ReaderWaitTimesOutThenSeesData) {
  const std::int32_t domain = test_domain(19);
  Participant p(options(domain, "test/p"));
  Writer<ClockTick> writer(p);
  Reader<ClockTick> reader(p);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  const auto start = Clock::now();
  EXPECT_FALSE(reader.wait(50ms));
  EXPECT_GE(Clock::now() - start, 45ms);
  writer.write(make_sample<ClockTick>(1));
  EXPECT_TRUE(reader.wait(2s));
  EXPECT_EQ(reader.take_one(), make_sample<ClockTick>(1));
  EXPECT_FALSE(reader.take_one().has_value());
}

TEST(WaitSet, WakesForAnyAttachedReaderAndCountsTheReadyOnes) {
  const std::int32_t domain = test_domain(19);
  Participant service(options(domain, "test/service"));
  Participant peer(options(domain, "test/peer"));
  Reader<ClockTick> ticks(service);
  Reader<EscCommand> commands(service);
  Writer<ClockTick> tick_writer(peer);
  Writer<EscCommand> command_writer(peer);
  ASSERT_TRUE(tick_writer.wait_for_matched(1, kDiscoveryTimeout));
  ASSERT_TRUE(command_writer.wait_for_matched(1, kDiscoveryTimeout));

  WaitSet waitset(service);
  waitset.attach(ticks);
  waitset.attach(commands);
  waitset.attach(commands);  // twice: no effect
  EXPECT_EQ(waitset.wait(30ms), 0U);

  command_writer.write(make_sample<EscCommand>(1));
  EXPECT_EQ(waitset.wait(2s), 1U);
  EXPECT_EQ(commands.take().size(), 1U);
  EXPECT_TRUE(ticks.take().empty());

  tick_writer.write(make_sample<ClockTick>(1));
  command_writer.write(make_sample<EscCommand>(2));
  EXPECT_TRUE(eventually(2s, [&] { return waitset.wait(0ms) == 2U; }));
  EXPECT_EQ(ticks.take().size(), 1U);
  EXPECT_EQ(commands.take().size(), 1U);
  EXPECT_EQ(waitset.wait(0ms), 0U);

  waitset.detach(ticks);
  tick_writer.write(make_sample<ClockTick>(2));
  ASSERT_TRUE(ticks.wait(2s));
  EXPECT_EQ(waitset.wait(30ms), 0U) << "a detached reader must not wake the wait set";
}

TEST(WaitSet, WakeReturnsABlockedWaitAtOnce) {
  Participant service(options(test_domain(19), "test/waker"));
  Reader<ClockTick> ticks(service);
  WaitSet waitset(service);
  waitset.attach(ticks);
  const auto start = Clock::now();
  std::thread waker([&] {
    std::this_thread::sleep_for(50ms);
    waitset.wake();
  });
  EXPECT_EQ(waitset.wait(10s), 0U);
  waker.join();
  EXPECT_LT(Clock::now() - start, 5s);
  EXPECT_EQ(waitset.wait(20ms), 0U) << "one wake() wakes one wait()";
}

TEST(WaitSet, AReaderDestroyedWhileAttachedDetachesItself) {
  const std::int32_t domain = test_domain(19);
  Participant service(options(domain, "test/service-2"));
  Participant peer(options(domain, "test/peer-2"));
  WaitSet waitset(service);
  auto ticks = std::make_unique<Reader<ClockTick>>(service);
  Reader<EscCommand> commands(service);
  waitset.attach(*ticks);
  waitset.attach(commands);
  ticks.reset();
  Writer<EscCommand> writer(peer);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  writer.write(make_sample<EscCommand>(1));
  EXPECT_EQ(waitset.wait(2s), 1U);
  EXPECT_EQ(commands.take().size(), 1U);
}

TEST(WaitSet, AWaitSetDestroyedBeforeItsReadersLeavesThemUsable) {
  Participant service(options(test_domain(19), "test/service-3"));
  Reader<ClockTick> ticks(service);
  {
    WaitSet waitset(service);
    waitset.attach(ticks);
  }
  Writer<ClockTick> writer(service);
  ASSERT_TRUE(writer.wait_for_matched(1, kDiscoveryTimeout));
  writer.write(make_sample<ClockTick>(3));
  EXPECT_TRUE(ticks.wait(2s));
  EXPECT_EQ(ticks.take().size(), 1U);
}

TEST(DataCallback, IsCalledOnAVendorThreadForDataFromAnotherProcessUntilRemoved) {
  const std::int32_t domain = test_domain(19);
  Participant service(options(domain, "test/callback"));
  Reader<Pose> poses(service);
  std::atomic<int> taken_in_callback{0};
  std::atomic<bool> on_this_thread{false};
  const std::thread::id test_thread = std::this_thread::get_id();
  poses.on_data_available([&] {
    if (std::this_thread::get_id() == test_thread) on_this_thread = true;
    taken_in_callback += static_cast<int>(poses.take().size());  // taking inside is the point
  });
  ChildProcess peer(peer_program(),
                    {"publish-pose", "--domain", std::to_string(domain), "--id", "uav7", "--period-ms", "10"});
  ASSERT_TRUE(poses.wait_for_matched(1, kDiscoveryTimeout));
  EXPECT_TRUE(eventually(3s, [&] { return taken_in_callback.load() >= 5; }));
  EXPECT_FALSE(on_this_thread.load());

  poses.on_data_available({});  // returns once no call is in progress
  const int before = taken_in_callback.load();
  ASSERT_TRUE(poses.wait(2s)) << "the peer goes on publishing";
  EXPECT_FALSE(poses.take().empty()) << "without a callback the samples stay for take()";
  EXPECT_EQ(taken_in_callback.load(), before) << "a removed callback must not be called";
}

}  // namespace
}  // namespace upwash::dds::testing
