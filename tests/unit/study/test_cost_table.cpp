#include "upwash/study/cost_table.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace upwash;

TEST(CostTable, MatchesTheModelBetweenNodes) {
  const aero::WakeModel model;
  const aero::AircraftParams a;
  const double b = a.span_m;
  study::CostTableSpec spec{-3 * b, 0.25 * b, 3.0 * b, -0.5 * b, 1.0 * b, 0.02 * b};
  const study::CostTable table(model, a, a, spec);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uy(spec.y_min_m, spec.y_max_m), uz(spec.z_min_m, spec.z_max_m);
  const double scale = a.own_induced_drag();
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double y = uy(rng), z = uz(rng);
    const double exact = model.follower_coefficients(a, a, {spec.x_m, y, z}).delta_cd;
    worst = std::max(worst, std::abs(table.delta_cd(y, z) - exact) / scale);
  }
  RecordProperty("worst_error_of_own_induced_drag", std::to_string(worst));
  EXPECT_LT(worst, 1e-4) << "worst error as a fraction of the follower's own induced drag";
}

TEST(CostTable, ReproducesNodesExactly) {
  const aero::WakeModel model;
  const aero::AircraftParams a;
  const double b = a.span_m;
  study::CostTableSpec spec{-3 * b, 0.5 * b, 1.5 * b, 0.0, 0.5 * b, 0.05 * b};
  const study::CostTable table(model, a, a, spec);
  const double y = 0.5 * b + 7 * 0.05 * b, z = 3 * 0.05 * b;
  EXPECT_NEAR(table.delta_cd(y, z), model.follower_coefficients(a, a, {spec.x_m, y, z}).delta_cd, 1e-15);
}
