// The service executables as processes: their command lines, and upwash-esc against a stand-in
// follower and recorder over DDS (inside tests/netns-run).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <limits>

#include "child.hpp"
#include "upwash/dds/dds.hpp"
#include "upwash/service/names.hpp"
#include "upwash/service/runtime.hpp"
#include "upwash/sim/factory.hpp"

namespace upwash::service {
namespace {

using namespace std::chrono_literals;
using testing::Child;
using testing::ScenarioFile;

const ScenarioFile& scenario() {
  static const ScenarioFile file(config::to_yaml(config::paper_single_scenario()));
  return file;
}

long lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

struct Expectation {
  std::string program;
  std::vector<std::string> args;
  std::string says;  ///< part of the one line on stderr
};

TEST(ServiceFlags, BadArgumentsExitTwoWithOneLineBeforeJoiningDds) {
  const std::string s = scenario().str();
  const config::Scenario sc = config::paper_single_scenario();
  const std::vector<Expectation> cases = {
      {UPWASH_UAV, {}, "--scenario is required"},
      {UPWASH_UAV, {"--scenario", s}, "--id is required"},
      {UPWASH_UAV, {"--scenario", s, "--id", "nobody"}, "--id nobody: no such aircraft"},
      {UPWASH_UAV, {"--scenario", s, "--id", sc.leaders.front().id, "--fault", "bogus"}, "--fault bogus: unknown fault"},
      {UPWASH_UAV, {"--scenario", s, "--id", sc.leaders.front().id, "--fault", "crash-at=soon"}, "--fault crash-at=soon"},
      {UPWASH_UAV, {"--scenario", s, "--id", sc.leaders.front().id, "--domain", "300"}, "--domain"},
      {UPWASH_UAV, {"--scenario", "/nonexistent.yaml", "--id", sc.leaders.front().id}, "/nonexistent.yaml"},
      {UPWASH_ESC, {"--scenario", s, "--id", sc.leaders.front().id}, "no such follower"},
      {UPWASH_WAKE, {"--scenario", s, "--shard", "2", "--shards", "2"}, "--shard 2: must be 0..1"},
      {UPWASH_WAKE, {"--scenario", s, "--shards", "0"}, "--shards 0: must be at least 1"},
      {UPWASH_CLOCK, {"--scenario", s, "--window", "9"}, "--window 9: must be 1..8"},
      {UPWASH_CLOCK, {"--scenario", s, "--shards", "0"}, "--shards 0"},
      {UPWASH_RECORDER, {"--scenario", s}, "--out is required"},
      {UPWASH_RECORDER, {"--scenario", s, "--out", "/proc/upwash-cannot-be-here"}, "--out: "},
  };
  for (const Expectation& e : cases) {
    Child child(e.program, e.args);
    const auto code = child.wait(10s);
    const std::string err = child.err();
    SCOPED_TRACE(e.program + " " + ::testing::PrintToString(e.args));
    ASSERT_TRUE(code.has_value()) << "still running (joined DDS?)";
    EXPECT_EQ(*code, 2);
    EXPECT_EQ(lines(err), 1) << err;
    EXPECT_NE(err.find(e.says), std::string::npos) << err;
  }
}

TEST(ServiceFlags, EveryServiceHasHelp) {
  for (const char* program : {UPWASH_UAV, UPWASH_ESC, UPWASH_WAKE, UPWASH_CLOCK, UPWASH_RECORDER}) {
    Child child(program, {"--help"});
    SCOPED_TRACE(program);
    EXPECT_EQ(child.wait(10s), std::optional<int>(0));
    EXPECT_NE(child.out().find("--scenario"), std::string::npos) << child.out();
    EXPECT_NE(child.out().find("--domain"), std::string::npos);
  }
  Child uav(UPWASH_UAV, {"--help"});
  ASSERT_EQ(uav.wait(10s), std::optional<int>(0));
  EXPECT_NE(uav.out().find("crash-at=TICK"), std::string::npos) << "the test-only faults are documented";
}

/// Takes from `reader` until `count` samples came or `timeout` passed.
template <class Msg>
std::vector<Msg> take_until(dds::Reader<Msg>& reader, std::size_t count, std::chrono::milliseconds timeout = 5000ms) {
  std::vector<Msg> got;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    reader.wait(20ms);
    reader.take(got);
  }
  return got;
}

/// The readers an upwash-esc waits for before it says ready: its follower's (commands in its
/// partition) and the recorder's (commands in every partition, states), plus Progress.
struct EscPeers {
  EscPeers(int domain, const std::string& follower_id)
      : test({.domain_id = domain, .name = "test/esc-peers"}),
        commands(test, dds::EndpointOptions{follower_partition(follower_id)}),
        recorded_commands(test, dds::EndpointOptions{std::string(kAllFollowerPartitions)}),
        states(test),
        progress(test) {}
  dds::Participant test;
  dds::Reader<dds::EscCommand> commands;
  dds::Reader<dds::EscCommand> recorded_commands;
  dds::Reader<dds::EscState> states;
  dds::Reader<dds::Progress> progress;
};

TEST(EscProcess, StepsLikeTheInProcessControllerDropsInvalidSamplesAndStopsOnSigterm) {
  const config::Scenario sc = config::paper_single_scenario();
  const config::FollowerSpec& f = sc.followers.front();
  constexpr int kDomain = 21;
  Child esc(UPWASH_ESC, {"--scenario", scenario().str(), "--domain", std::to_string(kDomain), "--id", f.id});

  EscPeers peers(kDomain, f.id);
  auto& [test, commands, recorded_commands, states, progress] = peers;
  dds::Writer<dds::DragSample> samples(test, dds::EndpointOptions{follower_partition(f.id)});

  const std::vector<dds::Progress> ready = take_until(progress, 1, 20s);
  ASSERT_FALSE(ready.empty()) << "upwash-esc never said ready: " << esc.err();
  EXPECT_EQ(ready.front().participant, esc_name(f.id));
  EXPECT_EQ(ready.front().tick_done, 0U);
  ASSERT_TRUE(samples.wait_for_matched(1, 5s));

  dds::DragSample s{f.id, 0, 0.0, f.start_m.x(), f.start_m.y(), f.start_m.z(), -1.8e-4, -1.8e-4, -4e-3};
  dds::DragSample bad = s;
  bad.cost = std::numeric_limits<double>::quiet_NaN();
  samples.write(bad);  // non-finite: dropped
  samples.write(s);
  samples.write(s);  // tick 0 again: from the past
  dds::DragSample other = s;
  other.follower_id = "nobody";
  samples.write(other);  // not in the scenario

  const std::vector<dds::EscCommand> got = take_until(commands, 1);
  ASSERT_EQ(got.size(), 1U) << esc.err();
  const auto seeker = sim::make_seeker(f, sc.dt_s);
  const Eigen::Vector2d expected = seeker->step({0.0, Eigen::Vector2d(s.rel_y_m, s.rel_z_m), s.cost});
  EXPECT_EQ(got[0].follower_id, f.id);
  EXPECT_EQ(got[0].tick, 1U) << "the command for the tick after the sample's";
  EXPECT_EQ(got[0].rel_y_m, expected.x());
  EXPECT_EQ(got[0].rel_z_m, expected.y());
  EXPECT_EQ(take_until(recorded_commands, 1).size(), 1U);
  const std::vector<dds::EscState> state = take_until(states, 1);
  ASSERT_EQ(state.size(), 1U);
  EXPECT_EQ(state[0].tick, 0U);
  EXPECT_EQ(state[0].covariance[0], seeker->estimate().covariance[0]);
  EXPECT_TRUE(take_until(commands, 1, 300ms).empty()) << "one command for one valid sample";

  esc.signal(SIGTERM);
  EXPECT_EQ(esc.wait(10s), std::optional<int>(0)) << esc.err();
  const std::string err = esc.err();
  EXPECT_NE(err.find("dropped upwash/DragSample sample (non-finite value)"), std::string::npos) << err;
  EXPECT_NE(err.find("dropped 1 upwash/DragSample samples (non-finite value)"), std::string::npos) << err;
  EXPECT_NE(err.find("dropped 1 upwash/DragSample samples (tick from the past)"), std::string::npos) << err;
  EXPECT_NE(err.find("dropped 1 upwash/DragSample samples (id not in the scenario)"), std::string::npos) << err;
}

}  // namespace
}  // namespace upwash::service

namespace upwash::service {
namespace {

TEST(PeerSilence, ALockstepServiceWaitsForAMissingClockThenGivesUp) {
  config::Scenario sc = config::paper_single_scenario();
  sc.recovery.missing_timeout_s = 2.5;
  const ScenarioFile file(config::to_yaml(sc));
  const config::FollowerSpec& f = sc.followers.front();
  constexpr int kDomain = 22;
  Child esc(UPWASH_ESC, {"--scenario", file.str(), "--domain", std::to_string(kDomain), "--id", f.id});
  EscPeers peers(kDomain, f.id);
  dds::Writer<dds::RunControl> control(peers.test);  // playing the clock
  ASSERT_FALSE(take_until(peers.progress, 1, 20s).empty()) << "upwash-esc never said ready: " << esc.err();
  auto play_clock_for = [&](std::chrono::milliseconds span) {
    const auto until = SteadyClock::now() + span;
    while (SteadyClock::now() < until) {
      control.write({dds::run_command::start, sc.ticks() - 1});
      std::this_thread::sleep_for(kRunControlRepeat);
    }
  };

  // The clock repeats the start: the ESC goes on.
  play_clock_for(2 * kPeerSilence);
  EXPECT_FALSE(esc.wait(10ms).has_value()) << "gave up while the clock was there: " << esc.err();

  // The clock is missing for less than recovery.missing_timeout_s (a restart): the ESC waits.
  std::this_thread::sleep_for(kPeerSilence + 500ms);
  EXPECT_FALSE(esc.wait(10ms).has_value()) << "gave up on a clock missing for 1.5 s: " << esc.err();
  play_clock_for(2 * kPeerSilence);
  EXPECT_FALSE(esc.wait(10ms).has_value()) << esc.err();
  EXPECT_NE(esc.err().find("waiting for it, at most 2.5 s"), std::string::npos) << esc.err();
  EXPECT_NE(esc.err().find("the clock is back"), std::string::npos) << esc.err();

  // The clock falls silent for good: the ESC fails the lockstep run after the timeout.
  const auto silent_from = SteadyClock::now();
  const std::optional<int> code = esc.wait(8s);
  ASSERT_TRUE(code.has_value()) << "still running 8 s after the clock went silent";
  EXPECT_EQ(*code, 1);
  EXPECT_GE(SteadyClock::now() - silent_from, 2500ms - kRunControlRepeat);
  EXPECT_NE(esc.err().find("heard nothing from the clock for 2.5"), std::string::npos) << esc.err();
}

}  // namespace
}  // namespace upwash::service
