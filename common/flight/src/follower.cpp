#include "upwash/flight/follower.hpp"

namespace upwash::flight {

Follower::Follower(std::string id, const aero::AircraftParams& params, const Eigen::Vector3d& start_rel_m,
                   std::unique_ptr<Autopilot> autopilot, double noise_std, std::uint64_t noise_seed,
                   const LeaderPath& leader, const aero::AircraftParams& leader_params)
    : id_(std::move(id)),
      params_(params),
      leader_params_(leader_params),
      x_rel_m_(start_rel_m.x()),
      autopilot_(std::move(autopilot)),
      noise_std_(noise_std),
      rng_(noise_seed),
      leader_(leader) {
  const aero::AircraftPose lp = leader_.pose_at(0.0);
  autopilot_->reset(aero::body_to_world(lp, leader_params_.alpha_rad, start_rel_m));
  yaw_rad_ = lp.yaw_rad;
}

aero::AircraftPose Follower::pose() const { return {autopilot_->position(), yaw_rad_}; }

Eigen::Vector3d Follower::relative_position(double t_s) const {
  return aero::world_to_body(leader_.pose_at(t_s), leader_params_.alpha_rad, autopilot_->position());
}

double Follower::measure(double true_delta_cd) {
  if (noise_std_ <= 0.0) return true_delta_cd;
  return true_delta_cd + noise_std_ * normal_(rng_);
}

void Follower::step(const Eigen::Vector2d& command_yz_m, double t_next_s, double dt_s) {
  const aero::AircraftPose now = leader_.pose_at(t_next_s - dt_s);
  const aero::AircraftPose next = leader_.pose_at(t_next_s);
  const Eigen::Vector3d target = aero::body_to_world(next, leader_params_.alpha_rad,
                                                     Eigen::Vector3d(x_rel_m_, command_yz_m.x(), command_yz_m.y()));
  const Eigen::Vector3d leader_velocity_mps = (next.position_m - now.position_m) / dt_s;
  autopilot_->step(target, leader_velocity_mps, dt_s);
  yaw_rad_ = next.yaw_rad;  // a follower flies parallel to its leader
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
