// Wake model physics: a direct vector Biot-Savart sum of discrete horseshoes, symmetry, limits,
// eqs. (4), (5), the default optimum, and what each option changes.
#include "upwash/aero/wake_model.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace {

using upwash::aero::AircraftParams;
using upwash::aero::InducedCoefficients;
using upwash::aero::WakeModel;
using upwash::aero::WakeOptions;

constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------------
// Direct sum: vector Biot-Savart law for straight filaments.

// Velocity at p of a straight filament from a to b with circulation `gamma` (right-handed about a->b).
Eigen::Vector3d segment_velocity(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double gamma,
                                 const Eigen::Vector3d& p) {
  const Eigen::Vector3d r1 = p - a, r2 = p - b, r0 = b - a;
  const Eigen::Vector3d cross = r1.cross(r2);
  return gamma / (4.0 * kPi) * cross / cross.squaredNorm() * r0.dot(r1.normalized() - r2.normalized());
}

// Velocity at p of a semi-infinite filament starting at a and running to infinity along unit `direction`.
Eigen::Vector3d semi_infinite_velocity(const Eigen::Vector3d& a, const Eigen::Vector3d& direction, double gamma,
                                       const Eigen::Vector3d& p) {
  const Eigen::Vector3d r1 = p - a;
  const Eigen::Vector3d cross = direction.cross(r1);
  return gamma / (4.0 * kPi) * cross / cross.squaredNorm() * (1.0 + direction.dot(r1.normalized()));
}

// A lifting wing as `count` nested horseshoes in the frame of `trailing_direction` (unit vector of the
// free-trailing legs): horseshoe j spans |y| <= s_j, its bound segment runs from +s_j (left) to -s_j (right)
// (circulation vector along -y: with the relative wind along -x this gives lift along +z), its legs run
// from infinity to +s_j and from -s_j to infinity. Strengths from the elliptic distribution: horseshoe j
// carries Gamma(s_j-) - Gamma(s_j+) over a theta interval, placed at its midpoint.
struct DiscreteHorseshoeWake {
  std::vector<double> half_spans_m, strengths_m2ps;
  Eigen::Vector3d trailing_direction;

  DiscreteHorseshoeWake(const AircraftParams& wing, int count, const Eigen::Vector3d& trailing)
      : trailing_direction(trailing) {
    const double gamma0 = 2.0 * wing.speed_mps * wing.area_m2 * wing.lift_coefficient / (wing.span_m * kPi);
    for (int j = 0; j < count; ++j) {
      const double theta_lo = 0.5 * kPi * j / count, theta_hi = 0.5 * kPi * (j + 1) / count;
      half_spans_m.push_back(0.5 * wing.span_m * std::sin(0.5 * (theta_lo + theta_hi)));
      strengths_m2ps.push_back(gamma0 * (std::cos(theta_lo) - std::cos(theta_hi)));
    }
  }

  Eigen::Vector3d velocity(const Eigen::Vector3d& p, double kappa_mu) const {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j < half_spans_m.size(); ++j) {
      const Eigen::Vector3d left(0.0, half_spans_m[j], 0.0), right(0.0, -half_spans_m[j], 0.0);
      const double g = strengths_m2ps[j];
      v += semi_infinite_velocity(left, trailing_direction, -g, p);  // runs from infinity into the left tip
      v += segment_velocity(left, right, g, p);
      v += semi_infinite_velocity(right, trailing_direction, g, p);
    }
    return kappa_mu * v;
  }
};

// Points well off every filament (the sheet z = 0 behind the span, the bound line), in spans.
const std::vector<Eigen::Vector3d> kOffSheetPoints_b{
    {-3.0, 1.0, 0.1}, {-3.0, 0.85, 0.3}, {-1.0, 0.2, 0.3},  {-0.5, -0.7, -0.2}, {-5.0, -0.45, 0.15},
    {0.5, 0.3, 0.2},  {-2.0, 0.0, -0.5}, {-10.0, 2.0, 1.0}, {-0.5, 0.55, 0.1},  {-3.0, 1.5, 0.0}};

double velocity_scale(const AircraftParams& wing, const WakeOptions& options) {
  return options.kappa * options.mu * wing.root_circulation_m2ps() / wing.span_m;  // U = kappa mu Gamma0 / b
}

TEST(WakeModelBiotSavart, DefaultSignsMatchDirectFilamentSum) {
  // r_c = 0 so that both are plain Biot-Savart. The discrete sum is a midpoint rule in theta with 4000
  // horseshoes, error O(1/4000^2): measured, it agrees with the model to <= 5e-9 U (U = kappa mu Gamma0 / b
  // = 11 m/s), and 2000 horseshoes move it by <= 8.5e-9 U (= 3x its own error, as O(1/M^2) predicts).
  // Tolerance 1e-7 U = 1.1e-6 m/s per component; a sign or factor error is O(0.01 .. 1) U.
  WakeOptions options;
  options.core_radius_b = 0.0;
  const WakeModel model(options);
  const AircraftParams wing;
  const DiscreteHorseshoeWake discrete(wing, 4000, -Eigen::Vector3d::UnitX());
  const double b = wing.span_m, u = velocity_scale(wing, options);
  const double tolerance_mps = 1e-7 * u;
  for (const auto& point_b : kOffSheetPoints_b) {
    const Eigen::Vector3d p = point_b * b;
    const Eigen::Vector3d expected = discrete.velocity(p, options.kappa * options.mu);
    const Eigen::Vector3d actual = model.velocity_wind(wing, p);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(actual[i], expected[i], tolerance_mps) << "component " << i << " at " << point_b.transpose() << " b";
    }
  }
  // The convention itself: downwash behind the wing root, upwash outboard of the tip.
  EXPECT_LT(discrete.velocity(Eigen::Vector3d(-3.0 * b, 0.0, 0.05 * b), 1.0).z(), 0.0);
  EXPECT_GT(discrete.velocity(Eigen::Vector3d(-3.0 * b, 0.8 * b, 0.05 * b), 1.0).z(), 0.0);
}

TEST(WakeModelBiotSavart, DiscreteSumIsConvergedToTheTolerance) {
  // The tolerance above is a statement about the discrete sum: halving the horseshoes moves it by well under it.
  const AircraftParams wing;
  const DiscreteHorseshoeWake fine(wing, 4000, -Eigen::Vector3d::UnitX());
  const DiscreteHorseshoeWake coarse(wing, 2000, -Eigen::Vector3d::UnitX());
  const double u = velocity_scale(wing, WakeOptions{});
  for (const auto& point_b : kOffSheetPoints_b) {
    const Eigen::Vector3d p = point_b * wing.span_m;
    EXPECT_LT((fine.velocity(p, 1.6) - coarse.velocity(p, 1.6)).cwiseAbs().maxCoeff(), 3e-8 * u);
  }
}

TEST(WakeModelBiotSavart, BodyAxesPointAndTrailingAlongWind) {
  // A body-frame point with the legs along the wind: the model rotates point and velocity by alpha.
  WakeOptions options;
  options.core_radius_b = 0.0;
  const WakeModel model(options);
  const AircraftParams wing;
  const Eigen::Matrix3d wind_from_body = upwash::aero::body_to_wind_rotation(wing.alpha_rad);
  const Eigen::Vector3d wind_minus_x_in_body = wind_from_body.transpose() * (-Eigen::Vector3d::UnitX());
  const DiscreteHorseshoeWake discrete(wing, 4000, wind_minus_x_in_body);
  const double u = velocity_scale(wing, options);
  for (const auto& point_b : kOffSheetPoints_b) {
    const Eigen::Vector3d p_body = point_b * wing.span_m;
    const Eigen::Vector3d expected_body = discrete.velocity(p_body, options.kappa * options.mu);
    const Eigen::Vector3d actual_body = wind_from_body.transpose() * model.velocity_body(wing, p_body);
    EXPECT_LT((actual_body - expected_body).cwiseAbs().maxCoeff(), 1e-7 * u) << point_b.transpose();
  }
}

TEST(WakeModelBiotSavart, PrintedSignsDisagreeWithFilamentSum) {
  WakeOptions options;
  options.core_radius_b = 0.0;
  options.signs = WakeOptions::Signs::Printed;
  const WakeModel printed(options);
  const AircraftParams wing;
  const DiscreteHorseshoeWake discrete(wing, 4000, -Eigen::Vector3d::UnitX());
  const double u = velocity_scale(wing, options);
  double worst_vy = 0.0, worst_vz = 0.0;
  for (const auto& point_b : kOffSheetPoints_b) {
    const Eigen::Vector3d p = point_b * wing.span_m;
    const Eigen::Vector3d d = printed.velocity_wind(wing, p) - discrete.velocity(p, options.kappa * options.mu);
    worst_vy = std::max(worst_vy, std::abs(d.y()));
    worst_vz = std::max(worst_vz, std::abs(d.z()));
  }
  EXPECT_GT(worst_vy, 0.01 * u);  // sidewash sign
  EXPECT_GT(worst_vz, 0.01 * u);  // sign of the bound-vortex upwash
}

// ---------------------------------------------------------------------------------------------

TEST(WakeModel, MirrorSymmetryInY) {
  const WakeModel model;
  const AircraftParams leader, follower;
  const double b = leader.span_m;
  for (double x : {-0.5, -3.0, -8.0}) {
    for (double y : {0.1, 0.5, 0.77, 1.0, 2.3}) {
      for (double z : {-0.3, 0.0, 0.05, 0.236}) {
        const Eigen::Vector3d v = model.velocity_body(leader, {x * b, y * b, z * b});
        const Eigen::Vector3d m = model.velocity_body(leader, {x * b, -y * b, z * b});
        const double tol = 1e-12 * v.norm();
        EXPECT_NEAR(v.x(), m.x(), tol);
        EXPECT_NEAR(v.y(), -m.y(), tol);
        EXPECT_NEAR(v.z(), m.z(), tol);
        const double cd = model.follower_coefficients(leader, follower, {x * b, y * b, z * b}).delta_cd;
        const double cd_mirror = model.follower_coefficients(leader, follower, {x * b, -y * b, z * b}).delta_cd;
        EXPECT_NEAR(cd, cd_mirror, 1e-12 * leader.own_induced_drag());
      }
    }
  }
}

TEST(WakeModel, FarBehindTrailingIsTwiceItsValueAtTheBoundVortexPlane) {
  // At x = 0 the bound vortex adds nothing to V_Y, V_Z; far behind it has decayed (~1/x^2) while the
  // semi-infinite legs look infinite in both directions: (1 - x/r) goes from 1 to 2.
  const WakeModel model;
  const AircraftParams wing;
  const double b = wing.span_m;
  for (const auto& yz : std::vector<Eigen::Vector2d>{{0.7, 0.1}, {0.3, -0.2}, {1.5, 0.5}, {0.45, 0.05}}) {
    const Eigen::Vector3d at_wing = model.velocity_wind(wing, {0.0, yz.x() * b, yz.y() * b});
    const Eigen::Vector3d far = model.velocity_wind(wing, {-1e5 * b, yz.x() * b, yz.y() * b});
    EXPECT_NEAR(far.y(), 2.0 * at_wing.y(), 1e-8 * std::abs(far.y())) << yz.transpose();
    EXPECT_NEAR(far.z(), 2.0 * at_wing.z(), 1e-8 * std::abs(far.z())) << yz.transpose();
  }
}

TEST(WakeModel, UpwashOutboardDownwashInboard) {
  const WakeModel model;
  const AircraftParams leader, follower;
  const double b = leader.span_m;
  const double wake_height_body = 3.0 * b * std::tan(leader.alpha_rad);  // z_wind = 0 at x_body = -3b
  EXPECT_NEAR(model.body_to_wind(leader, {-3.0 * b, 0.0, wake_height_body}).z(), 0.0, 1e-12 * b);
  EXPECT_GT(model.velocity_body(leader, {-3.0 * b, 0.9 * b, wake_height_body}).z(), 0.0);
  EXPECT_LT(model.velocity_body(leader, {-3.0 * b, 0.2 * b, wake_height_body}).z(), 0.0);
  EXPECT_LT(model.follower_coefficients(leader, follower, {-3.0 * b, 1.0 * b, wake_height_body}).delta_cd, 0.0);
  EXPECT_GT(model.follower_coefficients(leader, follower, {-3.0 * b, 0.0, wake_height_body}).delta_cd, 0.0);
}

TEST(WakeModel, DefaultOptimumAtThreeSpansBehind) {
  // DESIGN.md 5: at x = -3b the optimum lies at the wake height (z_body ~ 0.236 b), about one span
  // out, saving about 40 % of the follower's own induced drag.
  const WakeModel model;
  const AircraftParams leader, follower;
  const double b = leader.span_m;
  double best = 0.0, best_y = 0.0, best_z = 0.0;
  for (double y = 0.0; y <= 2.0; y += 0.02) {
    for (double z = -0.1; z <= 0.6; z += 0.004) {
      const double cd = model.follower_coefficients(leader, follower, {-3.0 * b, y * b, z * b}).delta_cd;
      if (cd < best) {
        best = cd;
        best_y = y;
        best_z = z;
      }
    }
  }
  const double reduction = -best / follower.own_induced_drag();
  std::printf("coarse optimum at x = -3b: y = %.2f b, z_body = %.3f b, reduction %.1f %%\n", best_y, best_z,
              100.0 * reduction);
  EXPECT_NEAR(best_y, 1.0, 0.1);
  EXPECT_NEAR(best_z, 3.0 * std::tan(leader.alpha_rad), 0.01);
  EXPECT_GT(reduction, 0.35);
  EXPECT_LT(reduction, 0.5);
}

TEST(WakeModel, LiteralReadingGivesOddUpwash) {
  // DESIGN.md 5.2: with Gamma(y_c) in place of -dGamma/dy_c the trailing upwash is odd in y. At x = 0 the
  // bound term has no V_Z, so there V_Z is exactly odd; behind, the drag map loses its mirror symmetry.
  WakeOptions literal_options;
  literal_options.strength = WakeOptions::Strength::LiteralGamma;
  const WakeModel literal(literal_options), physical;
  const AircraftParams leader, follower;
  const double b = leader.span_m;
  for (double y : {0.3, 0.6, 1.2}) {
    const double vz = literal.velocity_wind(leader, {0.0, y * b, 0.1 * b}).z();
    const double vz_mirror = literal.velocity_wind(leader, {0.0, -y * b, 0.1 * b}).z();
    EXPECT_GT(std::abs(vz), 1e-3);
    EXPECT_NEAR(vz, -vz_mirror, 1e-12 * std::abs(vz));
    const double vz_default = physical.velocity_wind(leader, {0.0, y * b, 0.1 * b}).z();
    EXPECT_NEAR(vz_default, physical.velocity_wind(leader, {0.0, -y * b, 0.1 * b}).z(), 1e-12 * std::abs(vz_default));
  }
  const Eigen::Vector3d right(-3.0 * b, -0.9 * b, 0.236 * b), left(-3.0 * b, 0.9 * b, 0.236 * b);
  const double cd_left = literal.follower_coefficients(leader, follower, left).delta_cd;
  const double cd_right = literal.follower_coefficients(leader, follower, right).delta_cd;
  EXPECT_GT(std::abs(cd_left - cd_right), 0.1 * follower.own_induced_drag());
}

TEST(WakeModel, StationPlacement) {
  const AircraftParams follower;  // 9.144 m span
  WakeOptions options;
  options.stations = 5;
  const std::vector<double> tips = WakeModel(options).station_offsets_m(follower);
  ASSERT_EQ(tips.size(), 5u);
  EXPECT_DOUBLE_EQ(tips.front(), -0.5 * follower.span_m);
  EXPECT_DOUBLE_EQ(tips.back(), 0.5 * follower.span_m);
  EXPECT_NEAR(tips[2], 0.0, 1e-15);
  options.placement = WakeOptions::Placement::Midpoints;
  options.follower_span_b = 0.8;
  const std::vector<double> mids = WakeModel(options).station_offsets_m(follower);
  EXPECT_DOUBLE_EQ(mids.front(), -0.4 * follower.span_m + 0.08 * follower.span_m);
  EXPECT_DOUBLE_EQ(mids.back(), 0.4 * follower.span_m - 0.08 * follower.span_m);
  options.stations = 1;
  options.placement = WakeOptions::Placement::TipToTip;
  EXPECT_EQ(WakeModel(options).station_offsets_m(follower), std::vector<double>{0.0});
}

TEST(WakeModel, CoefficientsFromUpwashFollowEqs4And5) {
  const WakeModel model;
  AircraftParams follower;
  follower.speed_mps = 100.0;
  follower.lift_coefficient = 0.3;
  const std::vector<double> vz{1.0, 2.0, 3.0};  // mean 2 m/s upwash
  const InducedCoefficients c = model.coefficients_from_upwash(follower, vz.data(), 3);
  const double cla_per_rad = 0.0489 * 180.0 / kPi;
  const double expected_dcl = cla_per_rad * (-2.0 / 100.0);
  EXPECT_NEAR(c.delta_cl, expected_dcl, 1e-15);
  const double ar = follower.span_m * follower.span_m / follower.area_m2;
  EXPECT_NEAR(c.delta_cd, ((0.3 + expected_dcl) * (0.3 + expected_dcl) - 0.09) / (kPi * 0.95 * ar), 1e-15);
  EXPECT_LT(c.delta_cd, 0.0);  // upwash saves drag in this reading of eq. (4)
  EXPECT_THROW(model.coefficients_from_upwash(follower, vz.data(), 0), std::invalid_argument);
}

TEST(WakeModel, FollowerCoefficientsAverageTheStationUpwash) {
  const WakeModel model;
  const AircraftParams leader, follower;
  const double b = leader.span_m;
  const Eigen::Vector3d p_body(-2.5 * b, 0.7 * b, 0.3 * b);
  const Eigen::Vector3d p_wind = model.body_to_wind(leader, p_body);
  std::vector<double> vz;
  for (double eta : model.station_offsets_m(follower)) {
    vz.push_back(model.velocity_wind(leader, p_wind + Eigen::Vector3d(0.0, eta, 0.0)).z());
  }
  const InducedCoefficients expected = model.coefficients_from_upwash(follower, vz.data(), static_cast<int>(vz.size()));
  const InducedCoefficients actual = model.follower_coefficients(leader, follower, p_body);
  EXPECT_NEAR(actual.delta_cl, expected.delta_cl, 1e-14 * std::abs(expected.delta_cl));
  EXPECT_NEAR(actual.delta_cd, expected.delta_cd, 1e-14 * std::abs(expected.delta_cd));
}

TEST(WakeModel, EveryOptionChangesTheResult) {
  const AircraftParams leader, follower;
  const double b = leader.span_m;
  const Eigen::Vector3d p(-3.0 * b, 0.9 * b, 0.25 * b);
  const double base = WakeModel().follower_coefficients(leader, follower, p).delta_cd;
  const std::vector<std::pair<std::string, std::string>> changes{{"strength", "literal"},
                                                                 {"signs", "printed"},
                                                                 {"axes", "body"},
                                                                 {"placement", "midpoints"},
                                                                 {"core_radius_b", "0.1"},
                                                                 {"kappa", "0.8"},
                                                                 {"mu", "1.2"},
                                                                 {"lift_slope", "0.06"},
                                                                 {"lift_slope_unit", "rad"},
                                                                 {"stations", "7"},
                                                                 {"follower_span_b", "0.8"}};
  for (const auto& [name, value] : changes) {
    WakeOptions options;
    options.set(name, value);
    const double changed = WakeModel(options).follower_coefficients(leader, follower, p).delta_cd;
    EXPECT_GT(std::abs(changed - base), 1e-4 * std::abs(base)) << name << " = " << value;
  }
  WakeOptions finer;
  finer.set("quadrature_nodes", "64");  // converged: changes nothing visible
  EXPECT_NEAR(WakeModel(finer).follower_coefficients(leader, follower, p).delta_cd, base, 1e-12 * std::abs(base));
}

TEST(WakeModel, LiftSlopeUnitConverts) {
  WakeOptions per_degree, per_radian;
  per_radian.set("lift_slope_unit", "rad");
  per_radian.set("lift_slope", std::to_string(0.0489 * 180.0 / kPi));
  const AircraftParams leader, follower;
  const Eigen::Vector3d p(-3.0 * leader.span_m, 0.9 * leader.span_m, 0.25 * leader.span_m);
  const double a = WakeModel(per_degree).follower_coefficients(leader, follower, p).delta_cl;
  const double r = WakeModel(per_radian).follower_coefficients(leader, follower, p).delta_cl;
  EXPECT_NEAR(a, r, 1e-6 * std::abs(a));
}

TEST(WakeModel, NodesFollowTheDistanceFromTheBoundVortex) {
  const WakeModel model;
  const AircraftParams wing;
  const double b = wing.span_m;
  // The default bands, farthest first: fewer nodes farther out, by distance, not direction.
  for (const WakeOptions::QuadratureBand& band : WakeOptions::kDefaultQuadratureBands) {
    const double rho_m = band.min_distance_b * (1.0 + 1e-12) * b;  // inside the band despite rounding
    EXPECT_EQ(model.quadrature_nodes_at(wing, -rho_m, 0.0), band.nodes);
    EXPECT_EQ(model.quadrature_nodes_at(wing, 0.0, rho_m), band.nodes);
  }
  EXPECT_EQ(model.quadrature_nodes_at(wing, -3.0 * b, 0.0), 12);
  EXPECT_EQ(model.quadrature_nodes_at(wing, -0.99 * b, 0.0), WakeOptions::kDefaultQuadratureNodes);
  EXPECT_EQ(model.quadrature_nodes_at(wing, -0.5 * b, 0.0), WakeOptions::kDefaultQuadratureNodes);
  // Closer than 0.5 b the count doubles each time the distance halves.
  EXPECT_EQ(model.quadrature_nodes_at(wing, -0.49 * b, 0.0), 2 * WakeOptions::kDefaultQuadratureNodes);
  EXPECT_EQ(model.quadrature_nodes_at(wing, -0.2 * b, 0.0), 4 * WakeOptions::kDefaultQuadratureNodes);
  // An explicit count holds at every distance beyond 0.5 b; so does the default of the literal reading.
  WakeOptions fixed;
  fixed.quadrature_nodes = 24;
  EXPECT_EQ(WakeModel(fixed).quadrature_nodes_at(wing, -8.0 * b, 0.0), 24);
  EXPECT_EQ(WakeModel(fixed).quadrature_nodes_at(wing, -0.2 * b, 0.0), 96);
  WakeOptions literal;
  literal.strength = WakeOptions::Strength::LiteralGamma;
  EXPECT_EQ(WakeModel(literal).quadrature_nodes_at(wing, -8.0 * b, 0.0), WakeOptions::kDefaultQuadratureNodes);
}

TEST(WakeModel, ParamsHelpers) {
  const AircraftParams p;
  EXPECT_NEAR(p.root_circulation_m2ps(), 2.0 * 152.0 * 27.8709 * 0.2134 / (9.144 * kPi), 1e-12);
  EXPECT_NEAR(p.own_induced_drag(), 0.2134 * 0.2134 / (kPi * 0.95 * 9.144 * 9.144 / 27.8709), 1e-15);
}

}  // namespace
