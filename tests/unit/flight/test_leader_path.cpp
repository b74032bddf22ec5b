#include "upwash/flight/leader_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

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

TEST(LeaderPath, TurnIsAConstantRateArcBetweenStraightLegs) {
  const double V = 152.0, rate = 3.0 * std::numbers::pi / 180.0;
  auto path = make_turn_path(V, Eigen::Vector3d(0.0, 0.0, 1000.0), rate, 30.0, 30.0);
  EXPECT_DOUBLE_EQ(path->pose_at(29.0).yaw_rad, 0.0);
  EXPECT_NEAR(path->pose_at(45.0).yaw_rad, 15.0 * rate, 1e-12);
  EXPECT_NEAR(path->pose_at(100.0).yaw_rad, std::numbers::pi / 2.0, 1e-12) << "3 deg/s for 30 s: 90 deg";
  for (double t : {10.0, 30.0, 31.0, 45.0, 60.0, 80.0}) {
    const double h = 1e-5;
    const Eigen::Vector3d d = path->pose_at(t + h).position_m - path->pose_at(t - h).position_m;
    EXPECT_NEAR(d.norm() / (2 * h), V, 1e-4) << "constant speed at " << t;
    EXPECT_NEAR(path->pose_at(t).yaw_rad, std::atan2(d.y(), d.x()), 1e-6) << "heading along the path at " << t;
  }
  // During the turn the leader stays on its circle: radius V / rate about (V t0, V / rate).
  const Eigen::Vector2d centre(V * 30.0, V / rate);
  for (double t : {35.0, 50.0})
    EXPECT_NEAR((path->pose_at(t).position_m.head<2>() - centre).norm(), V / rate, 1e-6) << t;
  EXPECT_EQ(path->pose_at(100.0).position_m.z(), 1000.0);
}
