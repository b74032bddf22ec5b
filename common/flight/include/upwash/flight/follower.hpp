// A follower aircraft: its autopilot, its place relative to the aircraft it follows, and its drag sensor.
#pragma once

#include "upwash/aero/formation_wake.hpp"
#include "upwash/flight/autopilot.hpp"
#include "upwash/flight/leader_path.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace upwash::flight {

/// Where the followed aircraft is believed to be at tick k, from its newest Pose (tick j < k):
/// dead reckoning p_j + v_j (k - j) dt, heading held. A follower never waits for the Pose of the
/// tick it flies to (a one-tick sensor lag), so the ticks do not serialise down a chain.
aero::AircraftPose predict_pose(const AircraftState& newest, std::uint64_t newest_tick, std::uint64_t tick,
                                double dt_s);

/// The point a follower flies relative to: the followed aircraft's predicted pose, low-passed
/// (first order, time constant tau) in position and velocity. The reference coasts at its own
/// velocity and is pulled towards the predicted pose, so a followed aircraft at constant velocity
/// is tracked without lag; its dither and its fast seeking moves are smoothed away. Heading is
/// not filtered. tau = 0: the reference is the predicted pose itself.
class ReferenceFilter {
 public:
  /// `tau_s` >= 0 (std::invalid_argument otherwise); `followed_start`: the followed aircraft at tick 0.
  ReferenceFilter(double tau_s, const AircraftState& followed_start);
  /// The reference at the new tick, from the followed aircraft's predicted pose and velocity there.
  AircraftState step(const aero::AircraftPose& followed_at, const Eigen::Vector3d& followed_velocity_mps, double dt_s);

 private:
  double tau_s_;
  AircraftState reference_;
};

/// One follower, flying at a commanded offset in the body frame of the aircraft it follows. The
/// same object runs in the in-process simulation and inside upwash-uav, so both produce the same
/// poses.
class Follower {
 public:
  /// `start_rel_m`: start offset in the followed aircraft's body frame (x stays fixed; the ESC
  /// moves y, z); `followed_start`: that aircraft's state at tick 0; `noise_seed`: seed of this
  /// follower's own measurement-noise stream; `reference_tau_s`: time constant of the ReferenceFilter
  /// it flies relative to (0: the followed aircraft's predicted pose); `bias_per_sample`: the
  /// measurement's bias grows by this much with every sample (a slow drift of the drag sensor) [-].
  Follower(std::string id, const aero::AircraftParams& params, const Eigen::Vector3d& start_rel_m,
           std::unique_ptr<Autopilot> autopilot, double noise_std, std::uint64_t noise_seed,
           const AircraftState& followed_start, const aero::AircraftParams& followed_params,
           double reference_tau_s = 0.0, double bias_per_sample = 0.0);

  const std::string& id() const { return id_; }
  const aero::AircraftParams& params() const { return params_; }
  /// World pose and velocity at the current tick (tick 0: the start, moving with the followed aircraft).
  AircraftState state() const { return {{autopilot_->position(), yaw_rad_}, velocity_mps_}; }
  /// Offset from the followed aircraft in its body frame at the current tick, as this follower
  /// knows it (from the predicted pose it flew to) [m].
  const Eigen::Vector3d& relative_position() const { return relative_m_; }
  /// The drag measurement for a true Delta C_D: adds sample n's Gaussian noise of this follower
  /// (measurement_noise(seed, n)) and the drift's bias n * bias_per_sample; n counts the calls.
  double measure(double true_delta_cd);
  /// Fly one tick of dt_s towards the commanded (y, z) offset (x held at its start), relative to
  /// the ReferenceFilter of `followed_at`, the followed aircraft's predicted pose at the new tick
  /// (predict_pose), which moves at `followed_velocity_mps`. relative_position() is then measured
  /// from `followed_at` itself.
  void step(const Eigen::Vector2d& command_yz_m, const aero::AircraftPose& followed_at,
            const Eigen::Vector3d& followed_velocity_mps, double dt_s);

 private:
  std::string id_;
  aero::AircraftParams params_;
  aero::AircraftParams followed_params_;
  double x_rel_m_;
  std::unique_ptr<Autopilot> autopilot_;
  ReferenceFilter reference_;
  double noise_std_;
  std::uint64_t noise_seed_;
  double bias_per_sample_;
  std::uint64_t samples_ = 0;  // measurements so far: the counter of the noise stream
  double yaw_rad_ = 0.0;
  Eigen::Vector3d velocity_mps_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d relative_m_ = Eigen::Vector3d::Zero();
};

/// Sample n of the standard normal stream `seed`: counter-based (a pure function of seed and n, the
/// same on every platform: splitmix64 and Box-Muller, not the library's distributions), so a
/// follower's noise at sample n never depends on how many other draws happened before it.
double measurement_noise(std::uint64_t seed, std::uint64_t n);

/// A stable 64-bit seed for a named stream (FNV-1a of the id mixed with the run seed), so every
/// process derives the same noise stream for a follower without talking to the others.
std::uint64_t stream_seed(std::uint64_t run_seed, const std::string& id);

}  // namespace upwash::flight
