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
  RunResult result;
  result.ticks = ticks;
  for (const config::FollowerSpec& f : sc.followers) {
    followers.push_back(make_follower(sc, f, *path));
    seekers.push_back(make_seeker(f, dt));
    FollowerResult r;
    r.id = f.id;
    if (options.known_optima.size() == sc.followers.size())
      r.optimum = options.known_optima[result.followers.size()];
    else if (options.find_optima)
      r.optimum = find_optimum(model, sc.leader.aircraft, f.aircraft, f.start_m.x(), f.start_m.y() >= 0 ? 1 : -1);
    result.followers.push_back(std::move(r));
  }
  std::vector<std::vector<TrackPoint>> tracks(followers.size());
  const bool have_optima = options.find_optima || options.known_optima.size() == sc.followers.size();
  const bool need_tracks = options.keep_tracks || have_optima;
  for (auto& t : tracks) t.reserve(need_tracks ? ticks : 0);
  std::vector<Eigen::Vector2d> commands(followers.size());
  std::vector<aero::FormationMember> members(followers.size() + 1);
  RunObserver* obs = options.observer;
  const std::uint64_t progress_every = std::max<std::uint64_t>(1, ticks / 100);
  std::vector<double> last_second_dcd(followers.size(), 0.0);
  std::vector<int> last_second_n(followers.size(), 0);
  std::vector<Eigen::Vector3d> last_rel_m(followers.size(), Eigen::Vector3d::Zero());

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
      last_rel_m[i] = rel;
      const double cost = followers[i]->measure(c.delta_cd);
      const Eigen::Vector2d yz(rel.y(), rel.z());
      commands[i] = seekers[i]->step({t, yz, cost});
      const esc::Estimate est = seekers[i]->estimate();
      result.followers[i].fitness_j += kEq30Weights.dot(est.covariance) * dt;
      if (need_tracks) tracks[i].push_back({t, yz, commands[i], c.delta_cd});
      if (t > sc.duration_s - 1.0) {
        last_second_dcd[i] += c.delta_cd;
        ++last_second_n[i];
      }
      if (obs) {
        obs->on_sample({k, t, followers[i]->id(), rel, cost, c.delta_cd, c.delta_cl});
        obs->on_command({k + 1, followers[i]->id(), commands[i]});
        obs->on_esc_state({k, followers[i]->id(), est});
      }
    }
    for (std::size_t i = 0; i < followers.size(); ++i) followers[i]->step(commands[i], t + dt, dt);
    if (options.progress && (k % progress_every == 0 || k + 1 == ticks)) options.progress(k + 1, ticks);
  }

  const double b = sc.leader.aircraft.span_m;
  for (std::size_t i = 0; i < followers.size(); ++i) {
    FollowerResult& r = result.followers[i];
    r.final_offset_b = last_rel_m[i] / b;
    r.drag_reduction_pct = last_second_n[i] ? -100.0 * (last_second_dcd[i] / last_second_n[i]) /
                                                  followers[i]->params().own_induced_drag()
                                            : 0.0;
    if (have_optima)
      r.metrics = convergence_metrics(tracks[i], Eigen::Vector2d(r.optimum.y_m, r.optimum.z_m), b, sc.converge_radius_b);
    if (options.keep_tracks) r.track = std::move(tracks[i]);
  }
  return result;
}

}  // namespace upwash::sim
