#include "upwash/flight/leader_path.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace upwash::flight;

TEST(LeaderPath, StraightAndLevel) {
  auto path = make_straight_path(152.0, Eigen::Vector3d(10.0, -3.0, 1000.0));
  const auto p = path->pose_at(2.0);
  EXPECT_DOUBLE_EQ(p.position_m.x(), 314.0);
  EXPECT_DOUBLE_EQ(p.position_m.y(), -3.0);
  EXPECT_DOUBLE_EQ(p.position_m.z(), 1000.0);
  EXPECT_DOUBLE_EQ(p.yaw_rad, 0.0);
}

TEST(LeaderPath, MeanderHeadingFollowsTheTangent) {
  auto path = make_meander_path(152.0, Eigen::Vector3d(0.0, 0.0, 1000.0), 5.0, 20.0);
  for (double t : {0.0, 3.0, 5.0, 12.5}) {
    const double h = 1e-5;
    const Eigen::Vector3d d = path->pose_at(t + h).position_m - path->pose_at(t - h).position_m;
    EXPECT_NEAR(path->pose_at(t).yaw_rad, std::atan2(d.y(), d.x()), 1e-8) << t;
  }
  EXPECT_NEAR(path->pose_at(5.0).position_m.y(), 5.0, 1e-12);
}

TEST(LeaderPath, StateCarriesTheForwardDifferenceVelocity) {
  auto path = make_meander_path(152.0, Eigen::Vector3d(0.0, 40.0, 1000.0), 5.0, 20.0);
  const double dt = 1e-3;
  const AircraftState s = path_state(*path, 3000, dt);
  EXPECT_EQ(s.pose.position_m, path->pose_at(3.0).position_m);
  EXPECT_EQ(s.velocity_mps, (path->pose_at(3.0 + dt).position_m - path->pose_at(3.0).position_m) / dt);
  EXPECT_NEAR(s.pose.position_m.y(), 40.0 + 5.0 * std::sin(2.0 * 3.14159265358979323846 * 3.0 / 20.0), 1e-12);
}
