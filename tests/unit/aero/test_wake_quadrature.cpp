// The fast fixed-rule wake evaluation against a slow adaptive (tanh-sinh) evaluation of the printed
// y_c integrals of eqs. (2), (3), written here independently of the library's theta substitution and pole
// subtraction.
//
// Error measure: for each point, max over the three components |V_fast - V_ref| divided by
// max(|V_ref(p)|, 0.01 U), U = kappa mu Gamma0 / b (11.0 m/s with the section 5.1 values): relative to the
// local velocity magnitude wherever the wake is not nearly zero. Required: <= 1e-9.
// Delta C_D: |dCD_fast - dCD_ref| <= 1e-9 * C_L^2 / (pi e0 AR) (the follower's own induced drag, the scale
// the savings are quoted in), and <= 1e-9 |dCD_ref| wherever |dCD_ref| >= 0.01 of it (relative to the value
// itself, except near the zero crossings between downwash and upwash, where that ratio means nothing).
#include "upwash/aero/wake_model.hpp"

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace {

using upwash::aero::AircraftParams;
using upwash::aero::WakeModel;
using upwash::aero::WakeOptions;

constexpr double kPi = std::numbers::pi;

// Eqs. (2), (3) with Biot-Savart signs (V_X = eq2x, V_Y = -eq3y, V_Z = eq3z - eq2z), strength
// -dGamma/dy_c or Gamma(y_c), evaluated piecewise by tanh-sinh in y_c.
class AdaptiveWakeReference {
 public:
  AdaptiveWakeReference(const WakeOptions& options, const AircraftParams& generator)
      : literal_(options.strength == WakeOptions::Strength::LiteralGamma),
        half_span_(0.5 * generator.span_m),
        core_radius_(options.core_radius_b * generator.span_m),
        gamma0_(2.0 * generator.speed_mps * generator.area_m2 * generator.lift_coefficient / (generator.span_m * kPi)),
        factor_(options.kappa * options.mu / (4.0 * kPi)),
        integrator_(18) {}

  // Velocity [m/s] at a point in wind axes [m].
  Eigen::Vector3d velocity_wind(const Eigen::Vector3d& p) const {
    const double x = p.x(), y = p.y(), z = p.z();
    const double c = std::sqrt(z * z + core_radius_ * core_radius_);
    auto r = [&](double yc) { return std::sqrt(x * x + (y - yc) * (y - yc) + z * z); };
    // Bound vortex, y_c in [-b/2, 0]: the bracket varies fastest where y - y_c or y + y_c vanishes.
    const double bound = integrate(
        [&](double yc, double one_minus_eta2) {
          return strength(yc, one_minus_eta2) * ((y - yc) / r(yc) - (y + yc) / r(-yc));
        },
        -half_span_, 0.0, {-std::abs(y)});
    auto trailing = [&](bool z_component) {
      return integrate(
          [&](double yc, double one_minus_eta2) {
            const double dy = y - yc;
            return strength(yc, one_minus_eta2) * (z_component ? dy : z) / (dy * dy + c * c) * (1.0 - x / r(yc));
          },
          -half_span_, half_span_, {y - 4.0 * c, y, y + 4.0 * c, 0.0});
    };
    const double x2z2 = x * x + z * z;
    const double eq2x = factor_ * z / x2z2 * bound;
    const double eq2z = factor_ * x / x2z2 * bound;
    const double eq3y = factor_ * trailing(false);
    const double eq3z = factor_ * trailing(true);
    return {eq2x, -eq3y, eq3z - eq2z};
  }

 private:
  // Strength per unit y_c; one_minus_eta2 = 1 - (2 y_c / b)^2, passed in accurately near the tips.
  double strength(double yc, double one_minus_eta2) const {
    if (literal_) return gamma0_ * std::sqrt(one_minus_eta2);
    return gamma0_ * yc / (half_span_ * half_span_ * std::sqrt(one_minus_eta2));  // -dGamma/dy_c
  }

  // Integral of f(y_c, 1 - (2y_c/b)^2) over [lo, hi], split at the breakpoints inside; pieces that end at a
  // wing tip are parametrised by the distance to the tip so the 1/sqrt end singularity stays exact.
  template <class F>
  double integrate(const F& f, double lo, double hi, std::vector<double> breaks) const {
    std::vector<double> edges{lo, hi};
    for (double e : breaks) {
      if (e > lo + 1e-9 * half_span_ && e < hi - 1e-9 * half_span_) edges.push_back(e);
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end(), [&](double a, double b) { return b - a < 1e-9 * half_span_; }),
                edges.end());
    const double h = half_span_;
    double total = 0.0;
    for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
      const double a = edges[i], b = edges[i + 1];
      if (b == h) {
        total +=
            integrator_.integrate([&](double t) { return f(h - t, (t / h) * (2.0 - t / h)); }, 0.0, h - a, kTolerance);
      } else if (a == -h) {
        total +=
            integrator_.integrate([&](double t) { return f(t - h, (t / h) * (2.0 - t / h)); }, 0.0, b + h, kTolerance);
      } else {
        total +=
            integrator_.integrate([&](double yc) { return f(yc, (1.0 - yc / h) * (1.0 + yc / h)); }, a, b, kTolerance);
      }
    }
    return total;
  }

  static constexpr double kTolerance = 1e-14;
  bool literal_;
  double half_span_, core_radius_, gamma0_, factor_;
  // mutable: Boost 1.74 declares the one-argument integrate() const but defines it non-const.
  mutable boost::math::quadrature::tanh_sinh<double> integrator_;
};

struct GridError {
  double worst_relative = 0.0;    // the measure stated at the top of the file
  double worst_absolute_u = 0.0;  // max |V_fast - V_ref| / U
  Eigen::Vector3d worst_point_b = Eigen::Vector3d::Zero();
};

GridError compare_on_grid(const WakeOptions& options, const std::vector<double>& xs_b, const std::vector<double>& ys_b,
                          const std::vector<double>& zs_b) {
  const AircraftParams leader;
  const WakeModel model(options);
  const AdaptiveWakeReference reference(options, leader);
  const double b = leader.span_m;
  const double u_scale = options.kappa * options.mu * leader.root_circulation_m2ps() / b;
  GridError result;
  for (double x : xs_b) {
    for (double y : ys_b) {
      for (double z : zs_b) {
        const Eigen::Vector3d p(x * b, y * b, z * b);
        const Eigen::Vector3d fast = model.velocity_wind(leader, p);
        const Eigen::Vector3d slow = reference.velocity_wind(p);
        const double error = (fast - slow).cwiseAbs().maxCoeff();
        const double relative = error / std::max(slow.norm(), 0.01 * u_scale);
        if (relative > result.worst_relative) {
          result.worst_relative = relative;
          result.worst_point_b = Eigen::Vector3d(x, y, z);
        }
        result.worst_absolute_u = std::max(result.worst_absolute_u, error / u_scale);
      }
    }
  }
  return result;
}

// The grid of the brief: x from -0.5b to -10b, y from -3b to 3b, z from -1b to 1b, with points next to
// the tip vortex (y = +-0.5b +- 0.01b, z = 0 .. 0.02b).
const std::vector<double> kGridX_b{-0.5, -1.0, -2.0, -3.0, -5.0, -10.0};
const std::vector<double> kGridZ_b{-1.0, -0.5, -0.2, 0.0, 0.005, 0.01, 0.02, 0.1, 0.236, 0.5, 1.0};
std::vector<double> grid_y_b() {
  std::vector<double> ys;
  for (int i = -12; i <= 12; ++i) ys.push_back(0.25 * i);
  for (double tip : {-0.5, 0.5}) {
    for (double offset : {-0.01, 0.01}) ys.push_back(tip + offset);
  }
  return ys;
}

TEST(WakeQuadrature, MatchesAdaptiveReferenceBehindLeader) {
  const GridError e = compare_on_grid(WakeOptions{}, kGridX_b, grid_y_b(), kGridZ_b);
  std::printf("default rule: worst relative error %.2e at (%.3f, %.3f, %.3f) b; worst |dV|/U %.2e\n", e.worst_relative, e.worst_point_b.x(), e.worst_point_b.y(),
              e.worst_point_b.z(), e.worst_absolute_u);
  EXPECT_LE(e.worst_relative, 1e-9);
}

TEST(WakeQuadrature, EveryBandOfTheDefaultRuleMatches) {
  // Each band at its near edge (its worst distance), all round the bound vortex (ahead, behind, above,
  // below), y from -4b to 4b with the tip-vortex cores: the band's node count is what is tested.
  const WakeOptions options;
  const WakeModel model(options);
  const AircraftParams leader;
  const AdaptiveWakeReference reference(options, leader);
  const double b = leader.span_m;
  const double u_scale = options.kappa * options.mu * leader.root_circulation_m2ps() / b;
  std::vector<double> ys;
  for (int i = -40; i <= 40; ++i) ys.push_back(0.1 * i);
  for (double tip : {-0.5, 0.5}) {
    for (double offset : {-0.01, -0.003, 0.003, 0.01}) ys.push_back(tip + offset);
  }
  for (const WakeOptions::QuadratureBand& band : WakeOptions::kDefaultQuadratureBands) {
    const double rho_b = band.min_distance_b * (1.0 + 1e-12);  // inside the band despite rounding
    double worst = 0.0;
    for (int degrees = -180; degrees < 180; degrees += 15) {
      const double angle = degrees * kPi / 180.0;
      const double x = rho_b * std::cos(angle) * b, z = rho_b * std::sin(angle) * b;
      ASSERT_EQ(model.quadrature_nodes_at(leader, x, z), band.nodes) << rho_b << " b, " << degrees << " deg";
      for (double y : ys) {
        const Eigen::Vector3d p(x, y * b, z);
        const Eigen::Vector3d slow = reference.velocity_wind(p);
        const double error = (model.velocity_wind(leader, p) - slow).cwiseAbs().maxCoeff();
        worst = std::max(worst, error / std::max(slow.norm(), 0.01 * u_scale));
      }
    }
    std::printf("band %.1f b (%d nodes): worst relative error %.2e\n", rho_b, band.nodes, worst);
    EXPECT_LE(worst, 1e-9) << "band from " << rho_b << " b";
  }
}

TEST(WakeQuadrature, TooFewNodesAreDetected) {
  // The comparison is sharp enough to see a rule that is too short.
  WakeOptions coarse;
  coarse.quadrature_nodes = 8;
  const GridError e = compare_on_grid(coarse, {-0.5, -3.0}, grid_y_b(), {0.0, 0.01, 0.236});
  EXPECT_GT(e.worst_relative, 1e-6);
}

TEST(WakeQuadrature, MatchesNearTheBoundVortexAndAhead) {
  // Down to the formation's minimum streamwise gap (1 m = 0.11 b) and ahead of the wing; the rule refines here.
  const GridError e =
      compare_on_grid(WakeOptions{}, {-0.11, -0.25, 0.25, 1.0}, grid_y_b(), {-0.2, 0.0, 0.01, 0.1, 0.3});
  std::printf("near field: worst relative error %.2e at (%.3f, %.3f, %.3f) b\n", e.worst_relative, e.worst_point_b.x(),
              e.worst_point_b.y(), e.worst_point_b.z());
  EXPECT_LE(e.worst_relative, 1e-9);
}

TEST(WakeQuadrature, LiteralReadingMatchesReference) {
  WakeOptions literal;
  literal.strength = WakeOptions::Strength::LiteralGamma;
  const GridError e = compare_on_grid(literal, {-0.5, -3.0, -10.0}, grid_y_b(), {-0.5, 0.0, 0.01, 0.236});
  EXPECT_LE(e.worst_relative, 1e-9);
}

TEST(WakeQuadrature, OtherCoreRadiiStayAccurate) {
  for (double core_radius_b : {0.0, 0.01, 0.2}) {
    WakeOptions options;
    options.core_radius_b = core_radius_b;
    // With r_c = 0 the sheet z = 0 inside the span is singular; stay just off it there.
    const std::vector<double> zs =
        core_radius_b > 0.0 ? std::vector<double>{0.0, 0.01, 0.236} : std::vector<double>{0.005, 0.02, 0.236};
    const GridError e = compare_on_grid(options, {-0.5, -3.0}, grid_y_b(), zs);
    EXPECT_LE(e.worst_relative, 1e-9) << "core_radius_b = " << core_radius_b;
  }
}

TEST(WakeQuadrature, DeltaCdMatchesReference) {
  // Points of every band and of the refined near field, the follower's stations across the leader's tip
  // vortices (y = 0, +-1b put a station on a core), and the optimum region (x = -3b, y ~ +-1b, z ~ 0.2b).
  const WakeOptions options;
  const WakeModel model(options);
  const AircraftParams leader, follower;
  const AdaptiveWakeReference reference(options, leader);
  const double b = leader.span_m;
  const double cla_per_rad = 0.0489 * 180.0 / kPi;
  const double own_cd = follower.lift_coefficient * follower.lift_coefficient /
                        (kPi * follower.oswald * follower.span_m * follower.span_m / follower.area_m2);
  double worst_own = 0.0, worst_value = 0.0;
  int compared_to_value = 0;
  for (double x : {-0.3, -0.75, -1.2, -1.7, -2.5, -3.0, -4.5, -8.0}) {
    for (double y : {-1.0, -0.95, 0.0, 0.5, 0.85, 0.95, 1.0, 1.05, 1.5, 2.5}) {
      for (double z : {-0.2, 0.0, 0.01, 0.1, 0.2, 0.236, 0.3, 0.5}) {
        // Eqs. (4), (5) from the reference upwash at 21 stations spread tip to tip over the follower's span.
        double sum_dcl = 0.0;
        for (int i = 0; i < 21; ++i) {
          const double eta = (i / 20.0 - 0.5) * follower.span_m;
          const double vz = reference.velocity_wind({x * b, y * b + eta, z * b}).z();
          sum_dcl += cla_per_rad * (-vz / follower.speed_mps);
        }
        const double dcl = sum_dcl / 21.0;
        const double dcd_ref = ((follower.lift_coefficient + dcl) * (follower.lift_coefficient + dcl) -
                                follower.lift_coefficient * follower.lift_coefficient) /
                               (kPi * follower.oswald * follower.span_m * follower.span_m / follower.area_m2);
        // The model takes the position in the leader's body frame.
        const Eigen::Vector3d p_body =
            upwash::aero::body_to_wind_rotation(leader.alpha_rad).transpose() * Eigen::Vector3d(x * b, y * b, z * b);
        const double error = std::abs(model.follower_coefficients(leader, follower, p_body).delta_cd - dcd_ref);
        worst_own = std::max(worst_own, error / own_cd);
        if (std::abs(dcd_ref) >= 0.01 * own_cd) {
          worst_value = std::max(worst_value, error / std::abs(dcd_ref));
          ++compared_to_value;
        }
      }
    }
  }
  std::printf("Delta C_D: worst |error| / own induced drag %.2e; worst |error| / |Delta C_D| %.2e (%d points)\n",
              worst_own, worst_value, compared_to_value);
  EXPECT_LE(worst_own, 1e-9);
  EXPECT_LE(worst_value, 1e-9);
  EXPECT_GT(compared_to_value, 400);  // most points are not near a zero crossing
}

}  // namespace
