// WakeOptions and AircraftParams: their parameter tables, and setting, describing and validating
// the wake options through them.
#include "upwash/aero/wake_model.hpp"

#include <array>
#include <climits>
#include <numbers>
#include <stdexcept>

namespace upwash::aero {
namespace {

using params::Bound;
using R = params::Rows<WakeOptions>;

constexpr std::array<params::Word<WakeOptions::Strength>, 2> kStrengthWords{
    {{"trailing", WakeOptions::Strength::TrailingDensity}, {"literal", WakeOptions::Strength::LiteralGamma}}};
constexpr std::array<params::Word<WakeOptions::Signs>, 2> kSignsWords{
    {{"biot-savart", WakeOptions::Signs::BiotSavart}, {"printed", WakeOptions::Signs::Printed}}};
constexpr std::array<params::Word<WakeOptions::Axes>, 2> kAxesWords{
    {{"wind", WakeOptions::Axes::Wind}, {"body", WakeOptions::Axes::Body}}};
constexpr std::array<params::Word<WakeOptions::Placement>, 2> kPlacementWords{
    {{"tip-to-tip", WakeOptions::Placement::TipToTip}, {"midpoints", WakeOptions::Placement::Midpoints}}};
constexpr std::array<params::Word<WakeOptions::ClaUnit>, 2> kClaUnitWords{
    {{"deg", WakeOptions::ClaUnit::PerDegree}, {"rad", WakeOptions::ClaUnit::PerRadian}}};

params::Row<WakeOptions> quadrature_nodes_row() {
  params::Row<WakeOptions> r =
      R::integer("quadrature_nodes", &WakeOptions::quadrature_nodes, 0, INT_MAX,
                 "Gauss-Legendre nodes per integral beyond 0.5 b from the bound vortex (doubled each time the distance "
                 "halves closer in): 0 = the accuracy-checked default (" +
                     std::to_string(WakeOptions::kDefaultQuadratureBands.front().nodes) + " to " +
                     std::to_string(WakeOptions::kDefaultQuadratureNodes) + " by distance), else an even count");
  r.range = "0, or even in [2, " + std::to_string(WakeOptions::kMaxQuadratureNodes) + "]";
  r.check = [](const WakeOptions& o) {
    const int q = o.quadrature_nodes;
    if (q != 0 && (q < 2 || q > WakeOptions::kMaxQuadratureNodes || q % 2 != 0))
      throw std::invalid_argument("must be 0 (default) or an even number in [2, " +
                                  std::to_string(WakeOptions::kMaxQuadratureNodes) + "], got " + std::to_string(q));
  };
  return r;
}

[[noreturn]] void refuse(const std::string& name, const std::string& why) {
  throw std::invalid_argument("wake option '" + name + "': " + why);
}

}  // namespace

const params::Table<WakeOptions>& wake_options_table() {
  static const params::Table<WakeOptions> table({
      R::word("strength", &WakeOptions::strength, kStrengthWords,
              "vortex strength in eqs. (2), (3): trailing = -dGamma/dy_c (lifting-line density), literal = Gamma(y_c) "
              "as printed"),
      R::word("signs", &WakeOptions::signs, kSignsWords,
              "term signs: biot-savart (V_X = eq2x, V_Y = -eq3y, V_Z = eq3z - eq2z) or printed (all +)"),
      R::word("axes", &WakeOptions::axes, kAxesWords,
              "trailing filaments along wind (velocity) or body x; wind also takes V_Z in wind axes"),
      R::word("placement", &WakeOptions::placement, kPlacementWords,
              "follower stations: tip-to-tip (evenly, both tips included) or midpoints (of N equal segments)"),
      R::number("core_radius_b", &WakeOptions::core_radius_b, "b", Bound::NonNegative,
                "r_c, trailing-vortex core radius in generator spans (eq. (3) denominator only)"),
      R::number("kappa", &WakeOptions::kappa, "-", Bound::NonNegative, "kappa, decay of wake strength"),
      R::number("mu", &WakeOptions::mu, "-", Bound::NonNegative, "mu, filament interaction coefficient"),
      R::number("lift_slope", &WakeOptions::lift_slope, "lift_slope_unit", Bound::Positive,
                "C_Lalpha of the follower in eq. (4)"),
      R::word("lift_slope_unit", &WakeOptions::lift_slope_unit, kClaUnitWords,
              "unit of lift_slope: deg (per degree) or rad (per radian)"),
      R::integer("stations", &WakeOptions::stations, 1, INT_MAX,
                 "N, statistical points on the follower's quarter-chord line in eq. (4)"),
      R::number("follower_span_b", &WakeOptions::follower_span_b, "follower spans", Bound::Positive,
                "length of the station line (1 = the follower's own span)"),
      quadrature_nodes_row(),
  });
  return table;
}

const params::Table<AircraftParams>& aircraft_table() {
  using A = params::Rows<AircraftParams>;
  static const params::Table<AircraftParams> table({
      A::number("speed_mps", &AircraftParams::speed_mps, "m/s", Bound::Positive, "airspeed V_inf"),
      A::degrees("alpha_deg", &AircraftParams::alpha_rad, "angle of attack = pitch in level flight"),
      A::number("lift_coefficient", &AircraftParams::lift_coefficient, "-", Bound::Positive, "C_L"),
      A::number("span_m", &AircraftParams::span_m, "m", Bound::Positive, "wing span b"),
      A::number("area_m2", &AircraftParams::area_m2, "m^2", Bound::Positive, "wing area S"),
      A::number("oswald", &AircraftParams::oswald, "-", Bound::Positive, "Oswald efficiency e0"),
  });
  return table;
}

void WakeOptions::set(const std::string& name, const std::string& value) {
  const params::Row<WakeOptions>* row = wake_options_table().find(name);
  if (row == nullptr)
    throw std::invalid_argument("unknown wake option '" + name +
                                "' (valid: " + params::join(wake_options_table().keys()) + ")");
  WakeOptions updated = *this;  // leave *this untouched if the value is refused
  params::Value v;
  v.scalar = value;
  try {
    row->parse(updated, v, {});
    if (row->check) row->check(updated);
  } catch (const std::invalid_argument& e) {
    refuse(name, e.what());
  }
  *this = updated;
}

std::vector<std::string> WakeOptions::describe() const {
  std::vector<std::string> lines;
  for (const auto& row : wake_options_table().rows()) {
    const std::string range = row.range.empty() ? "" : ", " + row.range;
    lines.push_back(row.key + " = " + row.show(*this) + "  -- " + row.help + range);
  }
  return lines;
}

std::vector<std::string> WakeOptions::names() { return wake_options_table().keys(); }

void WakeOptions::validate() const {
  wake_options_table().validate(*this, [](const std::string& key, const std::string& why) { refuse(key, why); });
}

double WakeOptions::lift_slope_per_rad() const {
  return lift_slope_unit == ClaUnit::PerDegree ? lift_slope * 180.0 / std::numbers::pi : lift_slope;
}

}  // namespace upwash::aero
