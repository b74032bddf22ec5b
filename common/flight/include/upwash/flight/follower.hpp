// A follower aircraft: its autopilot, its place relative to the leader, and its drag sensor.
#pragma once

#include "upwash/aero/formation_wake.hpp"
#include "upwash/flight/autopilot.hpp"
#include "upwash/flight/leader_path.hpp"

#include <cstdint>
#include <memory>
#include <random>
#include <string>

namespace upwash::flight {

/// One follower, flying at a commanded offset in the leader's body frame. The same object runs in
/// the in-process simulation and inside upwash-uav, so both produce the same poses.
class Follower {
 public:
  /// `start_rel_m`: start offset in the leader's body frame (x stays fixed; the ESC moves y, z).
  /// `noise_seed`: seed of this follower's own measurement-noise stream.
  Follower(std::string id, const aero::AircraftParams& params, const Eigen::Vector3d& start_rel_m,
           std::unique_ptr<Autopilot> autopilot, double noise_std, std::uint64_t noise_seed, const LeaderPath& leader,
           const aero::AircraftParams& leader_params);

  const std::string& id() const { return id_; }
  const aero::AircraftParams& params() const { return params_; }
  /// World pose at the current tick.
  aero::AircraftPose pose() const;
  /// Offset from the leader in its body frame at time t_s (the leader's pose there) [m].
  Eigen::Vector3d relative_position(double t_s) const;
  /// The drag measurement for a true Delta C_D: adds this follower's Gaussian noise.
  double measure(double true_delta_cd);
  /// Fly one tick to time t_next_s towards the commanded (y, z) offset (x held at its start).
  void step(const Eigen::Vector2d& command_yz_m, double t_next_s, double dt_s);

 private:
  std::string id_;
  aero::AircraftParams params_;
  aero::AircraftParams leader_params_;
  double x_rel_m_;
  std::unique_ptr<Autopilot> autopilot_;
  double noise_std_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  const LeaderPath& leader_;
  double yaw_rad_ = 0.0;
};

/// A stable 64-bit seed for a named stream (FNV-1a of the id mixed with the run seed), so every
/// process derives the same noise stream for a follower without talking to the others.
std::uint64_t stream_seed(std::uint64_t run_seed, const std::string& id);

}  // namespace upwash::flight
