#include "upwash/sim/run_tally.hpp"

#include "upwash/aero/wake_model.hpp"
#include "upwash/sim/factory.hpp"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <utility>

namespace upwash::sim {
namespace {

/// Whether a tally has optima for its metrics: searched at the end, or one given per follower.
bool has_optima(const config::Scenario& scenario, const TallyOptions& options) {
  return options.find_optima || options.known_optima.size() == scenario.followers.size();
}

/// Whether a tally keeps every follower's track: to return it, or for the metrics.
bool keeps_tracks(const config::Scenario& scenario, const TallyOptions& options) {
  return options.keep_tracks || has_optima(scenario, options);
}

}  // namespace

void check_tracks_fit(const config::Scenario& scenario, const TallyOptions& options) {
  if (!keeps_tracks(scenario, options)) return;
  const double bytes = static_cast<double>(scenario.ticks()) * static_cast<double>(scenario.followers.size()) *
                       static_cast<double>(sizeof(TrackPoint));
  const double physical = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  if (!(physical > 0.0) || bytes <= 0.5 * physical) return;
  char text[320];
  std::snprintf(text, sizeof text,
                "duration_s: %g s is %.3g ticks of dt_s %g s; the run keeps every follower's track in memory, "
                "%zu B a tick each: %.3g GB, more than half of this machine's %.3g GB; shorten duration_s",
                scenario.duration_s, static_cast<double>(scenario.ticks()), scenario.dt_s, sizeof(TrackPoint),
                bytes / 1e9, physical / 1e9);
  throw std::length_error(text);
}

RunTally::RunTally(const config::Scenario& scenario, const TallyOptions& options)
    : scenario_(scenario),
      keep_tracks_(options.keep_tracks),
      have_optima_(has_optima(scenario, options)),
      need_tracks_(keeps_tracks(scenario, options)),
      find_optima_(options.find_optima && options.known_optima.size() != scenario.followers.size()),
      followers_(scenario.followers.size()),
      results_(scenario.followers.size()) {
  check_tracks_fit(scenario, options);
  const bool known = options.known_optima.size() == scenario.followers.size();
  for (std::size_t i = 0; i < results_.size(); ++i) {
    results_[i].id = scenario.followers[i].id;
    if (known) results_[i].optimum = options.known_optima[i];
    if (need_tracks_) followers_[i].track.reserve(scenario.ticks());
  }
}

void RunTally::add_poses(std::uint64_t tick, const std::vector<aero::AircraftPose>& poses) {
  for (std::size_t a = 0; a < poses.size(); ++a)
    for (std::size_t b = a + 1; b < poses.size(); ++b) {
      const double d = (poses[a].position_m - poses[b].position_m).norm();
      if (d < closest_.distance_m) closest_ = {d, tick, scenario_.member_id(a), scenario_.member_id(b)};
    }
  last_poses_ = poses;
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
  const double b = scenario_.span_m();
  if (find_optima_) {
    if (last_poses_.empty())
      for (const flight::AircraftState& s : initial_states(scenario_)) last_poses_.push_back(s.pose);
    const aero::WakeModel model(scenario_.wake);
    for (std::size_t i = 0; i < results_.size(); ++i)
      results_[i].optimum = find_formation_optimum(model, scenario_, i, last_poses_);
  }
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
  return {std::move(results_), ticks, closest_};
}

}  // namespace upwash::sim
