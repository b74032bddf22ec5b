// Continuous horseshoe-vortex wake (paper eqs. (1), (2), (3)) and induced coefficients (eqs. (4), (5)).
//
// Model, with Strength::TrailingDensity (DESIGN.md section 5): the wake is a continuum of
// horseshoes; the horseshoe of half-span s has strength -dGamma/dy_c at y_c = s. With
// y_c = h sin(theta), h = b/2, Gamma = Gamma0 cos(theta), that strength times dy_c is
// Gamma0 sin(theta) d theta: smooth, no tip singularity. Lengths below are normalised by h
// (capitals: X = x/h, ...), so with u = sin(theta) the printed integrals become, per kappa mu Gamma0/(4 pi h),
//   eq2x = Z/(X^2+Z^2) * B,  eq2z = X/(X^2+Z^2) * B,   B = int P~(theta) (Y-u)/R d theta
//   eq3y = Z * int P(u) (1 - X/R)/D d theta,   eq3z = int P(u) (1 - X/R) (Y-u)/D d theta
// with R = sqrt((Y-u)^2 + X^2 + Z^2) (r of the paper), D = (Y-u)^2 + Z^2 + RC^2, P(u) = u
// (literal reading: P(u) = h (1 - u^2), i.e. Gamma(y_c) dy_c). The bound integral of eq. (2) runs over
// y_c in [-b/2, 0] with r at y_c and -y_c; folding its second half onto y_c > 0 gives the full-range
// integral B with P~(theta) = P(u) for theta < 0 and -P(-u) for theta > 0 (= P for the odd default P).
//
// The trailing integrand has the core-radius pole pair y_c = y +- i c, c^2 = z^2 + r_c^2, within c of
// the real axis: near the sheet (|z| small) a plain rule would need hundreds of nodes. Both trailing
// integrals are Re/Im of  T = int H(u) / (W - u) d theta  with W = Y + i C and H = P(u)(1 - X/R), and
//   T = int (H(u) - K) / (W - u) d theta + K * pi / sqrt(W^2 - 1)          (exact for any constant K),
// with K = H(W) the remaining integrand is analytic near W (H(W) is real-analytic: at the pole
// R^2 = X^2 - RC^2). What is left is smooth on the scale of the distance rho to the bound vortex (the
// branch points of R at u = Y +- i rho), so a short Gauss-Legendre rule is accurate, the shorter the
// farther (WakeOptions::kDefaultQuadratureBands); near the bound vortex the rule is refined. Far from it,
// one rule over the whole theta range converges about twice as fast as one on each half; the halves are
// kept where P~ jumps at theta = 0 (literal reading) and near the bound vortex (rho < b/2), where a
// point near Y = 0 has its singularity next to theta = 0 and the nodes of the halves crowd there.
//
// Cost: per node one sqrt and one division, two nodes per SSE2 instruction; the divider is the
// bottleneck, so per station only two more square roots and two divisions, the rest being per line.
// V_Z alone (eq. (4)) needs no lateral trailing sum, and a follower flying parallel shares one line's
// constants between all its stations (station_velocity_sum).
#include "upwash/aero/wake_model.hpp"

#include "gauss_legendre.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace upwash::aero {

double AircraftParams::root_circulation_m2ps() const {
  return 2.0 * speed_mps * area_m2 * lift_coefficient / (span_m * std::numbers::pi);
}

double AircraftParams::own_induced_drag() const {
  return lift_coefficient * lift_coefficient / (std::numbers::pi * oswald * aspect_ratio());
}

Eigen::Matrix3d body_to_wind_rotation(double alpha_rad) {
  // Body x is pitched up by alpha above the velocity: x_w = cos a x_b - sin a z_b, z_w = sin a x_b + cos a z_b.
  const double c = std::cos(alpha_rad), s = std::sin(alpha_rad);
  Eigen::Matrix3d rotation;
  rotation << c, 0.0, -s,  //
      0.0, 1.0, 0.0,       //
      s, 0.0, c;
  return rotation;
}

namespace {

constexpr int kLanes = 2;  // nodes per vector step (one SSE2 register of doubles); every rule has an even count
using Lanes = Eigen::Array<double, kLanes, 1>;
// Refine near the bound vortex up to this many nodes (64x the default); see the constructor.
constexpr int kMaxRefinedNodes = 64 * WakeOptions::kDefaultQuadratureNodes;
// Where the refinement starts: closer to the bound vortex than this [b], the node count doubles each time
// the distance halves.
constexpr double kRefineBelow_b = 0.5;
// Use the exact pole value K = H(W) only where the pole and the branch point of R stay apart.
constexpr double kExactPoleMinX_rc = 1.25;

using Complex = std::complex<double>;

// One Gauss-Legendre rule over theta in [-pi/2, pi/2] (Whole) or one on each of [-pi/2, 0], [0, pi/2]
// (Halves); see the top of the file for which is used where.
enum class Interval { Whole, Halves };

// Complex product written out: std::complex's operator* adds a NaN/infinity recovery (a library call)
// that finite operands never need.
Complex times(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// int_{-pi/2}^{pi/2} d theta / (w - sin theta) = pi / f(w), f = sqrt(w-1) sqrt(w+1) ~ w at infinity.
Complex chebyshev_stieltjes(Complex w) {
  // f = +-sqrt(z), z = w^2 - 1, principal root without the libm call; |f|^2 = |z|.
  const Complex z = times(w, w) - 1.0;
  const double modulus = std::sqrt(z.real() * z.real() + z.imag() * z.imag());  // no overflow at these sizes
  Complex f;
  if (z.real() >= 0.0) {
    const double re = std::sqrt(0.5 * (modulus + z.real()));
    f = {re, 0.5 * z.imag() / re};
  } else {
    const double im = std::copysign(std::sqrt(0.5 * (modulus - z.real())), z.imag());
    f = {0.5 * z.imag() / im, im};
  }
  if (f.real() * w.real() + f.imag() * w.imag() < 0.0) f = -f;  // the branch with f/w -> 1
  return (std::numbers::pi / modulus) * std::conj(f);
}

// Strength polynomial P(u) per d theta (without Gamma0 and the length factor of the literal reading).
double strength_polynomial(WakeOptions::Strength strength, double u) {
  return strength == WakeOptions::Strength::TrailingDensity ? u : 1.0 - u * u;
}
Complex strength_polynomial(WakeOptions::Strength strength, Complex u) {
  return strength == WakeOptions::Strength::TrailingDensity ? u : 1.0 - times(u, u);
}

}  // namespace

struct WakeModel::QuadratureLevel {
  double min_distance2_h2 = 0.0;              // used where X^2 + Z^2 >= this (lengths in h = b/2)
  int node_count = 0;                         // even: node k and node n-1-k mirror each other
  std::vector<double> sin_theta;              // u_k
  std::vector<double> weight;                 // w_k
  std::vector<double> weight_strength;        // w_k P(u_k)
  std::vector<double> weight_bound_strength;  // w_k P~(theta_k)
};

struct WakeModel::StationLine {
  const QuadratureLevel* level = nullptr;
  double inv_half_span_pm = 0.0;  // 1/h [1/m]
  double x = 0.0, z = 0.0;        // wind-axis x, z of the point / half-span
  double x2_plus_z2 = 0.0;        // R^2 = (Y-u)^2 + x2_plus_z2
  double c = 0.0, c2 = 0.0;       // pole offset: C^2 = Z^2 + RC^2
  double pole_factor = 0.0;       // (1 - X/R) at the pole
  double bound_x = 0.0;           // Z/(X^2+Z^2): eq2x = bound_x * B (0 on the bound vortex's line)
  double bound_z = 0.0;           // X/(X^2+Z^2): eq2z = bound_z * B
  double lateral = 0.0;           // -Z/C: eq3y = lateral * Im T (C = 0 only if Z = 0)
  double velocity_scale_mps = 0;  // kappa mu Gamma0 L / (4 pi h), L = 1 or h (literal)
};

namespace {

WakeModel::QuadratureLevel make_level(int node_count, double min_distance_b, WakeOptions::Strength strength,
                                      Interval interval) {
  // Gauss-Legendre on the rule's interval; nodes n/2 .. n-1 mirror nodes 0 .. n/2-1 (y_c and -y_c).
  const int half = node_count / 2;
  const detail::GaussLegendreRule rule = detail::gauss_legendre(interval == Interval::Whole ? node_count : half);
  // theta = centre + half_width * t maps the rule's t in [-1, 1] onto [-pi/2, pi/2] or [-pi/2, 0].
  const double half_width = interval == Interval::Whole ? 0.5 * std::numbers::pi : 0.25 * std::numbers::pi;
  const double centre = interval == Interval::Whole ? 0.0 : -0.25 * std::numbers::pi;
  WakeModel::QuadratureLevel level;
  const double min_distance_h = 2.0 * min_distance_b;
  level.min_distance2_h2 = min_distance_h * min_distance_h;
  level.node_count = node_count;
  level.sin_theta.assign(node_count, 0.0);
  level.weight.assign(node_count, 0.0);
  level.weight_strength.assign(node_count, 0.0);
  level.weight_bound_strength.assign(node_count, 0.0);
  for (int i = 0; i < half; ++i) {
    const double theta = centre + half_width * rule.nodes[i];  // in (-pi/2, 0): the rule's nodes ascend
    const double w = half_width * rule.weights[i];
    const double u = std::sin(theta);
    const double p_negative = strength_polynomial(strength, u);   // P at theta < 0
    const double p_positive = strength_polynomial(strength, -u);  // P at the mirror node -theta
    const int mirror = node_count - 1 - i;
    level.sin_theta[i] = u;
    level.sin_theta[mirror] = -u;
    level.weight[i] = level.weight[mirror] = w;
    level.weight_strength[i] = w * p_negative;
    level.weight_strength[mirror] = w * p_positive;
    level.weight_bound_strength[i] = w * p_negative;
    level.weight_bound_strength[mirror] = -w * p_negative;  // P~(theta) = -P(-theta) for theta > 0
  }
  return level;
}

}  // namespace

WakeModel::WakeModel(WakeOptions options) : options_(options) {
  options_.validate();
  auto levels = std::make_shared<std::vector<QuadratureLevel>>();
  // With the default strength P~ = P is smooth across theta = 0; the literal reading's jumps there.
  const bool smooth_at_root = options_.strength == WakeOptions::Strength::TrailingDensity;
  const Interval far = smooth_at_root ? Interval::Whole : Interval::Halves;
  const int base = options_.base_quadrature_nodes();
  if (options_.quadrature_nodes == 0 && smooth_at_root) {
    for (const WakeOptions::QuadratureBand& band : WakeOptions::kDefaultQuadratureBands)
      levels->push_back(make_level(band.nodes, band.min_distance_b, options_.strength, far));
  } else {
    levels->push_back(make_level(base, kRefineBelow_b, options_.strength, far));
  }
  // Closer: halve the distance, double the nodes; the last level takes every point closer still.
  double min_distance_b = kRefineBelow_b;
  for (int nodes = 2 * base; nodes <= std::max(base, kMaxRefinedNodes); nodes *= 2) {
    min_distance_b *= 0.5;
    levels->push_back(make_level(nodes, min_distance_b, options_.strength, Interval::Halves));
  }
  levels->back().min_distance2_h2 = 0.0;
  levels_ = std::move(levels);

  auto fractions = std::make_shared<std::vector<double>>(options_.stations);
  const int count = options_.stations;
  for (int i = 0; i < count; ++i) {
    if (options_.placement == WakeOptions::Placement::Midpoints) {
      (*fractions)[i] = (i + 0.5) / count - 0.5;
    } else {
      (*fractions)[i] = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1) - 0.5;
    }
  }
  station_fractions_ = std::move(fractions);
}

Eigen::Matrix3d WakeModel::body_to_model_rotation(const AircraftParams& generator) const {
  return options_.axes == WakeOptions::Axes::Wind ? body_to_wind_rotation(generator.alpha_rad)
                                                  : Eigen::Matrix3d::Identity();
}

Eigen::Vector3d WakeModel::body_to_wind(const AircraftParams& generator, const Eigen::Vector3d& p_body_m) const {
  return body_to_model_rotation(generator) * p_body_m;
}

WakeModel::StationLine WakeModel::station_line(const AircraftParams& generator, double x_wind_m,
                                               double z_wind_m) const {
  StationLine line;
  const double half_span_m = 0.5 * generator.span_m;
  line.inv_half_span_pm = 1.0 / half_span_m;
  line.x = x_wind_m / half_span_m;
  line.z = z_wind_m / half_span_m;
  line.x2_plus_z2 = line.x * line.x + line.z * line.z;
  const double rc = 2.0 * options_.core_radius_b;  // r_c / h
  line.c2 = line.z * line.z + rc * rc;
  line.c = std::sqrt(line.c2);
  if (line.x * line.x > kExactPoleMinX_rc * kExactPoleMinX_rc * rc * rc) {
    line.pole_factor = 1.0 - line.x / std::sqrt(line.x * line.x - rc * rc);
  } else if (line.x2_plus_z2 > 0.0) {
    // Within ~r_c of the wing plane the pole meets the branch point of R; the value on the real axis
    // is then the better constant (the identity holds for any K; the finer rule there does the rest).
    line.pole_factor = 1.0 - line.x / std::sqrt(line.x2_plus_z2);
  } else {
    line.pole_factor = 1.0;
  }
  // On the line of the bound vortex the bound term is singular; on its extension it vanishes.
  line.bound_x = line.x2_plus_z2 > 0.0 ? line.z / line.x2_plus_z2 : 0.0;
  line.bound_z = line.x2_plus_z2 > 0.0 ? line.x / line.x2_plus_z2 : 0.0;
  line.lateral = line.c > 0.0 ? -line.z / line.c : 0.0;
  // The first (farthest) level the point is far enough for; the last takes every point.
  line.level = &levels_->back();
  for (const QuadratureLevel& level : *levels_) {
    if (line.x2_plus_z2 >= level.min_distance2_h2) {
      line.level = &level;
      break;
    }
  }
  const double length_factor_m = options_.strength == WakeOptions::Strength::LiteralGamma ? half_span_m : 1.0;
  line.velocity_scale_mps = options_.kappa * options_.mu * generator.root_circulation_m2ps() * length_factor_m /
                            (4.0 * std::numbers::pi * half_span_m);
  return line;
}

template <bool kLateral>
Eigen::Vector3d WakeModel::line_velocity(const StationLine& line, double y_wind_m) const {
  const double y = y_wind_m * line.inv_half_span_pm;
  const Complex pole(y, line.c);
  const Complex k = strength_polynomial(options_.strength, pole) * line.pole_factor;
  const double k_re = k.real(), k_im_c = k.imag() * line.c, k_im = k.imag();

  const QuadratureLevel& level = *line.level;
  Lanes sum_re = Lanes::Zero(), sum_im = Lanes::Zero(), sum_bound = Lanes::Zero();
  for (int n = 0; n < level.node_count; n += kLanes) {
    const Lanes dy = y - Eigen::Map<const Lanes>(level.sin_theta.data() + n);
    const Lanes w = Eigen::Map<const Lanes>(level.weight.data() + n);
    const Lanes dy2 = dy.square();
    const Lanes r = (dy2 + line.x2_plus_z2).sqrt();  // the one sqrt per node
    const Lanes d = dy2 + line.c2;
    const Lanes q = (r * d).inverse();  // one division gives 1/r = q d and 1/d = q r
    const Lanes inv_r = q * d;
    const Lanes inv_d = q * r;
    const Lanes w_h_minus_k =
        Eigen::Map<const Lanes>(level.weight_strength.data() + n) * (1.0 - line.x * inv_r) - w * k_re;
    sum_re += (w_h_minus_k * dy - w * k_im_c) * inv_d;
    if constexpr (kLateral) sum_im += (w_h_minus_k * line.c + w * k_im * dy) * inv_d;
    sum_bound += Eigen::Map<const Lanes>(level.weight_bound_strength.data() + n) * dy * inv_r;
  }
  // Without kLateral, Im T is incomplete and unused.
  const Complex trailing = Complex(sum_re.sum(), -sum_im.sum()) + times(k, chebyshev_stieltjes(pole));
  const double eq3z = trailing.real();
  const double eq3y = kLateral ? line.lateral * trailing.imag() : 0.0;
  const double bound = sum_bound.sum();
  const double eq2x = line.bound_x * bound;
  const double eq2z = line.bound_z * bound;

  const double s = line.velocity_scale_mps;
  if (options_.signs == WakeOptions::Signs::BiotSavart) return {s * eq2x, -s * eq3y, s * (eq3z - eq2z)};
  return {s * eq2x, s * eq3y, s * (eq3z + eq2z)};
}

Eigen::Vector3d WakeModel::velocity_wind(const AircraftParams& generator, const Eigen::Vector3d& p_wind_m) const {
  return line_velocity<true>(station_line(generator, p_wind_m.x(), p_wind_m.z()), p_wind_m.y());
}

Eigen::Vector3d WakeModel::velocity_body(const AircraftParams& generator, const Eigen::Vector3d& p_body_m) const {
  return velocity_wind(generator, body_to_wind(generator, p_body_m));
}

int WakeModel::quadrature_nodes_at(const AircraftParams& generator, double x_wind_m, double z_wind_m) const {
  return station_line(generator, x_wind_m, z_wind_m).level->node_count;
}

double WakeModel::station_offset_m(const AircraftParams& follower, int index) const {
  if (index < 0 || index >= options_.stations) throw std::out_of_range("station_offset_m: index out of range");
  return options_.follower_span_b * follower.span_m * (*station_fractions_)[index];
}

std::vector<double> WakeModel::station_offsets_m(const AircraftParams& follower) const {
  std::vector<double> offsets(options_.stations);
  for (int i = 0; i < options_.stations; ++i) offsets[i] = station_offset_m(follower, i);
  return offsets;
}

InducedCoefficients WakeModel::coefficients_from_mean_upwash(const AircraftParams& follower, double mean_vz_mps) const {
  // Eq. (4) with one lift slope for every station: Delta C_L = C_Lalpha * mean(-V_Z,i / V).
  InducedCoefficients result;
  result.delta_cl = options_.lift_slope_per_rad() * (-mean_vz_mps / follower.speed_mps);
  // Eq. (5), written as dCL (2 C_L + dCL) so that a small dCL does not cancel.
  result.delta_cd = result.delta_cl * (2.0 * follower.lift_coefficient + result.delta_cl) /
                    (std::numbers::pi * follower.oswald * follower.aspect_ratio());
  return result;
}

InducedCoefficients WakeModel::coefficients_from_upwash(const AircraftParams& follower, const double* vz_mps,
                                                        int count) const {
  if (count < 1 || vz_mps == nullptr) throw std::invalid_argument("coefficients_from_upwash: need >= 1 station");
  double sum_mps = 0.0;
  for (int i = 0; i < count; ++i) sum_mps += vz_mps[i];
  return coefficients_from_mean_upwash(follower, sum_mps / count);
}

InducedCoefficients WakeModel::follower_coefficients(const AircraftParams& leader, const AircraftParams& follower,
                                                     const Eigen::Vector3d& p_rel_body_m) const {
  const double sum_vz_mps = station_velocity_sum(leader, follower, body_to_wind(leader, p_rel_body_m),
                                                 Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  return coefficients_from_mean_upwash(follower, sum_vz_mps / options_.stations);
}

double WakeModel::station_velocity_sum(const AircraftParams& generator, const AircraftParams& follower,
                                       const Eigen::Vector3d& midpoint_model_m, const Eigen::Vector3d& span_axis_model,
                                       const Eigen::Vector3d& direction_model) const {
  return direction_model.y() == 0.0
             ? station_sum<false>(generator, follower, midpoint_model_m, span_axis_model, direction_model)
             : station_sum<true>(generator, follower, midpoint_model_m, span_axis_model, direction_model);
}

template <bool kLateral>
double WakeModel::station_sum(const AircraftParams& generator, const AircraftParams& follower,
                              const Eigen::Vector3d& midpoint_model_m, const Eigen::Vector3d& span_axis_model,
                              const Eigen::Vector3d& direction_model) const {
  const double line_m = options_.follower_span_b * follower.span_m;
  const std::vector<double>& fractions = *station_fractions_;
  double sum_mps = 0.0;
  if (span_axis_model.x() == 0.0 && span_axis_model.z() == 0.0) {
    // Flying parallel: the stations differ only in wind-axis y, so x, z and everything derived from
    // them are computed once.
    const StationLine line = station_line(generator, midpoint_model_m.x(), midpoint_model_m.z());
    for (const double fraction : fractions) {
      const double y_m = midpoint_model_m.y() + line_m * fraction * span_axis_model.y();
      sum_mps += line_velocity<kLateral>(line, y_m).dot(direction_model);
    }
  } else {
    for (const double fraction : fractions) {
      const Eigen::Vector3d p_m = midpoint_model_m + line_m * fraction * span_axis_model;
      sum_mps += line_velocity<kLateral>(station_line(generator, p_m.x(), p_m.z()), p_m.y()).dot(direction_model);
    }
  }
  return sum_mps;
}

}  // namespace upwash::aero
