// Where the leading aircraft flies: the formation's reference trajectory.
#pragma once

#include "upwash/aero/formation_wake.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace upwash::flight {

/// What an aircraft's Pose sample says: where it is and how it moves (world frame).
struct AircraftState {
  aero::AircraftPose pose;
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
};

/// A leader's pose as a function of time; level flight at constant airspeed.
class LeaderPath {
 public:
  virtual ~LeaderPath() = default;
  /// World pose at time t_s.
  virtual aero::AircraftPose pose_at(double t_s) const = 0;
  virtual std::string name() const = 0;
};

/// Straight and level along world +x at speed_mps, from `start_m` (world position at t = 0).
std::unique_ptr<LeaderPath> make_straight_path(double speed_mps, const Eigen::Vector3d& start_m);

/// A lateral sine meander y = A sin(2 pi t / T) while advancing at speed_mps; heading follows the
/// path tangent, so the wake (and the optimum) swings with it: the paper's "meandering leader".
/// `start_m` is the centre line's position at t = 0.
std::unique_ptr<LeaderPath> make_meander_path(double speed_mps, const Eigen::Vector3d& start_m, double amplitude_m,
                                              double period_s);

/// Straight along world +x until `turn_start_s`, then a level turn at the constant yaw rate
/// `rate_rps` (> 0 turns towards +y, left) for `turn_duration_s`, then straight again on the new
/// heading. Turn radius V / rate (152 m/s at 3 deg/s: 2.9 km). `start_m` is the position at t = 0.
std::unique_ptr<LeaderPath> make_turn_path(double speed_mps, const Eigen::Vector3d& start_m, double rate_rps,
                                           double turn_start_s, double turn_duration_s);

/// A leader's state at tick `tick` (t = tick dt_s): its pose there and the velocity of a one-tick
/// forward difference of its path, as its Pose sample carries it.
AircraftState path_state(const LeaderPath& path, std::uint64_t tick, double dt_s);

}  // namespace upwash::flight
