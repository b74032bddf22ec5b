// Continuous horseshoe-vortex wake of a lifting wing (paper eqs. (1), (2), (3)) and the
// induced lift/drag coefficients of a follower in it (eqs. (4), (5)).
//
// Frames (DESIGN.md section 4): body frame x forward, y left, z up, origin at
// the midpoint of the generating aircraft's quarter-chord line. Wind axes: the
// body frame rotated by alpha about y so that x lies along the flight velocity;
// the free-trailing filaments run along wind-axis -x.
#pragma once

#include "upwash/params/table.hpp"

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace upwash::aero {

/// Flight condition and geometry of one aircraft (paper section 5.1 values as defaults).
struct AircraftParams {
  double speed_mps = 152.0;                ///< airspeed V_inf [m/s]
  double alpha_rad = 0.07853981633974483;  ///< angle of attack = pitch in level flight [rad] (4.5 deg)
  double lift_coefficient = 0.2134;        ///< C_L [-]
  double span_m = 9.144;                   ///< b [m]
  double area_m2 = 27.8709;                ///< S [m^2]
  double oswald = 0.95;                    ///< e0 [-]

  double aspect_ratio() const { return span_m * span_m / area_m2; }
  /// Root circulation Gamma0 = 2 V S C_L / (b pi) [m^2/s] (eq. (1)).
  double root_circulation_m2ps() const;
  /// The aircraft's own induced drag coefficient C_L^2 / (pi e0 AR) [-].
  double own_induced_drag() const;
};

/// How to read the printed equations; defaults are DESIGN.md section 5.
struct WakeOptions {
  enum class Strength { TrailingDensity, LiteralGamma };  ///< -dGamma/dy_c (default) or Gamma(y_c) as printed
  enum class Signs { BiotSavart, Printed };  ///< signs checked against a filament sum, or eqs. (2), (3) as printed
  enum class Axes { Wind, Body };            ///< trailing filaments along velocity (default) or body x
  enum class Placement {
    TipToTip,
    Midpoints
  };  ///< N stations from tip to tip inclusive, or at N equal-segment midpoints
  enum class ClaUnit { PerDegree, PerRadian };

  /// One band of the default quadrature rule: `nodes` Gauss-Legendre nodes per integral for points at least
  /// `min_distance_b` generator spans from the bound-vortex line (distance sqrt(x^2 + z^2) in wind axes).
  struct QuadratureBand {
    double min_distance_b;
    int nodes;
  };
  /// The default rule (quadrature_nodes == 0, strength=trailing), farthest band first, one rule over the
  /// whole theta range; closer than the last band (0.5 b), a rule on each half of it with twice the last
  /// band's nodes, doubled again each time the distance halves. The integrands are smooth on the scale of
  /// that distance, so farther points need fewer nodes. With the core-radius pole subtracted analytically
  /// (see wake_model.cpp), the worst velocity error of each band, at its near edge, all round the bound
  /// vortex, |y| <= 4b, tip cores included, relative to max(|V|, 0.01 kappa mu Gamma0 / b), measured against
  /// adaptive quadrature (tests/unit/aero/test_wake_quadrature.cpp, which prints them), is 3.7e-11 (4 b),
  /// 3.6e-11 (2 b), 5.8e-12 (1.5 b), 1.2e-11 (1 b), 6.5e-11 (0.5 b): the required 1e-9 with a factor 15 to
  /// spare; two nodes fewer in any band cost at least a factor 8. The literal reading (strength=literal)
  /// keeps kDefaultQuadratureNodes, split at theta = 0, at every distance beyond 0.5 b.
  static constexpr std::array<QuadratureBand, 5> kDefaultQuadratureBands{
      {{4.0, 10}, {2.0, 12}, {1.5, 14}, {1.0, 16}, {0.5, 22}}};
  /// Nodes of the default rule's nearest band (0.5 b to 1 b from the bound vortex).
  static constexpr int kDefaultQuadratureNodes = kDefaultQuadratureBands.back().nodes;
  /// Largest quadrature_nodes accepted by set()/validate().
  static constexpr int kMaxQuadratureNodes = 4096;

  Strength strength = Strength::TrailingDensity;
  Signs signs = Signs::BiotSavart;
  Axes axes = Axes::Wind;
  Placement placement = Placement::TipToTip;
  double core_radius_b = 0.05;  ///< r_c in generator spans (eq. (3) denominator only)
  double kappa = 1.0;           ///< decay of wake strength [-]
  double mu = 1.6;              ///< filament interaction coefficient [-]
  double lift_slope = 0.0489;   ///< C_Lalpha, in lift_slope_unit
  ClaUnit lift_slope_unit = ClaUnit::PerDegree;
  int stations = 21;             ///< N statistical points on the follower's quarter-chord line
  double follower_span_b = 1.0;  ///< station line length in follower spans (1 = its own span)
  int quadrature_nodes = 0;      ///< Gauss-Legendre nodes per integral beyond 0.5 b; 0 = kDefaultQuadratureBands

  /// Set one option by name, e.g. set("core_radius_b", "0.1"), set("strength", "literal").
  /// Throws std::invalid_argument naming the option and the reason on an unknown name or bad value.
  void set(const std::string& name, const std::string& value);
  /// Names accepted by set(), each with a one-line description and its current value.
  std::vector<std::string> describe() const;
  /// Names accepted by set(), in the order describe() lists them.
  static std::vector<std::string> names();
  /// Throws std::invalid_argument (naming the option) if a field holds a value set() would refuse.
  void validate() const;
  /// C_Lalpha converted to per radian [1/rad].
  double lift_slope_per_rad() const;
  /// The node count used 0.5 b to 1 b from the bound vortex (quadrature_nodes or the default's), the base of
  /// the refinement closer in.
  int base_quadrature_nodes() const { return quadrature_nodes > 0 ? quadrature_nodes : kDefaultQuadratureNodes; }
};

/// The wake options' parameter table (names, ranges, help; set(), describe() and the scenario's `wake:` use it).
const params::Table<WakeOptions>& wake_options_table();
/// The aircraft's parameter table (a scenario's `aircraft:`, the lab's `--set`).
const params::Table<AircraftParams>& aircraft_table();

/// Induced coefficient changes of a follower (eqs. (4), (5)).
struct InducedCoefficients {
  double delta_cl = 0.0;  ///< Delta C_L [-]
  double delta_cd = 0.0;  ///< Delta C_D [-] (negative = drag saved)
};

/// Rotation taking vectors from a body frame pitched up by alpha to its wind axes (level flight).
Eigen::Matrix3d body_to_wind_rotation(double alpha_rad);

/// The wake of one generating aircraft; precomputes quadrature so that each
/// evaluation is cheap (this is the project's hot path).
class WakeModel {
 public:
  /// Validates the options (std::invalid_argument on a bad field) and builds the quadrature rules.
  explicit WakeModel(WakeOptions options = {});

  const WakeOptions& options() const { return options_; }

  /// Velocity [m/s] induced at a point given in the generator's wind axes [m], in wind axes.
  /// Singular on the bound-vortex line itself (x = z = 0, |y| <= b/2); zero bound-vortex part on
  /// that line's extension.
  Eigen::Vector3d velocity_wind(const AircraftParams& generator, const Eigen::Vector3d& p_wind_m) const;

  /// Velocity [m/s] induced at a point given in the generator's body frame [m], in wind axes
  /// (body->wind rotation by alpha, or none with Axes::Body).
  Eigen::Vector3d velocity_body(const AircraftParams& generator, const Eigen::Vector3d& p_body_m) const;

  /// Point in the generator's body frame -> its wind axes (identity with Axes::Body).
  Eigen::Vector3d body_to_wind(const AircraftParams& generator, const Eigen::Vector3d& p_body_m) const;

  /// The rotation body_to_wind() applies: body_to_wind_rotation(alpha), or identity with Axes::Body.
  Eigen::Matrix3d body_to_model_rotation(const AircraftParams& generator) const;

  /// Lateral offsets [m] of the follower's N stations from its quarter-chord midpoint.
  std::vector<double> station_offsets_m(const AircraftParams& follower) const;

  /// Lateral offset [m] of station `index` (0 .. stations-1, from the right tip, y < 0, leftwards).
  double station_offset_m(const AircraftParams& follower, int index) const;

  /// Eqs. (4), (5) from the wind-axis upwash V_Z [m/s] at each station (follower's own C_L, e0, AR).
  InducedCoefficients coefficients_from_upwash(const AircraftParams& follower, const double* vz_mps, int count) const;

  /// Eqs. (4), (5) from the station mean of V_Z [m/s] (eq. (4) is linear in V_Z, so the mean is all it needs).
  InducedCoefficients coefficients_from_mean_upwash(const AircraftParams& follower, double mean_vz_mps) const;

  /// Delta C_L, Delta C_D of a follower whose quarter-chord midpoint sits at p_rel_body_m in the
  /// leader's body frame (follower flying parallel to the leader).
  InducedCoefficients follower_coefficients(const AircraftParams& leader, const AircraftParams& follower,
                                            const Eigen::Vector3d& p_rel_body_m) const;

  /// Sum over the follower's stations of the velocity [m/s] induced by `generator`, projected on the unit
  /// vector `direction_model`, station i at midpoint_model_m + station_offset_m(follower, i) * span_axis_model.
  /// Points and directions in the generator's model frame (wind axes, or body axes with Axes::Body). The
  /// work of one generator-follower pair in eq. (4); a follower flying parallel (span axis along model y)
  /// shares one set of per-line constants between its stations.
  double station_velocity_sum(const AircraftParams& generator, const AircraftParams& follower,
                              const Eigen::Vector3d& midpoint_model_m, const Eigen::Vector3d& span_axis_model,
                              const Eigen::Vector3d& direction_model) const;

  /// Total Gauss-Legendre nodes used for a point at (x, z) in wind axes [m] behind/ahead of the
  /// generator (the rule depends on the distance from the bound vortex).
  int quadrature_nodes_at(const AircraftParams& generator, double x_wind_m, double z_wind_m) const;

  struct QuadratureLevel;  // one mirrored Gauss-Legendre rule on theta (defined in wake_model.cpp)

 private:
  struct StationLine;  // per-call constants of points sharing wind-axis x and z
  StationLine station_line(const AircraftParams& generator, double x_wind_m, double z_wind_m) const;
  // The velocity at wind-axis y on `line`; without kLateral, V_Y is left 0 (it alone costs work per node).
  template <bool kLateral>
  Eigen::Vector3d line_velocity(const StationLine& line, double y_wind_m) const;
  // station_velocity_sum() with or without the V_Y work.
  template <bool kLateral>
  double station_sum(const AircraftParams& generator, const AircraftParams& follower,
                     const Eigen::Vector3d& midpoint_model_m, const Eigen::Vector3d& span_axis_model,
                     const Eigen::Vector3d& direction_model) const;

  WakeOptions options_;
  // Rules on theta in [-pi/2, pi/2], farthest band first (each knows the distance it starts at); shared so
  // that copies of a model are cheap.
  std::shared_ptr<const std::vector<QuadratureLevel>> levels_;
  // Station i's offset from the follower's midpoint in station-line lengths (station_offset_m()).
  std::shared_ptr<const std::vector<double>> station_fractions_;
};

}  // namespace upwash::aero
