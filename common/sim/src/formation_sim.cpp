#include "upwash/sim/formation_sim.hpp"

#include "upwash/aero/formation_wake.hpp"
#include "upwash/sim/factory.hpp"

namespace upwash::sim {

RunResult run_scenario(const config::Scenario& sc, const RunOptions& options) {
  const aero::WakeModel model(sc.wake);
  const double dt = sc.dt_s;
  const std::uint64_t ticks = sc.ticks();
  const std::size_t leaders = sc.leaders.size();

  std::vector<std::unique_ptr<flight::LeaderPath>> paths;
  for (const config::LeaderSpec& l : sc.leaders) paths.push_back(make_leader_path(l));
  std::vector<flight::AircraftState> states = initial_states(sc), previous = states;
  std::vector<std::size_t> ahead_of(sc.followers.size());  // looked up once, not by id every tick
  for (std::size_t i = 0; i < ahead_of.size(); ++i) ahead_of[i] = sc.followed_member(i);
  std::vector<std::unique_ptr<flight::Follower>> followers;
  std::vector<std::unique_ptr<esc::ExtremumSeeker>> seekers;
  for (std::size_t i = 0; i < sc.followers.size(); ++i) {
    followers.push_back(make_follower(sc, i, states));
    seekers.push_back(make_seeker(sc.followers[i], dt));
  }
  RunTally tally(sc, options.tally);
  std::vector<Eigen::Vector2d> commands(followers.size());
  std::vector<aero::FormationMember> members(sc.members());
  std::vector<aero::AircraftPose> poses(sc.members());
  for (std::size_t m = 0; m < sc.members(); ++m) members[m].params = sc.member_aircraft(m);
  RunObserver* obs = options.observer;
  const std::uint64_t progress_every = std::max<std::uint64_t>(1, ticks / 100);

  for (std::uint64_t k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (k > 0) {  // fly to tick k: leaders on their paths, followers relative to Pose(k - 1) ahead
      std::swap(states, previous);
      for (std::size_t m = 0; m < leaders; ++m) states[m] = flight::path_state(*paths[m], k, dt);
      for (std::size_t i = 0; i < followers.size(); ++i) {
        const flight::AircraftState& ahead = previous[ahead_of[i]];
        followers[i]->step(commands[i], flight::predict_pose(ahead, k - 1, k, dt), ahead.velocity_mps, dt);
        states[leaders + i] = followers[i]->state();
      }
    }
    for (std::size_t m = 0; m < sc.members(); ++m) poses[m] = members[m].pose = states[m].pose;
    tally.add_poses(k, poses);
    if (obs)
      for (std::size_t m = 0; m < sc.members(); ++m)
        obs->on_pose({k, t, sc.member_id(m), poses[m].position_m, poses[m].yaw_rad});
    for (std::size_t i = 0; i < followers.size(); ++i) {
      const Eigen::Vector3d& rel = followers[i]->relative_position();
      const aero::InducedCoefficients c = options.cost_model
                                              ? aero::InducedCoefficients{0.0, options.cost_model(i, rel)}
                                              : aero::formation_coefficients(model, members, members[leaders + i]);
      const double cost = followers[i]->measure(c.delta_cd);
      commands[i] = seekers[i]->step({t, Eigen::Vector2d(rel.y(), rel.z()), cost});
      const esc::Estimate est = seekers[i]->estimate();
      tally.add(i, k, rel, c.delta_cd, commands[i], est.covariance);
      if (obs) {
        obs->on_sample({k, t, followers[i]->id(), rel, cost, c.delta_cd, c.delta_cl});
        obs->on_command({k + 1, followers[i]->id(), commands[i]});
        obs->on_esc_state({k, followers[i]->id(), est});
      }
    }
    if (options.progress && (k % progress_every == 0 || k + 1 == ticks)) options.progress(k + 1, ticks);
  }
  return tally.finish(ticks);
}

}  // namespace upwash::sim
