#include "upwash/sim/factory.hpp"

#include <numbers>
#include <stdexcept>

namespace upwash::sim {

std::unique_ptr<flight::LeaderPath> make_leader_path(const config::LeaderSpec& leader) {
  const Eigen::Vector3d start_m(leader.along_m, leader.lateral_m, leader.altitude_m);
  if (leader.path == config::PathKind::Meander)
    return flight::make_meander_path(leader.aircraft.speed_mps, start_m, leader.meander_amplitude_m,
                                     leader.meander_period_s);
  if (leader.path == config::PathKind::Turn)
    return flight::make_turn_path(leader.aircraft.speed_mps, start_m, leader.turn_rate_dps * std::numbers::pi / 180.0,
                                  leader.turn_start_s, leader.turn_duration_s);
  return flight::make_straight_path(leader.aircraft.speed_mps, start_m);
}

std::vector<flight::AircraftState> initial_states(const config::Scenario& sc) {
  std::vector<flight::AircraftState> states(sc.members());
  std::vector<bool> done(sc.members(), false);
  for (std::size_t m = 0; m < sc.leaders.size(); ++m) {
    states[m] = flight::path_state(*make_leader_path(sc.leaders[m]), 0, sc.dt_s);
    done[m] = true;
  }
  // A follower after the aircraft it follows; chains are acyclic (load_scenario checks), so each
  // pass places at least one more.
  for (std::size_t pass = 0; pass < sc.followers.size(); ++pass)
    for (std::size_t i = 0; i < sc.followers.size(); ++i) {
      const std::size_t m = sc.follower_member(i), ahead = sc.followed_member(i);
      if (done[m] || !done[ahead]) continue;
      states[m] = make_follower(sc, i, states)->state();
      done[m] = true;
    }
  for (std::size_t m = 0; m < sc.members(); ++m)
    if (!done[m]) throw std::logic_error("initial_states: " + sc.member_id(m) + " follows in a cycle");
  return states;
}

std::unique_ptr<esc::ExtremumSeeker> make_seeker(const config::FollowerSpec& f, double dt_s) {
  std::unique_ptr<esc::ExtremumSeeker> seeker = f.controller.make(f.envelope, dt_s);
  seeker->reset(Eigen::Vector2d(f.start_m.y(), f.start_m.z()));
  return seeker;
}

std::unique_ptr<flight::Follower> make_follower(const config::Scenario& sc, std::size_t follower,
                                                const std::vector<flight::AircraftState>& start) {
  const config::FollowerSpec& f = sc.followers.at(follower);
  const std::size_t ahead = sc.followed_member(follower);
  std::unique_ptr<flight::Autopilot> autopilot = f.autopilot == config::AutopilotKind::SecondOrder
                                                     ? flight::make_second_order_autopilot(f.second_order)
                                                     : flight::make_ideal_autopilot();
  // Both noise options resolve here, where upwash-uav builds its aircraft too (sim::make_follower):
  // the distributed run flies the same noise and drift as the in-process one.
  const double bias_per_sample = f.bias_drift_per_s * f.aircraft.own_induced_drag() * sc.dt_s;
  return std::make_unique<flight::Follower>(f.id, f.aircraft, f.start_m, std::move(autopilot), f.effective_noise_std(),
                                            flight::stream_seed(sc.seed, f.id), start.at(ahead),
                                            sc.member_aircraft(ahead), f.reference_tau_s, bias_per_sample);
}

}  // namespace upwash::sim
