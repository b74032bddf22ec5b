#include "upwash/sim/run_tally.hpp"

#include "upwash/aero/wake_model.hpp"

#include <utility>

namespace upwash::sim {

RunTally::RunTally(const config::Scenario& scenario, const TallyOptions& options)
    : scenario_(scenario),
      keep_tracks_(options.keep_tracks),
      have_optima_(options.find_optima || options.known_optima.size() == scenario.followers.size()),
      need_tracks_(keep_tracks_ || have_optima_),
      followers_(scenario.followers.size()),
      results_(scenario.followers.size()) {
  const bool known = options.known_optima.size() == scenario.followers.size();
  const aero::WakeModel model(scenario.wake);
  for (std::size_t i = 0; i < results_.size(); ++i) {
    const config::FollowerSpec& spec = scenario.followers[i];
    results_[i].id = spec.id;
    if (known)
      results_[i].optimum = options.known_optima[i];
    else if (options.find_optima)
      results_[i].optimum = find_optimum(model, scenario.leader.aircraft, spec.aircraft, spec.start_m.x(),
                                         spec.start_m.y() >= 0 ? 1 : -1);
    if (need_tracks_) followers_[i].track.reserve(scenario.ticks());
  }
}

void RunTally::add(std::size_t follower, std::uint64_t tick, const Eigen::Vector3d& relative_m, double delta_cd_true,
                   const Eigen::Vector2d& command_m, const Eigen::Vector4d& covariance) {
  const double dt = scenario_.dt_s;
  const double t = static_cast<double>(tick) * dt;
  Follower& f = followers_[follower];
  f.last_rel_m = relative_m;
  results_[follower].fitness_j += kEq30Weights.dot(covariance) * dt;
  if (need_tracks_) f.track.push_back({t, Eigen::Vector2d(relative_m.y(), relative_m.z()), command_m, delta_cd_true});
  if (t > scenario_.duration_s - 1.0) {
    f.last_second_dcd += delta_cd_true;
    ++f.last_second_n;
  }
}

RunResult RunTally::finish(std::uint64_t ticks) {
  const double b = scenario_.leader.aircraft.span_m;
  for (std::size_t i = 0; i < results_.size(); ++i) {
    Follower& f = followers_[i];
    FollowerResult& r = results_[i];
    r.final_offset_b = f.last_rel_m / b;
    r.drag_reduction_pct = f.last_second_n ? -100.0 * (f.last_second_dcd / f.last_second_n) /
                                                 scenario_.followers[i].aircraft.own_induced_drag()
                                           : 0.0;
    if (have_optima_)
      r.metrics =
          convergence_metrics(f.track, Eigen::Vector2d(r.optimum.y_m, r.optimum.z_m), b, scenario_.converge_radius_b);
    if (keep_tracks_) r.track = std::move(f.track);
  }
  return {std::move(results_), ticks};
}

}  // namespace upwash::sim
