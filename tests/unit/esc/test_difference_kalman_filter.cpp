// The Kalman filter over delayed differences (paper eqs. (13), (14)) on known quadratics.
#include "upwash/esc/difference_kalman_filter.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <limits>

namespace upwash::esc {
namespace {

using test::QuadraticBowl;

NewtonRaphsonFilter::Config default_nr_config() {
  return NewtonRaphsonParams{}.filter;  // the controller's defaults: the filter is tested as it is flown
}

// Dither about a fixed centre, as the ESC commands it.
Vec2 dithered(const Vec2& centre, const Dither& d, double t) { return centre + d.at(t); }

struct Recovery {
  Eigen::Vector2d g_error;  // estimate - truth at the newest point, relative to |g|
  Eigen::Vector2d h_error;  // estimate - truth, relative to each H_ii
};

Recovery run_fixed_centre(const QuadraticBowl& bowl, const Vec2& centre, const Dither& dither, double duration_s) {
  NewtonRaphsonFilter kf(default_nr_config());
  Vec2 x = centre;
  for (int k = 0; k * test::kDt_s <= duration_s; ++k) {
    x = dithered(centre, dither, k * test::kDt_s);
    kf.update(x, bowl.cost(x));
  }
  const Vec2 g = bowl.gradient(x);
  Recovery r;
  r.g_error = (kf.state().head<2>() - g) / g.norm();
  r.h_error = (kf.state().tail<2>() - bowl.curvature_per_m2).cwiseQuotient(bowl.curvature_per_m2);
  return r;
}

// The paper's dither is a circle: |x - c| is constant, so f and f + eps/2 |x - c|^2 give the same
// samples and the trace of H cannot be seen at a fixed centre (DESIGN.md 6). A second frequency
// (z at 42 rad/s: a Lissajous path, |x - c| varies) makes it observable. In closed loop the
// moving centre does the same, which is why the controllers converge with the paper's dither.
TEST(DifferenceKalmanFilter, RecoversGradientAndHessianOfQuadraticWithTwoFrequencyDither) {
  Dither two_frequencies;
  two_frequencies.omega_z_rps = 42.0;
  for (const Vec2& h : {Vec2(5e-5, 2e-4), Vec2(2e-4, 5e-5), Vec2(1e-4, 3e-4)}) {
    QuadraticBowl bowl;
    bowl.curvature_per_m2 = h;
    const Recovery r = run_fixed_centre(bowl, Vec2(13.5, 4.2), two_frequencies, 10.0);
    SCOPED_TRACE(testing::Message() << "H = " << h.transpose());
    // Tolerances: g within 2 % of |g| (a 2 % gradient error moves a Newton step by 2 %),
    // H within 5 % per entry (the step size scales with 1/H).
    EXPECT_LT(r.g_error.cwiseAbs().maxCoeff(), 0.02) << r.g_error.transpose();
    EXPECT_LT(r.h_error.cwiseAbs().maxCoeff(), 0.05) << r.h_error.transpose();
  }
}

TEST(DifferenceKalmanFilter, TraceOfHessianIsUnobservableOnThePapersCircleDither) {
  const Dither circle;  // 30 rad/s on both axes: the paper's dither
  const Vec2 centre(13.5, 4.2);
  QuadraticBowl bowl;
  const double eps = 1e-4;  // adds eps/2 |x - c|^2: same g at c, H + eps I
  const auto run = [&](const Dither& d, double extra_curvature) {
    NewtonRaphsonFilter kf(default_nr_config());
    for (int k = 0; k <= 5000; ++k) {
      const Vec2 x = dithered(centre, d, k * test::kDt_s);
      kf.update(x, bowl.cost(x) + 0.5 * extra_curvature * (x - centre).squaredNorm());
    }
    return Vec2(kf.state().tail<2>());  // the Hessian estimate
  };
  const Vec2 h_circle_a = run(circle, 0.0), h_circle_b = run(circle, eps);
  // Two bowls whose curvature differs by eps = 2x H11 look the same through the circle.
  EXPECT_LT((h_circle_a - h_circle_b).cwiseAbs().maxCoeff(), 0.01 * eps);
  Dither lissajous;
  lissajous.omega_z_rps = 42.0;
  const Vec2 h_liss_a = run(lissajous, 0.0), h_liss_b = run(lissajous, eps);
  // With a second frequency the filter sees the difference (both entries near eps).
  EXPECT_GT((h_liss_b - h_liss_a).minCoeff(), 0.8 * eps) << (h_liss_b - h_liss_a).transpose();
}

TEST(DifferenceKalmanFilter, HessianSignConventionEstimatesPlusH) {
  // The paper prints +1/2 d^2 in the row, which would make the state converge to -H.
  Dither lissajous;
  lissajous.omega_z_rps = 42.0;
  const Recovery r = run_fixed_centre(QuadraticBowl{}, Vec2(10.0, 3.0), lissajous, 5.0);
  EXPECT_LT(r.h_error.cwiseAbs().maxCoeff(), 0.5);  // +H, not -H (which would be a 200 % error)
}

TEST(DifferenceKalmanFilter, GradientOnlyFilterRecoversGradientOfPlane) {
  GradientFilter kf(ClassicEkfParams{}.filter);
  const Vec2 g_true(3e-4, -7e-4);
  const Dither d;
  for (int k = 0; k <= 2000; ++k) {
    const Vec2 x = dithered(Vec2(5.0, 1.0), d, k * test::kDt_s);
    kf.update(x, 1e-3 + g_true.dot(x));
  }
  EXPECT_LT((kf.state() - g_true).norm() / g_true.norm(), 1e-3) << kf.state().transpose();
}

TEST(DifferenceKalmanFilter, UsesTheDifferencesAvailableUntilNPlusOneSamplesAreHeld) {
  NewtonRaphsonFilter kf(default_nr_config());
  const auto s0 = kf.state();
  const QuadraticBowl bowl;
  EXPECT_FALSE(kf.update(Vec2(10.0, 3.0), bowl.cost(Vec2(10.0, 3.0))));  // no difference yet
  EXPECT_EQ(kf.state(), s0);
  EXPECT_EQ(kf.held_samples(), 1);
  EXPECT_TRUE(kf.update(Vec2(10.01, 3.0), bowl.cost(Vec2(10.01, 3.0))));  // one row
  EXPECT_NE(kf.state(), s0);
  for (int k = 2; k < 30; ++k) {
    const Vec2 x(10.0 + 0.01 * k, 3.0 + 0.004 * k * k);
    kf.update(x, bowl.cost(x));
    EXPECT_EQ(kf.held_samples(), std::min(k + 1, 11));
  }
}

TEST(DifferenceKalmanFilter, CovarianceStaysSymmetricPositiveSemiDefinite) {
  NewtonRaphsonFilter kf(default_nr_config());
  const QuadraticBowl bowl;
  const Dither d;
  for (int k = 0; k <= 20000; ++k) {
    const Vec2 x = dithered(Vec2(12.0, 3.0), d, k * test::kDt_s);
    kf.update(x, bowl.cost(x));
  }
  const auto& P = kf.covariance();
  EXPECT_EQ(P, P.transpose());
  const Eigen::SelfAdjointEigenSolver<NewtonRaphsonFilter::Covariance> eig(P);
  EXPECT_GE(eig.eigenvalues().minCoeff(), 0.0) << eig.eigenvalues().transpose();
}

TEST(DifferenceKalmanFilter, NonFiniteSamplesAreSkippedAndCountedNeverPoisonTheState) {
  NewtonRaphsonFilter kf(default_nr_config());
  const QuadraticBowl bowl;
  const Dither d;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  int fed_bad = 0;
  for (int k = 0; k <= 3000; ++k) {
    Vec2 x = dithered(Vec2(12.0, 3.0), d, k * test::kDt_s);
    double f = bowl.cost(x);
    if (k % 97 == 13) {
      const int kind = (k / 97) % 4;
      if (kind == 0) f = nan;
      if (kind == 1) f = -inf;
      if (kind == 2) x.x() = inf;
      if (kind == 3) x.y() = nan;
      ++fed_bad;
    }
    kf.update(x, f);
    ASSERT_TRUE(kf.state().allFinite()) << "tick " << k;
    ASSERT_TRUE(kf.covariance().allFinite()) << "tick " << k;
  }
  EXPECT_EQ(kf.skipped_samples(), static_cast<std::uint64_t>(fed_bad));
  // The skipped samples cost nothing: the gradient is still tracked.
  const Vec2 g = bowl.gradient(dithered(Vec2(12.0, 3.0), d, 3.0));
  EXPECT_LT((kf.state().head<2>() - g).norm() / g.norm(), 0.02);
}

TEST(DifferenceKalmanFilter, HugeFiniteCostsAndPositionsKeepTheStateFinite) {
  NewtonRaphsonFilter kf(default_nr_config());
  const QuadraticBowl bowl;
  const Dither d;
  for (int k = 0; k <= 2000; ++k) {
    Vec2 x = dithered(Vec2(12.0, 3.0), d, k * test::kDt_s);
    double f = bowl.cost(x);
    if (k % 50 == 7) f = (k % 100 == 7) ? 1e308 : -1e308;
    if (k % 50 == 31) x = Vec2(1e300, -1e300);  // squares overflow: those rows are dropped
    kf.update(x, f);
    ASSERT_TRUE(kf.state().allFinite()) << "tick " << k;
    ASSERT_TRUE(kf.covariance().allFinite()) << "tick " << k;
  }
  EXPECT_GT(kf.rejected_rows(), 0u);
  EXPECT_GT(kf.rejected_updates(), 0u);
}

TEST(DifferenceKalmanFilter, RejectsInvalidConfiguration) {
  auto c = default_nr_config();
  c.r_diag = {1e-12, 1e-12};  // neither 1 nor N entries
  EXPECT_THROW(NewtonRaphsonFilter{c}, std::invalid_argument);
  c = default_nr_config();
  c.r_diag = std::vector<double>(10, 1e-12);  // one per difference: fine
  EXPECT_NO_THROW(NewtonRaphsonFilter{c});
  c.differences = 0;
  EXPECT_THROW(NewtonRaphsonFilter{c}, std::invalid_argument);
  c = default_nr_config();
  c.q_diag[2] = -1.0;
  EXPECT_THROW(NewtonRaphsonFilter{c}, std::invalid_argument);
  c = default_nr_config();
  c.p0 = 0.0;
  EXPECT_THROW(NewtonRaphsonFilter{c}, std::invalid_argument);
}

}  // namespace
}  // namespace upwash::esc
