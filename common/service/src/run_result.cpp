#include "upwash/service/run_result.hpp"

#include "upwash/aero/wake_model.hpp"
#include "upwash/sim/metrics.hpp"
#include "upwash/sim/optimum.hpp"

namespace upwash::service {

RunResultBuilder::RunResultBuilder(const config::Scenario& scenario)
    : scenario_(scenario), followers_(scenario.followers.size()) {
  for (Follower& f : followers_) f.track.reserve(scenario.ticks());
}

void RunResultBuilder::add(std::size_t follower, std::uint64_t tick, const Eigen::Vector3d& relative_m,
                           double delta_cd_true, const Eigen::Vector2d& command_m, const Eigen::Vector4d& covariance) {
  // Same expressions, same order as run_scenario, so the sums agree to the last bit.
  const double dt = scenario_.dt_s;
  const double t = static_cast<double>(tick) * dt;
  Follower& f = followers_[follower];
  f.last_rel_m = relative_m;
  f.fitness_j += sim::kEq30Weights.dot(covariance) * dt;
  f.track.push_back({t, Eigen::Vector2d(relative_m.y(), relative_m.z()), command_m, delta_cd_true});
  if (t > scenario_.duration_s - 1.0) {
    f.last_second_dcd += delta_cd_true;
    ++f.last_second_n;
  }
}

sim::RunResult RunResultBuilder::finish(std::uint64_t ticks) const {
  const aero::WakeModel model(scenario_.wake);
  const double b = scenario_.leader.aircraft.span_m;
  sim::RunResult result;
  result.ticks = ticks;
  for (std::size_t i = 0; i < followers_.size(); ++i) {
    const config::FollowerSpec& spec = scenario_.followers[i];
    const Follower& f = followers_[i];
    sim::FollowerResult r;
    r.id = spec.id;
    r.optimum = sim::find_optimum(model, scenario_.leader.aircraft, spec.aircraft, spec.start_m.x(),
                                  spec.start_m.y() >= 0 ? 1 : -1);
    r.final_offset_b = f.last_rel_m / b;
    r.drag_reduction_pct =
        f.last_second_n ? -100.0 * (f.last_second_dcd / f.last_second_n) / spec.aircraft.own_induced_drag() : 0.0;
    r.metrics = sim::convergence_metrics(f.track, Eigen::Vector2d(r.optimum.y_m, r.optimum.z_m), b,
                                         scenario_.converge_radius_b);
    r.fitness_j = f.fitness_j;
    result.followers.push_back(std::move(r));
  }
  return result;
}

}  // namespace upwash::service
