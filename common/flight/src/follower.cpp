#include "upwash/flight/follower.hpp"

namespace upwash::flight {

aero::AircraftPose predict_pose(const AircraftState& newest, std::uint64_t newest_tick, std::uint64_t tick,
                                double dt_s) {
  const double ahead_s = static_cast<double>(tick - newest_tick) * dt_s;
  return {newest.pose.position_m + newest.velocity_mps * ahead_s, newest.pose.yaw_rad};
}

Follower::Follower(std::string id, const aero::AircraftParams& params, const Eigen::Vector3d& start_rel_m,
                   std::unique_ptr<Autopilot> autopilot, double noise_std, std::uint64_t noise_seed,
                   const AircraftState& followed_start, const aero::AircraftParams& followed_params)
    : id_(std::move(id)),
      params_(params),
      followed_params_(followed_params),
      x_rel_m_(start_rel_m.x()),
      autopilot_(std::move(autopilot)),
      noise_std_(noise_std),
      rng_(noise_seed),
      yaw_rad_(followed_start.pose.yaw_rad),
      velocity_mps_(followed_start.velocity_mps) {
  autopilot_->reset(aero::body_to_world(followed_start.pose, followed_params_.alpha_rad, start_rel_m));
  relative_m_ = aero::world_to_body(followed_start.pose, followed_params_.alpha_rad, autopilot_->position());
}

double Follower::measure(double true_delta_cd) {
  if (noise_std_ <= 0.0) return true_delta_cd;
  return true_delta_cd + noise_std_ * normal_(rng_);
}

void Follower::step(const Eigen::Vector2d& command_yz_m, const aero::AircraftPose& followed_at,
                    const Eigen::Vector3d& followed_velocity_mps, double dt_s) {
  const Eigen::Vector3d from_m = autopilot_->position();
  const Eigen::Vector3d target = aero::body_to_world(followed_at, followed_params_.alpha_rad,
                                                     Eigen::Vector3d(x_rel_m_, command_yz_m.x(), command_yz_m.y()));
  autopilot_->step(target, followed_velocity_mps, dt_s);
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
