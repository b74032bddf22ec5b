// Newton-Raphson ESC (paper eqs. (10), (11), (12), (13), (14), (15)) on quadratic bowls, and its Hessian guard.
#include "test_support.hpp"
#include "upwash/esc/difference_kalman_filter.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace upwash::esc {
namespace {

using test::kDt_s;
using test::kTolerance_m;
using test::QuadraticBowl;

class NewtonRaphsonConvergence : public testing::TestWithParam<test::BowlCase> {};

// Paper parameters (gamma, N, dither, s0, P0) and the default Q, R; the ideal Newton rate gamma
// per tick gives ln(13.8 m / 0.18 m) / 0.4 s^-1 ~ 11 s from the farthest start.
TEST_P(NewtonRaphsonConvergence, ReachesAndHoldsTheOptimumOfTheBowl) {
  const auto& c = GetParam();
  QuadraticBowl bowl;
  bowl.curvature_per_m2 = c.curvature_per_m2;
  const EnvelopeLimits env;
  auto seeker = make_newton_raphson(NewtonRaphsonParams{}, env, kDt_s);
  const auto r = test::run_closed_loop(
      *seeker, [&](const Vec2& x) { return bowl.cost(x); }, bowl.optimum_m, c.start_m);
  std::cout << "[ nr ] " << c << ": within 0.02 b after " << r.settle_s << " s, final error " << r.final_error_m
            << " m\n";
  EXPECT_LT(r.settle_s, 50.0);  // converged, and stayed for the last 10 s
  EXPECT_LT(r.max_error_last_10s_m, kTolerance_m);
  EXPECT_LT(r.final_error_m, kTolerance_m);
  EXPECT_LE(r.max_command_step_m, env.max_rate_mps * kDt_s * (1.0 + 1e-12));
}

INSTANTIATE_TEST_SUITE_P(Bowls, NewtonRaphsonConvergence, testing::ValuesIn(test::standard_bowl_cases()));

TEST(NewtonRaphsonEsc, ConvergesWithTheTwoFrequencyDitherToo) {
  const QuadraticBowl bowl;
  NewtonRaphsonParams p;
  p.dither.omega_z_rps = 42.0;
  auto seeker = make_newton_raphson(p, EnvelopeLimits{}, kDt_s);
  const auto r = test::run_closed_loop(
      *seeker, [&](const Vec2& x) { return bowl.cost(x); }, bowl.optimum_m,
      Vec2(2.4 * test::kSpan_m, 0.6 * test::kSpan_m));
  EXPECT_LT(r.settle_s, 50.0);
  EXPECT_LT(r.max_error_last_10s_m, kTolerance_m);
  // Once H is learnt the estimate matches the bowl (the moving centre made it observable).
  const Estimate e = seeker->estimate();
  EXPECT_NEAR(e.state[2], bowl.curvature_per_m2.x(), 0.1 * bowl.curvature_per_m2.x());
  EXPECT_NEAR(e.state[3], bowl.curvature_per_m2.y(), 0.1 * bowl.curvature_per_m2.y());
}

TEST(NewtonRaphsonStep, SaddleFreeGoesAgainstTheGradientWhateverTheCurvatureSign) {
  const Vec2 g(2e-4, -1e-4);
  for (const Vec2& h : {Vec2(5e-5, 2e-4), Vec2(-5e-5, 2e-4), Vec2(-5e-5, -2e-4)}) {
    const Vec2 step = newton_raphson_step(g, h, 4e-4, HessianGuard::SaddleFree, 1e-6);
    EXPECT_LT(step.dot(g), 0.0) << "H = " << h.transpose();
    EXPECT_NEAR(step.x(), -4e-4 * g.x() / std::abs(h.x()), 1e-15);
    EXPECT_NEAR(step.y(), -4e-4 * g.y() / std::abs(h.y()), 1e-15);
  }
}

TEST(NewtonRaphsonStep, RawIsThePapersStepAndPointsUphillWhereCurvatureIsNegative) {
  // Documented behaviour of HessianGuard::Raw: -gamma g / H. With H11 < 0 (the paper's own start)
  // the lateral step goes along the gradient: uphill, towards a maximum.
  const Vec2 g(2e-4, -1e-4);
  const Vec2 step = newton_raphson_step(g, Vec2(-5e-5, 2e-4), 4e-4, HessianGuard::Raw, 1e-6);
  EXPECT_GT(step.x() * g.x(), 0.0);
  EXPECT_NEAR(step.x(), -4e-4 * g.x() / -5e-5, 1e-15);
  EXPECT_LT(step.y() * g.y(), 0.0);
  // Both guards agree where the curvature is positive.
  const Vec2 h(5e-5, 2e-4);
  EXPECT_EQ(newton_raphson_step(g, h, 4e-4, HessianGuard::Raw, 1e-6),
            newton_raphson_step(g, h, 4e-4, HessianGuard::SaddleFree, 1e-6));
}

TEST(NewtonRaphsonStep, FloorBoundsTheStepWhereTheCurvatureEstimateCrossesZero) {
  const Vec2 g(2e-4, -1e-4);
  for (const auto guard : {HessianGuard::SaddleFree, HessianGuard::Raw}) {
    const Vec2 step = newton_raphson_step(g, Vec2(0.0, 1e-9), 4e-4, guard, 1e-6);
    EXPECT_TRUE(step.allFinite());
    EXPECT_NEAR(step.x(), -4e-4 * g.x() / 1e-6, 1e-12);
    EXPECT_NEAR(step.y(), -4e-4 * g.y() / 1e-6, 1e-12);
  }
}

// A ridge along y (negative lateral curvature, as around the paper's start) and a valley in z.
struct Ridge {
  double y_ridge_m = 2.0, h_y_per_m2 = -5e-5, z_opt_m = 2.2, h_z_per_m2 = 2e-4;
  double cost(const Vec2& x) const {
    const double dy = x.x() - y_ridge_m, dz = x.y() - z_opt_m;
    return -2e-3 + 0.5 * (h_y_per_m2 * dy * dy + h_z_per_m2 * dz * dz);
  }
};

TEST(NewtonRaphsonEsc, SaddleFreeGoesDownhillFromNegativeCurvatureRawClimbsToTheRidge) {
  const Ridge ridge;
  const Vec2 start(6.0, 4.0);
  const auto run = [&](HessianGuard guard) {
    NewtonRaphsonParams p;
    p.guard = guard;
    auto seeker = make_newton_raphson(p, EnvelopeLimits{}, kDt_s);
    return test::run_closed_loop(
        *seeker, [&](const Vec2& x) { return ridge.cost(x); }, Vec2(ridge.y_ridge_m, ridge.z_opt_m), start, 3.0);
  };
  const auto saddle_free = run(HessianGuard::SaddleFree);
  const auto raw = run(HessianGuard::Raw);
  const double f0 = ridge.cost(start);
  // Saddle-free: the cost at the centre falls, the centre moves away from the ridge.
  EXPECT_LT(ridge.cost(saddle_free.centres_m.back()), f0 - 1e-4);
  EXPECT_GT(saddle_free.centres_m.back().x(), start.x() + 1.0);
  // Raw (documented, not for flight): the lateral Newton step seeks the stationary point, which
  // here is the maximum along y; the centre closes on the ridge.
  EXPECT_LT(std::abs(raw.centres_m.back().x() - ridge.y_ridge_m), 0.5 * std::abs(start.x() - ridge.y_ridge_m));
  // Both close on the valley in z (at the Newton rate gamma: e^-1.2 of the offset after 3 s).
  for (const auto* r : {&saddle_free, &raw})
    EXPECT_LT(std::abs(r->centres_m.back().y() - ridge.z_opt_m), 0.5 * std::abs(start.y() - ridge.z_opt_m));
}

TEST(NewtonRaphsonEsc, ThePapersStartStateWithNegativeH11StillMovesDownhill) {
  // s0 of section 5.2 has H11 < 0 while this bowl is convex: the guard must not walk uphill
  // while the filter learns.
  const QuadraticBowl bowl;
  const NewtonRaphsonParams p;
  ASSERT_LT(p.filter.s0[2], 0.0);
  auto seeker = make_newton_raphson(p, EnvelopeLimits{}, kDt_s);
  const auto r = test::run_closed_loop(
      *seeker, [&](const Vec2& x) { return bowl.cost(x); }, bowl.optimum_m,
      Vec2(2.4 * test::kSpan_m, 0.6 * test::kSpan_m), 2.0);
  double previous = bowl.cost(r.centres_m.front());
  for (std::size_t k = 250; k < r.centres_m.size(); k += 250) {  // every 0.25 s
    const double f = bowl.cost(r.centres_m[k]);
    EXPECT_LT(f, previous) << "t = " << static_cast<double>(k) * kDt_s << " s";
    previous = f;
  }
}

TEST(NewtonRaphsonEsc, EstimateIsTheFilterFedWithTheMeasuredSamples) {
  const NewtonRaphsonParams p;
  auto seeker = make_newton_raphson(p, EnvelopeLimits{}, kDt_s);
  EXPECT_EQ(seeker->name(), "nr");
  NewtonRaphsonFilter reference(p.filter);
  const QuadraticBowl bowl;
  Vec2 x(15.0, 4.0);
  seeker->reset(x);
  for (int k = 0; k < 500; ++k) {
    reference.update(x, bowl.cost(x));
    x = seeker->step({k * kDt_s, x, bowl.cost(x)});
  }
  const Estimate e = seeker->estimate();
  EXPECT_EQ(e.state_size, 4);
  EXPECT_EQ(e.state, reference.state());
  EXPECT_EQ(e.covariance, reference.covariance().diagonal());  // what J (eq. (30)) sums
  EXPECT_TRUE((e.covariance.array() > 0.0).all());
  EXPECT_TRUE((e.covariance.array() < p.filter.p0).all());  // it learnt something
  // reset() returns the estimator to s0, P0.
  seeker->reset(Vec2(15.0, 4.0));
  EXPECT_EQ(seeker->estimate().state, p.filter.s0);
  EXPECT_EQ(seeker->estimate().covariance, Eigen::Vector4d::Constant(p.filter.p0));
}

TEST(NewtonRaphsonEsc, RejectsInvalidParameters) {
  NewtonRaphsonParams p;
  p.gamma = 0.0;
  EXPECT_THROW(make_newton_raphson(p, EnvelopeLimits{}, kDt_s), std::invalid_argument);
  p = NewtonRaphsonParams{};
  p.hessian_floor_per_m2 = 0.0;
  EXPECT_THROW(make_newton_raphson(p, EnvelopeLimits{}, kDt_s), std::invalid_argument);
  p = NewtonRaphsonParams{};
  p.filter.r_diag = {1.0, 2.0, 3.0};
  EXPECT_THROW(make_newton_raphson(p, EnvelopeLimits{}, kDt_s), std::invalid_argument);
  EXPECT_THROW(make_newton_raphson(NewtonRaphsonParams{}, EnvelopeLimits{}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace upwash::esc
