// The qls ESC's estimator: a windowed least-squares quadratic on the measured cost.
#include "upwash/esc/quadratic_fit.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace esc = upwash::esc;
using Eigen::Matrix2d;
using Eigen::Vector2d;

namespace {

constexpr double kDt = 1e-3;

/// A tilted bowl with the wake's scales: cost = c0 + g0.(p - p0) + 1/2 (p - p0)^T H (p - p0).
struct Bowl {
  Vector2d p0{9.1, 2.2};
  Vector2d g0{-2e-5, 3e-5};
  Matrix2d H = (Matrix2d() << 2e-4, 4e-5, 4e-5, 1e-3).finished();
  double at(const Vector2d& p) const {
    const Vector2d d = p - p0;
    return -2e-3 + g0.dot(d) + 0.5 * d.dot(H * d);
  }
};

/// The two-frequency dither of the qls ESC about p0 (0.08 b at 2.0 and 2.7 rad/s).
Vector2d dithered(const Vector2d& p0, double t) {
  const double a = 0.08 * 9.144;
  return p0 + Vector2d(a * std::sin(2.0 * t), a * std::cos(2.7 * t));
}

/// The fit's gradient at p0 after `seconds` of dithered samples with noise `sigma`.
Vector2d fitted_gradient(double window_s, double seconds, double sigma, unsigned seed) {
  const Bowl bowl;
  esc::QuadraticFit fit({0.05, window_s, false}, kDt);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int k = 0; k < static_cast<int>(seconds / kDt); ++k) {
    const Vector2d p = dithered(bowl.p0, k * kDt);
    fit.add(k * kDt, p, bowl.at(p) + noise(rng));
  }
  const auto m = fit.fit();
  EXPECT_TRUE(m.has_value());
  return m ? m->gradient_at(bowl.p0) : Vector2d::Constant(1e9);
}

}  // namespace

TEST(QuadraticFit, RecoversAnExactBowl) {
  const Bowl bowl;
  esc::QuadraticFit fit({0.05, 6.0, false}, kDt);
  for (int k = 0; k < 8000; ++k) {
    const Vector2d p = dithered(bowl.p0 + Vector2d(0.3, -0.2), k * kDt);
    fit.add(k * kDt, p, bowl.at(p));
  }
  const auto m = fit.fit();
  ASSERT_TRUE(m.has_value());
  // Not to round-off: a block's mean cost is not the cost at its mean position (the position
  // varies within the 50 ms block, and the cost is quadratic in it), a bias of ~1e-9 in cost
  // that the fit turns into ~1 % of g and ~0.2 % of H here. The estimation rate costs that.
  EXPECT_LT((m->gradient_at(bowl.p0) - bowl.g0).norm(), 0.02 * bowl.g0.norm());
  EXPECT_LT((m->hessian - bowl.H).norm(), 0.005 * bowl.H.norm());
  EXPECT_LT((m->stationary_point() - (bowl.p0 - bowl.H.inverse() * bowl.g0)).norm(), 1e-3);
  const auto [lambda, lambda_std] = m->least_curvature();
  EXPECT_NEAR(lambda, 2e-4 - 2e-6, 2e-6);  // the smaller eigenvalue of the tilted H
  EXPECT_LT(lambda_std, 1e-3 * lambda);    // no noise: only that bias is left in the residuals
}

TEST(QuadraticFit, GradientErrorFallsAsTheWindowGrows) {
  // 1 % of the own induced drag per sample (5.1e-5). The RMS error of the fitted gradient over 16
  // noise seeds falls with the window: by 1/sqrt(window) for white noise.
  const double sigma = 5.1e-5;
  std::vector<double> rms;
  for (const double window : {1.5, 3.0, 6.0, 12.0}) {
    double sum2 = 0.0;
    for (unsigned seed = 1; seed <= 16; ++seed)
      sum2 += (fitted_gradient(window, window + 0.5, sigma, seed) - Bowl{}.g0).squaredNorm();
    rms.push_back(std::sqrt(sum2 / 16));
  }
  for (std::size_t i = 1; i < rms.size(); ++i) EXPECT_LT(rms[i], rms[i - 1]) << "window " << i;
  EXPECT_LT(rms.back(), 0.5 * rms.front());  // 8x the window: ~2.8x less error expected
  EXPECT_LT(rms.back(), 0.2 * Bowl{}.g0.norm());
}

TEST(QuadraticFit, CovarianceMatchesTheScatter) {
  // The fit's own gradient covariance is what a flying controller tests significance with: it must
  // agree with the scatter over seeds (to within the sampling error of 32 seeds).
  const double sigma = 5.1e-5;
  const Bowl bowl;
  double sum2 = 0.0, predicted = 0.0;
  for (unsigned seed = 1; seed <= 32; ++seed) {
    esc::QuadraticFit fit({0.05, 6.0, false}, kDt);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    for (int k = 0; k < 6500; ++k) {
      const Vector2d p = dithered(bowl.p0, k * kDt);
      fit.add(k * kDt, p, bowl.at(p) + noise(rng));
    }
    const auto m = fit.fit();
    ASSERT_TRUE(m.has_value());
    sum2 += (m->gradient_at(bowl.p0) - bowl.g0).squaredNorm();
    predicted += m->gradient_covariance_at(bowl.p0).trace();
  }
  EXPECT_NEAR(sum2 / predicted, 1.0, 0.5);
}

TEST(QuadraticFit, RefusesWhatThePositionsDoNotDetermine) {
  esc::QuadraticFit fit({0.05, 6.0, false}, kDt);
  for (int k = 0; k < 7000; ++k) fit.add(k * kDt, Vector2d(9.0, 2.0), 1e-3);  // never moves
  EXPECT_FALSE(fit.fit().has_value());
  esc::QuadraticFit line({0.05, 6.0, false}, kDt);
  for (int k = 0; k < 7000; ++k) line.add(k * kDt, Vector2d(9.0 + std::sin(2.0 * k * kDt), 2.0), 1e-3);
  EXPECT_FALSE(line.fit().has_value()) << "moving along y only leaves H22 and H12 undetermined";
  esc::QuadraticFit few({0.05, 6.0, false}, kDt);
  for (int k = 0; k < 400; ++k) few.add(k * kDt, dithered(Vector2d(9, 2), k * kDt), 1e-3);
  EXPECT_FALSE(few.fit().has_value()) << "8 blocks for 6 parameters";
}

TEST(QuadraticFit, DropsNonFiniteSamplesAndForgetsOldBlocks) {
  esc::QuadraticFit fit({0.05, 2.0, false}, kDt);
  fit.add(0.0, Vector2d(NAN, 0), 1.0);
  fit.add(0.0, Vector2d(0, 0), INFINITY);
  EXPECT_EQ(fit.rejected_samples(), 2u);
  for (int k = 0; k < 10000; ++k) fit.add(k * kDt, dithered(Vector2d(9, 2), k * kDt), 1e-3);
  EXPECT_LE(fit.blocks(), 41);  // 2 s of 50 ms blocks, and the one on the edge
  EXPECT_GE(fit.blocks(), 40);
  EXPECT_THROW(esc::QuadraticFit({0.0, 6.0, false}, kDt), std::invalid_argument);
  EXPECT_THROW(esc::QuadraticFit({0.05, 0.1, false}, kDt), std::invalid_argument);
}
