#include "upwash/flight/autopilot.hpp"

#include <gtest/gtest.h>

using namespace upwash::flight;

TEST(IdealAutopilot, IsWhereItWasCommanded) {
  auto ap = make_ideal_autopilot();
  ap->reset({0, 0, 0});
  const Eigen::Vector3d target(3, -2, 1);
  EXPECT_EQ(ap->step(target, {152, 0, 0}, 1e-3), target);
}

TEST(SecondOrderAutopilot, TracksAStepWithinItsLimits) {
  SecondOrderParams p;
  auto ap = make_second_order_autopilot(p);
  ap->reset({0, 0, 0});
  const double dt = 1e-3;
  const Eigen::Vector3d v_ff(152, 0, 0);
  Eigen::Vector3d prev = ap->position();
  double max_rel_speed = 0.0;
  for (int k = 1; k <= 20000; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d target = v_ff * t + Eigen::Vector3d(0, 10, 0);  // a 10 m lateral step
    const Eigen::Vector3d pos = ap->step(target, v_ff, dt);
    max_rel_speed = std::max(max_rel_speed, ((pos - prev) / dt - v_ff).norm());
    prev = pos;
  }
  const Eigen::Vector3d final_target = v_ff * 20.0 + Eigen::Vector3d(0, 10, 0);
  EXPECT_LT((ap->position() - final_target).norm(), 1e-3);
  EXPECT_LE(max_rel_speed, p.rate_limit_mps + 1e-9) << "rate limit relative to the formation";
  EXPECT_GT(max_rel_speed, 0.5 * p.rate_limit_mps) << "a 10 m step should use the rate available";
}

TEST(SecondOrderAutopilot, LagsBehindTheIdealOne) {
  auto ap = make_second_order_autopilot({});
  ap->reset({0, 0, 0});
  const Eigen::Vector3d after_one_tick = ap->step({0, 1, 0}, {0, 0, 0}, 1e-3);
  EXPECT_LT(after_one_tick.y(), 1e-3) << "a jump is not followed in one tick";
}
