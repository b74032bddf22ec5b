#include "upwash/sim/metrics.hpp"

#include <gtest/gtest.h>

using namespace upwash::sim;

namespace {
/// A straight approach from (0,0) to (1,0) in `n` ticks, overshooting by `past` and settling.
std::vector<TrackPoint> approach(int n, double past) {
  std::vector<TrackPoint> track;
  for (int k = 0; k <= 3 * n; ++k) {
    double y = k <= n ? (1.0 + past) * k / n : 1.0 + past * std::max(0.0, 1.0 - double(k - n) / n);
    track.push_back({k * 0.01, {y, 0.0}, {y, 0.0}, -1e-3});
  }
  return track;
}
}  // namespace

TEST(ConvergenceMetrics, TimeIsTheStartOfTheLastStretchInside) {
  const auto track = approach(100, 0.0);
  const ConvergenceMetrics m = convergence_metrics(track, {1.0, 0.0}, 1.0, 0.025);
  EXPECT_TRUE(m.converged);
  EXPECT_NEAR(m.t_converge_s, 0.98, 1e-9);  // y = 0.98 at tick 98, the first within 0.025
  EXPECT_NEAR(m.overshoot_b, 0.0, 1e-12);
  EXPECT_NEAR(m.max_step_b, 0.01, 1e-12);
  EXPECT_NEAR(m.total_variation_b, 1.0, 1e-9);
  EXPECT_NEAR(m.mean_delta_cd_last_s, -1e-3, 1e-15);
}

TEST(ConvergenceMetrics, OvershootDelaysConvergence) {
  const auto track = approach(100, 0.1);
  const ConvergenceMetrics m = convergence_metrics(track, {1.0, 0.0}, 1.0, 0.02);
  EXPECT_NEAR(m.overshoot_b, 0.1, 1e-9);
  EXPECT_GT(m.t_converge_s, 1.5);
  EXPECT_NEAR(m.total_variation_b, 1.2, 1e-9);
}

TEST(ConvergenceMetrics, NeverInsideIsNotConverged) {
  const auto track = approach(100, 0.0);
  const ConvergenceMetrics m = convergence_metrics(track, {5.0, 0.0}, 1.0, 0.02);
  EXPECT_FALSE(m.converged);
  EXPECT_EQ(m.t_converge_s, -1.0);
  EXPECT_NEAR(m.final_error_b, 4.0, 1e-12);
}
