#include "upwash/flight/follower.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

TEST(ReferenceFilter, TauZeroIsThePredictedPoseItself) {
  const flight::AircraftState start{{Eigen::Vector3d(0.0, 5.0, 1000.0), 0.1}, Eigen::Vector3d(152.0, 0.0, 0.0)};
  flight::ReferenceFilter none(0.0, start);
  const aero::AircraftPose p{Eigen::Vector3d(0.2, 5.3, 1000.1), 0.1};
  const flight::AircraftState r = none.step(p, Eigen::Vector3d(150.0, 1.0, 0.0), 1e-3);
  EXPECT_EQ(r.pose.position_m, p.position_m);
  EXPECT_EQ(r.velocity_mps, Eigen::Vector3d(150.0, 1.0, 0.0));
  EXPECT_THROW(flight::ReferenceFilter(-0.1, start), std::invalid_argument);
}

TEST(ReferenceFilter, TracksConstantVelocityWithoutLagAndSmoothsADither) {
  // The followed aircraft flies at 152 m/s with the ESC's dither (0.003 b at 30 rad/s) on y:
  // the reference keeps up with its motion (no lag of v tau = 152 m) and its dither shrinks.
  const double dt = 1e-3, amplitude_m = 0.027432, omega_rps = 30.0;
  const Eigen::Vector3d v(152.0, 0.0, 0.0), p0(0.0, 10.0, 1000.0);
  flight::ReferenceFilter filter(1.0, {{p0, 0.0}, v});
  double worst_m = 0.0;
  for (std::uint64_t k = 1; k <= 4000; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Eigen::Vector3d dither(0.0, amplitude_m * std::sin(omega_rps * t), 0.0);
    const Eigen::Vector3d dither_v(0.0, amplitude_m * omega_rps * std::cos(omega_rps * t), 0.0);
    const flight::AircraftState r = filter.step({p0 + v * t + dither, 0.0}, v + dither_v, dt);
    if (k > 2000) worst_m = std::max(worst_m, (r.pose.position_m - (p0 + v * t)).norm());
  }
  EXPECT_LT(worst_m, 0.2 * amplitude_m) << "the dither passes the filter";
  EXPECT_GT(worst_m, 0.0);
}

TEST(Follower, NoiseIsCounterBasedStandardNormal) {
  // A pure function of (seed, n): the same value however often or in which order it is asked.
  EXPECT_EQ(flight::measurement_noise(5, 123), flight::measurement_noise(5, 123));
  EXPECT_NE(flight::measurement_noise(5, 123), flight::measurement_noise(6, 123));
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double x = flight::measurement_noise(17, static_cast<std::uint64_t>(k));
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

TEST(Follower, MeasurementIsTruthPlusNoiseOfSampleNPlusTheDrift) {
  auto path = flight::make_straight_path(152.0, Eigen::Vector3d::Zero());
  const aero::AircraftParams params;
  flight::Follower f("f", params, {-27, 20, 5}, flight::make_ideal_autopilot(), 1e-4, 99, at(*path, 0), params, 0.0,
                     2e-7);
  for (std::uint64_t n = 0; n < 5; ++n)
    EXPECT_DOUBLE_EQ(f.measure(-1e-3), -1e-3 + 2e-7 * static_cast<double>(n) + 1e-4 * flight::measurement_noise(99, n));
}
