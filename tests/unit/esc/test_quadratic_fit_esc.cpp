// The quadratic peak-seeking ESC (qls): converges where the measured cost is noisy, and no input
// moves its command out of the envelope.
#include "test_support.hpp"

#include "upwash/esc/controllers.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace upwash::esc;
using namespace upwash::esc::test;

namespace {

/// The own induced drag of the paper's aircraft, C_L^2 / (pi e0 AR), which the noise levels are
/// fractions of (upwash::aero::AircraftParams{}.own_induced_drag(), rounded).
constexpr double kOwnInducedDrag = 5.1e-3;

EnvelopeLimits left_envelope() {
  EnvelopeLimits e;
  e.y_min_m = 0.5 * kSpan_m;
  e.y_max_m = 4.0 * kSpan_m;
  return e;
}

}  // namespace

TEST(QuadraticSeeker, ConvergesOnANoisyBowl) {
  // The bowl is tilted, as the wake's is, and the cost carries 1 % of the own induced drag per
  // sample. From the paper's start, the centre must be within 0.05 b by 120 s and stay there.
  const Vec2 optimum(0.996 * kSpan_m, 0.236 * kSpan_m);
  const Eigen::Matrix2d H = (Eigen::Matrix2d() << 1e-4, 3e-5, 3e-5, 6e-4).finished();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01 * kOwnInducedDrag);
  const auto cost = [&](const Vec2& p) {
    const Vec2 d = p - optimum;
    return -2.2e-3 + 0.5 * d.dot(H * d) + noise(rng);
  };
  auto seeker = make_quadratic_seeker(QuadraticSeekerParams{}, left_envelope(), kDt_s);
  const ClosedLoopResult r =
      run_closed_loop(*seeker, cost, optimum, Vec2(2.4 * kSpan_m, 0.6 * kSpan_m), /*duration_s=*/150.0);
  double last_outside_s = 0.0;
  for (std::size_t k = 0; k < r.centres_m.size(); ++k)
    if ((r.centres_m[k] - optimum).norm() > 0.05 * kSpan_m) last_outside_s = static_cast<double>(k) * kDt_s;
  EXPECT_LT(last_outside_s, 120.0);
  EXPECT_LT(r.final_error_m, 0.05 * kSpan_m);
}

TEST(QuadraticSeeker, ConvergesOnTheStandardBowlsWithoutNoise) {
  for (const BowlCase& c : standard_bowl_cases()) {
    QuadraticBowl bowl;
    bowl.curvature_per_m2 = c.curvature_per_m2;
    auto seeker = make_quadratic_seeker(QuadraticSeekerParams{}, EnvelopeLimits{}, kDt_s);
    const ClosedLoopResult r = run_closed_loop(
        *seeker, [&](const Vec2& x) { return bowl.cost(x); }, bowl.optimum_m, c.start_m, 60.0);
    EXPECT_LT(r.max_error_last_10s_m, 0.05 * kSpan_m) << c;
  }
}

TEST(QuadraticSeeker, GarbageNeverLeavesTheEnvelope) {
  // Costs and positions the gate lets through (finite, plausible) but unrelated to any bowl, and
  // values it must refuse (NaN, inf, huge): every command stays inside the envelope box and
  // outside the separation sphere, and moves no faster than the rate cap.
  const EnvelopeLimits env = left_envelope();
  const SafetyEnvelope box(env, kDt_s);
  auto seeker = make_quadratic_seeker(QuadraticSeekerParams{}, env, kDt_s);
  seeker->reset(Vec2(2.4 * kSpan_m, 0.6 * kSpan_m));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double bad[] = {NAN, INFINITY, -INFINITY, 1e300, -1e300, 0.5, -0.9};
  Vec2 last = Vec2(2.4 * kSpan_m, 0.6 * kSpan_m);
  for (int k = 0; k < 120000; ++k) {
    Sample s{k * kDt_s, Vec2(2.0 * kSpan_m + 20.0 * u(rng), 0.3 * kSpan_m + 20.0 * u(rng)), 1e-3 * u(rng)};
    if (k % 97 == 0) s.cost = bad[(k / 97) % 7];
    if (k % 101 == 0) s.position_m.x() = bad[(k / 101) % 7];
    if (k % 5000 < 200) s.cost = 0.9 * u(rng);  // bursts of absurd but accepted costs
    const Vec2 command = seeker->step(s);
    ASSERT_TRUE(command.allFinite()) << k;
    ASSERT_TRUE(box.contains(command, 1e-9)) << k << ": " << command.transpose();
    ASSERT_LE((command - last).norm(), env.max_rate_mps * kDt_s + 1e-9) << k;
    last = command;
  }
  EXPECT_GT(seeker->counters().skipped_samples, 0u);
}

TEST(QuadraticSeeker, RefusesInvalidParameters) {
  QuadraticSeekerParams p;
  p.step_min_m = 2.0 * p.step_max_m;
  EXPECT_THROW(make_quadratic_seeker(p, EnvelopeLimits{}, kDt_s), std::invalid_argument);
  p = QuadraticSeekerParams{};
  p.fit.window_s = 0.1;
  EXPECT_THROW(make_quadratic_seeker(p, EnvelopeLimits{}, kDt_s), std::invalid_argument);
  p = QuadraticSeekerParams{};
  p.significance = 0.0;
  EXPECT_THROW(make_quadratic_seeker(p, EnvelopeLimits{}, kDt_s), std::invalid_argument);
}
