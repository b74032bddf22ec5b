#include "upwash/flight/follower.hpp"

#include <gtest/gtest.h>

using namespace upwash;

namespace {
/// A leader's state at tick k of a path, as its Pose sample says.
flight::AircraftState at(const flight::LeaderPath& path, std::uint64_t k) { return flight::path_state(path, k, 1e-3); }
}  // namespace

TEST(Follower, HoldsItsCommandedOffsetInTheFollowedFrame) {
  auto path = flight::make_meander_path(152.0, Eigen::Vector3d(0.0, 0.0, 1000.0), 3.0, 10.0);
  const aero::AircraftParams params;
  const Eigen::Vector3d start(-27.432, 20.0, 5.0);
  flight::Follower f("f1", params, start, flight::make_ideal_autopilot(), 0.0, 1, at(*path, 0), params);
  EXPECT_LT((f.relative_position() - start).norm(), 1e-9);
  EXPECT_EQ(f.state().velocity_mps, at(*path, 0).velocity_mps) << "at tick 0 it moves with the aircraft ahead";
  const double dt = 1e-3;
  for (std::uint64_t k = 1; k <= 1000; ++k) {
    const flight::AircraftState ahead = at(*path, k - 1);  // Pose(k - 1): the one-tick lag
    f.step({21.0, 4.0}, flight::predict_pose(ahead, k - 1, k, dt), ahead.velocity_mps, dt);
  }
  EXPECT_LT((f.relative_position() - Eigen::Vector3d(start.x(), 21.0, 4.0)).norm(), 1e-9);
  // Its offset from where the leader really is at tick 1000 differs by the dead-reckoning error only
  // (the meander curves within one tick: well under a millimetre).
  const Eigen::Vector3d truth = aero::world_to_body(at(*path, 1000).pose, params.alpha_rad, f.state().pose.position_m);
  EXPECT_LT((truth - Eigen::Vector3d(start.x(), 21.0, 4.0)).norm(), 1e-3);
  EXPECT_GT((truth - Eigen::Vector3d(start.x(), 21.0, 4.0)).norm(), 0.0);
}

TEST(Follower, PredictsTheFollowedPoseByDeadReckoning) {
  const flight::AircraftState s{{Eigen::Vector3d(1.0, 2.0, 3.0), 0.25}, Eigen::Vector3d(100.0, -10.0, 1.0)};
  const aero::AircraftPose p = flight::predict_pose(s, 7, 10, 1e-3);
  EXPECT_EQ(p.position_m, Eigen::Vector3d(1.0, 2.0, 3.0) + Eigen::Vector3d(100.0, -10.0, 1.0) * 3e-3);
  EXPECT_EQ(p.yaw_rad, 0.25);
  EXPECT_EQ(flight::predict_pose(s, 7, 7, 1e-3).position_m, s.pose.position_m);
}

TEST(Follower, NoiseStreamIsSeededPerFollower) {
  auto path = flight::make_straight_path(152.0, Eigen::Vector3d::Zero());
  const aero::AircraftParams params;
  auto make = [&](const std::string& id) {
    return flight::Follower(id, params, {-27, 20, 5}, flight::make_ideal_autopilot(), 1e-4, flight::stream_seed(7, id),
                            at(*path, 0), params);
  };
  flight::Follower a = make("f1"), a2 = make("f1"), b = make("f2");
  const double ma = a.measure(0.0), ma2 = a2.measure(0.0), mb = b.measure(0.0);
  EXPECT_EQ(ma, ma2) << "same seed and id: same stream";
  EXPECT_NE(ma, mb) << "another id: another stream";
  EXPECT_NE(ma, 0.0);
  flight::Follower quiet("q", params, {-27, 20, 5}, flight::make_ideal_autopilot(), 0.0, 1, at(*path, 0), params);
  EXPECT_EQ(quiet.measure(-1e-3), -1e-3);
}
