// The drag-minimising offset of a follower behind the aircraft ahead, found by a global search.
#pragma once

#include "upwash/aero/formation_wake.hpp"
#include "upwash/aero/wake_model.hpp"
#include "upwash/config/scenario.hpp"

#include <functional>
#include <vector>

namespace upwash::sim {

/// The best (y, z) at a given x in the followed aircraft's body frame.
struct Optimum {
  double y_m = 0.0, z_m = 0.0;  ///< location [m]
  double delta_cd = 0.0;        ///< Delta C_D there [-]
  double delta_cl = 0.0;        ///< Delta C_L there [-]
  double reduction_pct = 0.0;   ///< -Delta C_D as a percentage of the follower's own induced drag
};

/// Global search of `coefficients(y, z)` on one side (side = +1 left, y > 0; -1 right): a dense
/// grid over |y| in [0, 3b], z in [-1b, 1b] (every cell evaluated, so a local minimum cannot hide
/// the global one), then a shrinking compass search from the best few cells, to 1e-6 b.
Optimum find_optimum(const std::function<aero::InducedCoefficients(double y_m, double z_m)>& coefficients,
                     double span_m, double own_induced_drag, int side);

/// The search for a follower at x_m behind a lone leader.
Optimum find_optimum(const aero::WakeModel& model, const aero::AircraftParams& leader,
                     const aero::AircraftParams& follower, double x_m, int side);

/// The search for follower `follower` of `scenario` at its x behind the aircraft it follows, on its
/// start side, with every other aircraft where `poses` (member order) has it: its own optimum given
/// where the others are.
Optimum find_formation_optimum(const aero::WakeModel& model, const config::Scenario& scenario, std::size_t follower,
                               const std::vector<aero::AircraftPose>& poses);

}  // namespace upwash::sim
