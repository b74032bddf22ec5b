#include "upwash/sim/factory.hpp"

namespace upwash::sim {

std::unique_ptr<flight::LeaderPath> make_leader_path(const config::LeaderSpec& leader) {
  if (leader.path == config::PathKind::Meander)
    return flight::make_meander_path(leader.aircraft.speed_mps, leader.altitude_m, leader.meander_amplitude_m,
                                     leader.meander_period_s);
  return flight::make_straight_path(leader.aircraft.speed_mps, leader.altitude_m);
}

std::unique_ptr<esc::ExtremumSeeker> make_seeker(const config::FollowerSpec& f, double dt_s) {
  std::unique_ptr<esc::ExtremumSeeker> seeker = f.controller.make(f.envelope, dt_s);
  seeker->reset(Eigen::Vector2d(f.start_m.y(), f.start_m.z()));
  return seeker;
}

std::unique_ptr<flight::Follower> make_follower(const config::Scenario& sc, const config::FollowerSpec& f,
                                                const flight::LeaderPath& path) {
  std::unique_ptr<flight::Autopilot> autopilot = f.autopilot == config::AutopilotKind::SecondOrder
                                                     ? flight::make_second_order_autopilot(f.second_order)
                                                     : flight::make_ideal_autopilot();
  return std::make_unique<flight::Follower>(f.id, f.aircraft, f.start_m, std::move(autopilot), f.noise_std,
                                            flight::stream_seed(sc.seed, f.id), path, sc.leader.aircraft);
}

}  // namespace upwash::sim
