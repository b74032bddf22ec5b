#include "upwash/flight/follower.hpp"

#include <gtest/gtest.h>

using namespace upwash;

TEST(Follower, HoldsItsCommandedOffsetInTheLeaderFrame) {
  auto path = flight::make_meander_path(152.0, 1000.0, 3.0, 10.0);
  const aero::AircraftParams params;
  const Eigen::Vector3d start(-27.432, 20.0, 5.0);
  flight::Follower f("f1", params, start, flight::make_ideal_autopilot(), 0.0, 1, *path, params);
  EXPECT_LT((f.relative_position(0.0) - start).norm(), 1e-9);
  const double dt = 1e-3;
  for (int k = 0; k < 1000; ++k) f.step({21.0, 4.0}, (k + 1) * dt, dt);
  EXPECT_LT((f.relative_position(1.0) - Eigen::Vector3d(start.x(), 21.0, 4.0)).norm(), 1e-9);
}

TEST(Follower, NoiseStreamIsSeededPerFollower) {
  auto path = flight::make_straight_path(152.0, 0.0);
  const aero::AircraftParams params;
  auto make = [&](const std::string& id) {
    return flight::Follower(id, params, {-27, 20, 5}, flight::make_ideal_autopilot(), 1e-4, flight::stream_seed(7, id),
                            *path, params);
  };
  flight::Follower a = make("f1"), a2 = make("f1"), b = make("f2");
  const double ma = a.measure(0.0), ma2 = a2.measure(0.0), mb = b.measure(0.0);
  EXPECT_EQ(ma, ma2) << "same seed and id: same stream";
  EXPECT_NE(ma, mb) << "another id: another stream";
  EXPECT_NE(ma, 0.0);
  flight::Follower quiet("q", params, {-27, 20, 5}, flight::make_ideal_autopilot(), 0.0, 1, *path, params);
  EXPECT_EQ(quiet.measure(-1e-3), -1e-3);
}
