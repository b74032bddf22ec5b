#include "upwash/flight/follower.hpp"
#include "upwash/flight/splitmix64.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace upwash::flight {

aero::AircraftPose predict_pose(const AircraftState& newest, std::uint64_t newest_tick, std::uint64_t tick,
                                double dt_s) {
  const double ahead_s = static_cast<double>(tick - newest_tick) * dt_s;
  return {newest.pose.position_m + newest.velocity_mps * ahead_s, newest.pose.yaw_rad};
}

ReferenceFilter::ReferenceFilter(double tau_s, const AircraftState& followed_start)
    : tau_s_(tau_s), reference_(followed_start) {
  if (!(tau_s >= 0.0) || !std::isfinite(tau_s)) throw std::invalid_argument("ReferenceFilter: tau_s must be >= 0");
}

AircraftState ReferenceFilter::step(const aero::AircraftPose& followed_at, const Eigen::Vector3d& followed_velocity_mps,
                                    double dt_s) {
  if (tau_s_ == 0.0) return {followed_at, followed_velocity_mps};
  const double pull = 1.0 - std::exp(-dt_s / tau_s_);
  reference_.pose.position_m += reference_.velocity_mps * dt_s;  // coast, then correct
  reference_.velocity_mps += pull * (followed_velocity_mps - reference_.velocity_mps);
  reference_.pose.position_m += pull * (followed_at.position_m - reference_.pose.position_m);
  reference_.pose.yaw_rad = followed_at.yaw_rad;
  return reference_;
}

Follower::Follower(std::string id, const aero::AircraftParams& params, const Eigen::Vector3d& start_rel_m,
                   std::unique_ptr<Autopilot> autopilot, double noise_std, std::uint64_t noise_seed,
                   const AircraftState& followed_start, const aero::AircraftParams& followed_params,
                   double reference_tau_s, double bias_per_sample)
    : id_(std::move(id)),
      params_(params),
      followed_params_(followed_params),
      x_rel_m_(start_rel_m.x()),
      autopilot_(std::move(autopilot)),
      reference_(reference_tau_s, followed_start),
      noise_std_(noise_std),
      noise_seed_(noise_seed),
      bias_per_sample_(bias_per_sample),
      yaw_rad_(followed_start.pose.yaw_rad),
      velocity_mps_(followed_start.velocity_mps) {
  autopilot_->reset(aero::body_to_world(followed_start.pose, followed_params_.alpha_rad, start_rel_m));
  relative_m_ = aero::world_to_body(followed_start.pose, followed_params_.alpha_rad, autopilot_->position());
}

double Follower::measure(double true_delta_cd) {
  const std::uint64_t n = samples_++;
  double m = true_delta_cd + bias_per_sample_ * static_cast<double>(n);
  if (noise_std_ > 0.0) m += noise_std_ * measurement_noise(noise_seed_, n);
  return m;
}

double measurement_noise(std::uint64_t seed, std::uint64_t n) {
  const std::uint64_t key = splitmix64(seed ^ splitmix64(2 * n)), key2 = splitmix64(seed ^ splitmix64(2 * n + 1));
  // Uniform in (0, 1] and [0, 1): log never sees 0.
  const double u1 = (static_cast<double>(key >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(key2 >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void Follower::step(const Eigen::Vector2d& command_yz_m, const aero::AircraftPose& followed_at,
                    const Eigen::Vector3d& followed_velocity_mps, double dt_s) {
  // A chained follower's drag depends on where it is relative to every aircraft ahead, but its ESC
  // sees only its offset from the one it follows. Flying relative to that aircraft's raw pose, it
  // copies in the world that aircraft's dither and seeking moves, which its cost feels through
  // the wakes further ahead; in echelon8 the EKF of the second follower then locks a Hessian
  // estimate 10-100 times too large and of the wrong sign within its first ten ticks, and the
  // Newton step stalls near the start (echelon8: 1 of 7 converged). Flying relative to the smoothed
  // reference (the aircraft's moves then show in the measured offset, so the filter explains them)
  // made every follower of echelon8 (7/7) and v16 (15/15) converge with tau = 1 s; 0.2 and 0.5 s
  // left 1 to 3 stalled; measuring the offset from the reference instead stalled at every tau tried.
  const Eigen::Vector3d from_m = autopilot_->position();
  const AircraftState reference = reference_.step(followed_at, followed_velocity_mps, dt_s);
  const Eigen::Vector3d target = aero::body_to_world(reference.pose, followed_params_.alpha_rad,
                                                     Eigen::Vector3d(x_rel_m_, command_yz_m.x(), command_yz_m.y()));
  autopilot_->step(target, reference.velocity_mps, dt_s);
  yaw_rad_ = followed_at.yaw_rad;  // a follower flies parallel to the aircraft it follows
  velocity_mps_ = (autopilot_->position() - from_m) / dt_s;
  relative_m_ = aero::world_to_body(followed_at, followed_params_.alpha_rad, autopilot_->position());
}

std::uint64_t stream_seed(std::uint64_t run_seed, const std::string& id) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : id) h = (h ^ c) * 1099511628211ULL;
  // splitmix64 of the combination, so nearby seeds give unrelated streams.
  std::uint64_t z = h ^ (run_seed + 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace upwash::flight
