// Where the leading aircraft flies: the formation's reference trajectory.
#pragma once

#include "upwash/aero/formation_wake.hpp"

#include <memory>
#include <string>

namespace upwash::flight {

/// A leader's pose as a function of time; level flight at constant airspeed.
class LeaderPath {
 public:
  virtual ~LeaderPath() = default;
  /// World pose at time t_s.
  virtual aero::AircraftPose pose_at(double t_s) const = 0;
  virtual std::string name() const = 0;
};

/// Straight and level along world +x at speed_mps, at altitude_m.
std::unique_ptr<LeaderPath> make_straight_path(double speed_mps, double altitude_m);

/// A lateral sine meander y = A sin(2 pi t / T) while advancing at speed_mps; heading follows the
/// path tangent, so the wake (and the optimum) swings with it: the paper's "meandering leader".
std::unique_ptr<LeaderPath> make_meander_path(double speed_mps, double altitude_m, double amplitude_m, double period_s);

}  // namespace upwash::flight
