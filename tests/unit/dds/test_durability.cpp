// TRANSIENT_LOCAL topics reach participants that join after the data was written.
#include <gtest/gtest.h>

#include "support.hpp"

namespace upwash::dds::testing {
namespace {

TEST(Durability, LateJoinerGetsEveryAircraftInfoAndTheRecentPoses) {
  const std::int32_t domain = test_domain(14);
  Participant early(options(domain, "test/early"));
  Writer<AircraftInfo> infos(early);
  Writer<Pose> poses(early);
  const std::vector<AircraftInfo> formation = {make_sample<AircraftInfo>(0), make_sample<AircraftInfo>(1),
                                               make_sample<AircraftInfo>(2)};
  for (const AircraftInfo& info : formation) infos.write(info);
  // One aircraft's poses, more than the depth: a late reader gets the newest kPerTickHistoryDepth.
  std::vector<Pose> written;
  for (int k = 0; k < kPerTickHistoryDepth + 5; ++k) {
    Pose p = make_sample<Pose>(1);
    p.tick = static_cast<std::uint64_t>(k);
    poses.write(p);
    written.push_back(p);
  }

  Participant late(options(domain, "test/late"));  // joins after everything was written
  Reader<AircraftInfo> info_reader(late);
  Reader<Pose> pose_reader(late);
  const std::vector<AircraftInfo> got = take_until(info_reader, formation.size(), 5s);
  EXPECT_TRUE(same_samples(got, formation)) << "got " << got.size() << " of " << formation.size();
  // A restarted process (or a reader that matched after the writer's first sample) picks up the
  // recent ticks: docs/PROTOCOL.md, Faults.
  const std::vector<Pose> recent(written.end() - kPerTickHistoryDepth, written.end());
  const std::vector<Pose> got_poses = take_until(pose_reader, recent.size(), 5s);
  EXPECT_TRUE(same_samples(got_poses, recent)) << "got " << got_poses.size() << " of " << recent.size();
}

TEST(Durability, LateJoinerLearnsOnlyTheLatestRunCommand) {
  const std::int32_t domain = test_domain(14);
  Participant clock(options(domain, "test/clock"));
  Writer<RunControl> control(clock);
  control.write({.command = run_command::start, .final_tick = 100});
  control.write({.command = run_command::stop, .final_tick = 100});

  Participant late(options(domain, "test/late-process"));
  Reader<RunControl> reader(late);
  const std::vector<RunControl> got = take_until(reader, 2, 300ms);
  ASSERT_EQ(got.size(), 1U) << "KEEP_LAST 1: the run's state is its latest command";
  EXPECT_EQ(got.front().command, run_command::stop);
}

}  // namespace
}  // namespace upwash::dds::testing
