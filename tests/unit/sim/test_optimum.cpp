#include "upwash/sim/optimum.hpp"

#include <gtest/gtest.h>

using namespace upwash;

TEST(Optimum, IsAMinimumAndMirrorSymmetric) {
  const aero::WakeModel model;
  const aero::AircraftParams a;
  const double b = a.span_m, x = -3 * b;
  const sim::Optimum left = sim::find_optimum(model, a, a, x, +1);
  const sim::Optimum right = sim::find_optimum(model, a, a, x, -1);
  EXPECT_GT(left.y_m, 0.0);
  EXPECT_NEAR(left.y_m, -right.y_m, 1e-4 * b);
  EXPECT_NEAR(left.z_m, right.z_m, 1e-4 * b);
  EXPECT_LT(left.delta_cd, 0.0) << "the optimum saves drag";
  EXPECT_NEAR(left.reduction_pct, -100 * left.delta_cd / a.own_induced_drag(), 1e-9);
  // No point of a ring around it is lower: it is a local minimum to the search resolution.
  for (int i = 0; i < 16; ++i) {
    const double ang = i * 3.14159265358979 / 8, r = 0.002 * b;
    const double f =
        model.follower_coefficients(a, a, {x, left.y_m + r * std::cos(ang), left.z_m + r * std::sin(ang)}).delta_cd;
    EXPECT_GE(f, left.delta_cd) << i;
  }
  // And no grid point of the whole side is lower (global).
  for (double y = 0; y <= 3 * b; y += 0.05 * b)
    for (double z = -b; z <= b; z += 0.05 * b)
      EXPECT_GE(model.follower_coefficients(a, a, {x, y, z}).delta_cd, left.delta_cd - 1e-15);
}

TEST(Optimum, SitsNearWakeHeightAtAboutOneSpan) {
  // DESIGN.md section 5: z ~ 3b tan(alpha) = 0.236 b, lateral near one span (the paper: 0.85 b).
  const aero::WakeModel model;
  const aero::AircraftParams a;
  const sim::Optimum o = sim::find_optimum(model, a, a, -3 * a.span_m, +1);
  EXPECT_NEAR(o.z_m / a.span_m, 3 * std::tan(a.alpha_rad), 0.03);
  EXPECT_GT(o.y_m / a.span_m, 0.7);
  EXPECT_LT(o.y_m / a.span_m, 1.0);
}
