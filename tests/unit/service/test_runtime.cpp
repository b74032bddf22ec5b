// ServiceRuntime::run: the node's step on data, on its deadline and at the end of the run.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "upwash/config/scenario.hpp"
#include "upwash/dds/dds.hpp"
#include "upwash/service/runtime.hpp"

namespace upwash::service {
namespace {

using namespace std::chrono_literals;

ServiceContext context(std::int32_t domain) {
  return ServiceContext{"upwash-test", "paper-single", config::paper_single_scenario(), domain, {}, false, {}};
}

TEST(ServiceRuntime, TheStepRunsAtOnceThenOnDataOnAVendorThreadAndEndsTheRunWhenItSaysSo) {
  ServiceRuntime rt(context(13), "test/runtime");
  dds::Reader<dds::ClockTick> ticks(rt.participant());
  rt.step_on(ticks);
  dds::Participant peer({.domain_id = 13, .name = "test/peer"});
  dds::Writer<dds::ClockTick> writer(peer);
  ASSERT_TRUE(writer.wait_for_matched(1, 5s));

  int steps = 0;  // touched by the step only, which never runs on two threads at once
  std::atomic<bool> other_thread{false};
  std::uint64_t last_tick = 0;
  const std::thread::id caller = std::this_thread::get_id();
  std::thread feeder([&] {
    for (std::uint64_t k = 1; k <= 3; ++k) {
      std::this_thread::sleep_for(20ms);
      writer.write({k, 0.001 * static_cast<double>(k), 10});
    }
  });
  const auto start = SteadyClock::now();
  const RunState end = rt.run([&] {
    ++steps;
    if (std::this_thread::get_id() != caller) other_thread = true;
    for (const dds::ClockTick& t : ticks.take()) last_tick = t.tick;
    return last_tick < 3;
  });
  feeder.join();
  EXPECT_EQ(end, RunState::stopped);
  EXPECT_EQ(rt.state(), RunState::stopped);
  EXPECT_EQ(last_tick, 3U);
  EXPECT_GE(steps, 2) << "once at the start, then for the data";
  EXPECT_TRUE(other_thread.load()) << "data arriving runs the step on the vendor's thread";
  EXPECT_LT(SteadyClock::now() - start, 3s);
}

TEST(ServiceRuntime, TheStepRunsWhenTheDeadlinePassesWithoutData) {
  ServiceRuntime rt(context(13), "test/deadline");
  const auto start = SteadyClock::now();
  const auto due = start + 60ms;
  SteadyClock::time_point ran_at{};
  const RunState end = rt.run(
      [&] {
        if (SteadyClock::now() < due) return true;
        ran_at = SteadyClock::now();
        return false;
      },
      [&] { return due; });
  EXPECT_EQ(end, RunState::stopped);
  EXPECT_GE(ran_at, due);
  EXPECT_LT(ran_at - due, 20ms) << "the deadline, not the 25 ms housekeeping, runs the step";
}

TEST(ServiceRuntime, RunControlStopEndsTheRun) {
  ServiceRuntime rt(context(13), "test/stopped");
  dds::Participant clock({.domain_id = 13, .name = "test/clock"});
  dds::Writer<dds::RunControl> control(clock);
  ASSERT_TRUE(control.wait_for_matched(1, 5s));
  control.write({dds::run_command::stop, 9});
  std::atomic<int> steps{0};
  const auto start = SteadyClock::now();
  const RunState end = rt.run([&] {
    ++steps;
    return true;
  });
  EXPECT_EQ(end, RunState::stopped);
  EXPECT_GE(steps.load(), 1);
  EXPECT_LT(SteadyClock::now() - start, 2s);
}

}  // namespace
}  // namespace upwash::service
