// Classic EKF ESC (paper section 5.3): gradient-only EKF, centre integrated per second.
#include "test_support.hpp"
#include "upwash/esc/difference_kalman_filter.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace upwash::esc {
namespace {

using test::kDt_s;
using test::kTolerance_m;
using test::QuadraticBowl;

class ClassicEkfConvergence : public testing::TestWithParam<test::BowlCase> {};

TEST_P(ClassicEkfConvergence, ReachesAndHoldsTheOptimumOfTheBowl) {
  const auto& c = GetParam();
  QuadraticBowl bowl;
  bowl.curvature_per_m2 = c.curvature_per_m2;
  const EnvelopeLimits env;
  auto seeker = make_classic_ekf(ClassicEkfParams{}, env, kDt_s);
  const auto r = test::run_closed_loop(
      *seeker, [&](const Vec2& x) { return bowl.cost(x); }, bowl.optimum_m, c.start_m);
  std::cout << "[ classic ] " << c << ": within 0.02 b after " << r.settle_s << " s, final error " << r.final_error_m
            << " m\n";
  EXPECT_LT(r.settle_s, 50.0);
  EXPECT_LT(r.max_error_last_10s_m, kTolerance_m);
  EXPECT_LT(r.final_error_m, kTolerance_m);
  EXPECT_LE(r.max_command_step_m, env.max_rate_mps * kDt_s * (1.0 + 1e-12));
}

INSTANTIATE_TEST_SUITE_P(Bowls, ClassicEkfConvergence, testing::ValuesIn(test::standard_bowl_cases()));

TEST(ClassicEkfEsc, IntegratesTheGradientPerSecond) {
  // The first sample gives the filter no difference, so the state is still s0 and the centre
  // moves by -gain * s0 * dt: per second with positions in metres (DESIGN.md 6), not per tick.
  for (const double dt : {1e-3, 2e-3}) {
    const ClassicEkfParams p;
    auto seeker = make_classic_ekf(p, EnvelopeLimits{}, dt);
    const Vec2 start(15.0, 4.0);
    seeker->reset(start);
    seeker->step({0.0, start, -1e-3});
    const Vec2 expected = start - p.gain * p.filter.s0 * dt;
    EXPECT_NEAR((seeker->estimate().centre_m - expected).norm(), 0.0, 1e-12) << "dt = " << dt;
  }
}

TEST(ClassicEkfEsc, EstimateIsTheGradientFilterFedWithTheMeasuredSamples) {
  const ClassicEkfParams p;
  auto seeker = make_classic_ekf(p, EnvelopeLimits{}, kDt_s);
  EXPECT_EQ(seeker->name(), "classic");
  GradientFilter reference(p.filter);
  const QuadraticBowl bowl;
  Vec2 x(15.0, 4.0);
  seeker->reset(x);
  for (int k = 0; k < 300; ++k) {
    reference.update(x, bowl.cost(x));
    x = seeker->step({k * kDt_s, x, bowl.cost(x)});
  }
  const Estimate e = seeker->estimate();
  EXPECT_EQ(e.state_size, 2);
  EXPECT_EQ(e.state.head<2>(), reference.state());
  EXPECT_EQ(e.covariance.head<2>(), reference.covariance().diagonal());
  EXPECT_TRUE((e.covariance.head<2>().array() > 0.0).all());
  EXPECT_EQ(e.covariance.tail<2>(), Eigen::Vector2d::Zero());  // unused entries
  EXPECT_EQ(e.state.tail<2>(), Eigen::Vector2d::Zero());
}

TEST(ClassicEkfEsc, RejectsInvalidParameters) {
  ClassicEkfParams p;
  p.gain = -1.0;
  EXPECT_THROW(make_classic_ekf(p, EnvelopeLimits{}, kDt_s), std::invalid_argument);
  p = ClassicEkfParams{};
  p.filter.differences = 0;
  EXPECT_THROW(make_classic_ekf(p, EnvelopeLimits{}, kDt_s), std::invalid_argument);
}

}  // namespace
}  // namespace upwash::esc
