#include "upwash/sim/formation_sim.hpp"

#include "upwash/aero/formation_wake.hpp"
#include "upwash/sim/factory.hpp"

namespace upwash::sim {

RunResult run_scenario(const config::Scenario& sc, const RunOptions& options) {
  const aero::WakeModel model(sc.wake);
  const auto path = make_leader_path(sc.leader);
  const double dt = sc.dt_s;
  const std::uint64_t ticks = sc.ticks();

  std::vector<std::unique_ptr<flight::Follower>> followers;
  std::vector<std::unique_ptr<esc::ExtremumSeeker>> seekers;
  for (const config::FollowerSpec& f : sc.followers) {
    followers.push_back(make_follower(sc, f, *path));
    seekers.push_back(make_seeker(f, dt));
  }
  RunTally tally(sc, options.tally);
  std::vector<Eigen::Vector2d> commands(followers.size());
  std::vector<aero::FormationMember> members(followers.size() + 1);
  RunObserver* obs = options.observer;
  const std::uint64_t progress_every = std::max<std::uint64_t>(1, ticks / 100);

  for (std::uint64_t k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * dt;
    members[0] = {sc.leader.aircraft, path->pose_at(t)};
    for (std::size_t i = 0; i < followers.size(); ++i) members[i + 1] = {followers[i]->params(), followers[i]->pose()};
    if (obs) {
      obs->on_pose({k, t, sc.leader.id, members[0].pose.position_m, members[0].pose.yaw_rad});
      for (std::size_t i = 0; i < followers.size(); ++i)
        obs->on_pose({k, t, followers[i]->id(), members[i + 1].pose.position_m, members[i + 1].pose.yaw_rad});
    }
    for (std::size_t i = 0; i < followers.size(); ++i) {
      const Eigen::Vector3d rel = followers[i]->relative_position(t);
      const aero::InducedCoefficients c = options.cost_model
                                              ? aero::InducedCoefficients{0.0, options.cost_model(i, rel)}
                                              : aero::formation_coefficients(model, members, members[i + 1]);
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
    for (std::size_t i = 0; i < followers.size(); ++i) followers[i]->step(commands[i], t + dt, dt);
    if (options.progress && (k % progress_every == 0 || k + 1 == ticks)) options.progress(k + 1, ticks);
  }
  return tally.finish(ticks);
}

}  // namespace upwash::sim
