// Perturbation ESC (paper section 5.3, "traditional ESC"): high-pass, demodulate, integrate.
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <cmath>
#include <limits>

namespace upwash::esc {
namespace {

using test::kDt_s;
using test::kTolerance_m;
using test::QuadraticBowl;

class PerturbationConvergence : public testing::TestWithParam<test::BowlCase> {};

// Slowest of the three: the averaged loop gain is gain * (amplitude / 2) * H, 0.27 /s on the
// flattest axis here, and the 30 rad/s ripple of the demodulated signal is clipped by the rate cap.
TEST_P(PerturbationConvergence, ReachesAndHoldsTheOptimumOfTheBowl) {
  const auto& c = GetParam();
  QuadraticBowl bowl;
  bowl.curvature_per_m2 = c.curvature_per_m2;
  const EnvelopeLimits env;
  auto seeker = make_perturbation(PerturbationParams{}, env, kDt_s);
  const auto r = test::run_closed_loop(
      *seeker, [&](const Vec2& x) { return bowl.cost(x); }, bowl.optimum_m, c.start_m);
  std::cout << "[ perturbation ] " << c << ": within 0.02 b after " << r.settle_s << " s, final error "
            << r.final_error_m << " m\n";
  EXPECT_LT(r.settle_s, 50.0);
  EXPECT_LT(r.max_error_last_10s_m, kTolerance_m);
  EXPECT_LT(r.final_error_m, kTolerance_m);
  EXPECT_LE(r.max_command_step_m, env.max_rate_mps * kDt_s * (1.0 + 1e-12));
}

INSTANTIATE_TEST_SUITE_P(Bowls, PerturbationConvergence, testing::ValuesIn(test::standard_bowl_cases()));

TEST(PerturbationEsc, FirstSampleOnlyPrimesTheHighPass) {
  auto seeker = make_perturbation(PerturbationParams{}, EnvelopeLimits{}, kDt_s);
  EXPECT_EQ(seeker->name(), "perturbation");
  const Vec2 start(15.0, 4.0);
  seeker->reset(start);
  seeker->step({0.0, start, -1.5e-3});  // no step from a cost jump out of zero
  EXPECT_EQ(seeker->estimate().centre_m, start);
  EXPECT_EQ(seeker->estimate().state_size, 0);
}

TEST(PerturbationEsc, GarbageCostsAreSkippedByTheGateAndTheSearchGoesOn) {
  const QuadraticBowl bowl;
  auto seeker = make_perturbation(PerturbationParams{}, EnvelopeLimits{}, kDt_s);
  int tick = 0;
  const auto cost = [&](const Vec2& x) {
    ++tick;
    if (tick >= 1000 && tick < 1100) return (tick % 3 == 0) ? 1e308 : (tick % 3 == 1 ? -1e300 : std::nan(""));
    return bowl.cost(x);
  };
  const auto r = test::run_closed_loop(*seeker, cost, bowl.optimum_m, Vec2(14.0, 5.0));
  EXPECT_EQ(seeker->counters().skipped_samples, 100u);
  EXPECT_LT(r.max_error_last_10s_m, kTolerance_m);
}

TEST(PerturbationEsc, RestartsTheHighPassWhenACostJumpOverflows) {
  // With the gate opened, -1e308 after +1e308 overflows the high-pass; it must restart, not
  // stay NaN for ever.
  const QuadraticBowl bowl;
  PerturbationParams p;
  p.gate.max_abs_cost = std::numeric_limits<double>::infinity();
  auto seeker = make_perturbation(p, EnvelopeLimits{}, kDt_s);
  int tick = 0;
  const auto cost = [&](const Vec2& x) {
    ++tick;
    if (tick == 1000) return 1e308;
    if (tick == 1001) return -1e308;
    return bowl.cost(x);
  };
  const auto r = test::run_closed_loop(*seeker, cost, bowl.optimum_m, Vec2(14.0, 5.0));
  // +1e308: the centre step overflows and is dropped; -1e308 next: the high-pass overflows and restarts.
  EXPECT_EQ(seeker->counters().rejected_updates, 2u);
  EXPECT_LT(r.max_error_last_10s_m, kTolerance_m);
}

TEST(PerturbationEsc, RejectsInvalidParameters) {
  PerturbationParams p;
  p.highpass_rps = 0.0;
  EXPECT_THROW(make_perturbation(p, EnvelopeLimits{}, kDt_s), std::invalid_argument);
  p = PerturbationParams{};
  p.gain = 0.0;
  EXPECT_THROW(make_perturbation(p, EnvelopeLimits{}, kDt_s), std::invalid_argument);
}

}  // namespace
}  // namespace upwash::esc
