#include "upwash/flight/splitmix64.hpp"
#include "upwash/study/montecarlo.hpp"

#include "parallel_for.hpp"

#include "upwash/sim/factory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace upwash::study {
namespace {

using flight::splitmix64;

/// Uniform doubles in [0, 1) from a counter-based stream (same numbers on every platform, unlike
/// std::uniform_real_distribution).
class UniformStream {
 public:
  explicit UniformStream(std::uint64_t key) : state_(key) {}
  double next() {
    state_ = splitmix64(state_);
    return static_cast<double>(state_ >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

/// Watches every tick's true position of each follower against its envelope, and keeps the paths.
class EnvelopeMonitor final : public sim::RunObserver {
 public:
  EnvelopeMonitor(const config::Scenario& sc, int path_every_ticks, double tolerance_m)
      : scenario_(sc),
        every_(path_every_ticks),
        tolerance_m_(tolerance_m),
        span_m_(sc.span_m()),
        followers_(sc.followers.size()) {
    for (std::size_t i = 0; i < sc.followers.size(); ++i) followers_[i].id = sc.followers[i].id;
  }
  void on_sample(const sim::SampleRecord& r) override {
    std::size_t i = 0;
    while (i < followers_.size() && followers_[i].id != r.id) ++i;
    if (i == followers_.size()) return;
    MonteCarloFollower& f = followers_[i];
    const double excess = envelope_excess_m(scenario_.followers[i].envelope, r.relative_m);
    if (excess > tolerance_m_) {
      ++f.envelope_violation_ticks;
      f.worst_violation_m = std::max(f.worst_violation_m, excess);
    }
    if (every_ > 0 && r.tick % static_cast<std::uint64_t>(every_) == 0)
      f.path_b.emplace_back(r.relative_m.y() / span_m_, r.relative_m.z() / span_m_);
  }
  std::vector<MonteCarloFollower>& followers() { return followers_; }

 private:
  const config::Scenario& scenario_;
  int every_;
  double tolerance_m_, span_m_;
  std::vector<MonteCarloFollower> followers_;
};

}  // namespace

bool behind_one_leader(const config::Scenario& sc) {
  if (sc.leaders.size() != 1) return false;
  for (std::size_t i = 0; i < sc.followers.size(); ++i)
    if (sc.followed_member(i) != 0) return false;
  return true;
}

bool MonteCarloRun::converged() const {
  for (const MonteCarloFollower& f : followers)
    if (!f.converged) return false;
  return !followers.empty();
}

bool MonteCarloRun::violated_envelope() const {
  for (const MonteCarloFollower& f : followers)
    if (f.envelope_violation_ticks > 0) return true;
  return false;
}

Percentiles Percentiles::of(const std::vector<double>& values) {
  return {quantile(values, 0.5), quantile(values, 0.9), quantile(values, 1.0)};
}

RunRange slice_runs(int runs, int part, int parts) {
  if (!(parts >= 1 && part >= 1 && part <= parts))
    throw std::invalid_argument("montecarlo: part " + std::to_string(part) + "/" + std::to_string(parts) +
                                ": need 1 <= I <= N");
  if (parts > runs)
    throw std::invalid_argument("montecarlo: " + std::to_string(parts) + " parts of " + std::to_string(runs) +
                                " runs: at most one part per run");
  const auto bound = [&](int k) { return static_cast<int>(static_cast<std::int64_t>(k) * runs / parts); };
  return {bound(part - 1), bound(part)};
}

std::vector<Eigen::Vector3d> monte_carlo_starts(const config::Scenario& sc, const StartRegion& region,
                                                std::uint64_t seed, int index) {
  const double b = sc.span_m();
  UniformStream u(splitmix64(seed) ^ splitmix64(0x5eed0000ULL + static_cast<std::uint64_t>(index)));
  std::vector<Eigen::Vector3d> starts;
  for (const config::FollowerSpec& f : sc.followers) {
    if (region.around_start_b > 0.0) {
      const double a = region.around_start_b * b;
      const double y = f.start_m.y() + a * (2.0 * u.next() - 1.0);
      const double z = f.start_m.z() + a * (2.0 * u.next() - 1.0);
      starts.emplace_back(f.start_m.x(), y, z);
      continue;
    }
    const double side = f.start_m.y() >= 0.0 ? 1.0 : -1.0;
    const double y_abs = region.y_abs_min_b + (region.y_abs_max_b - region.y_abs_min_b) * u.next();
    const double z = region.z_min_b + (region.z_max_b - region.z_min_b) * u.next();
    starts.emplace_back(f.start_m.x(), side * y_abs * b, z * b);
  }
  return starts;
}

double envelope_excess_m(const esc::EnvelopeLimits& e, const Eigen::Vector3d& p) {
  if (!p.allFinite()) return std::numeric_limits<double>::infinity();
  const double box = std::max({e.y_min_m - p.y(), p.y() - e.y_max_m, e.z_min_m - p.z(), p.z() - e.z_max_m, 0.0});
  const double separation = e.min_separation_m - p.norm();  // the leader's reference point is the origin
  return std::max(box, separation);
}

MonteCarloSummary summarise(const std::vector<MonteCarloRun>& runs) {
  MonteCarloSummary s;
  std::vector<double> t, err;
  for (const MonteCarloRun& r : runs) {
    ++s.runs;
    s.converged += r.converged() ? 1 : 0;
    s.envelope_violations += r.violated_envelope() ? 1 : 0;
    for (const MonteCarloFollower& f : r.followers) {
      ++s.follower_runs;
      if (f.converged) {
        ++s.followers_converged;
        t.push_back(f.t_converge_s);
      }
      err.push_back(f.final_error_b);
    }
  }
  s.t_converge_s = Percentiles::of(t);
  s.final_error_b = Percentiles::of(err);
  return s;
}

MonteCarloResult run_monte_carlo(const config::Scenario& scenario, const MonteCarloSettings& settings) {
  if (settings.runs < 1) throw std::invalid_argument("montecarlo: runs must be >= 1");
  const StartRegion& g = settings.region;
  if (!(g.y_abs_max_b >= g.y_abs_min_b && g.y_abs_min_b >= 0.0 && g.z_max_b >= g.z_min_b))
    throw std::invalid_argument("montecarlo: empty or negative start region");
  const RunRange slice = slice_runs(settings.runs, settings.part, settings.parts);
  const bool simple = behind_one_leader(scenario);
  if (!simple && settings.source == CostSource::Table)
    throw std::invalid_argument("montecarlo: " + scenario.name +
                                " has chained followers or several leaders, and a cost table holds the first "
                                "leader's wake only: use the wake model");
  // Around the nominal slots every run's starts must be a legal scenario (the load-time checks),
  // before any run flies; the paper's box is checked against the envelopes by its caller.
  for (int index = slice.first; g.around_start_b > 0.0 && index < slice.end; ++index) {
    config::Scenario sc = scenario;
    const std::vector<Eigen::Vector3d> starts = monte_carlo_starts(scenario, g, settings.seed, index);
    for (std::size_t k = 0; k < sc.followers.size(); ++k) sc.followers[k].start_m = starts[k];
    try {
      (void)config::parse_scenario(config::to_yaml(sc), scenario.name + " run " + std::to_string(index));
    } catch (const config::ScenarioError& e) {
      throw std::invalid_argument("montecarlo: a start the region drew is refused: " + std::string(e.what()));
    }
  }
  const auto start_time = std::chrono::steady_clock::now();
  // The context only depends on the followers' x, side, aircraft and envelope, which the random
  // starts keep: build it once for every run.
  const StudyContext context(scenario, settings.source, settings.table_step_b);
  sim::RunOptions options = context.run_options();
  if (!simple) {  // each follower's optimum given where the others end, searched at each run's end
    options.tally.known_optima.clear();
    options.tally.find_optima = true;
  }

  MonteCarloResult result;
  result.optima = context.optima();
  if (!simple) {  // reported: each follower's optimum in the nominal formation
    const aero::WakeModel model(scenario.wake);
    std::vector<aero::AircraftPose> poses;
    for (const flight::AircraftState& s : sim::initial_states(scenario)) poses.push_back(s.pose);
    for (std::size_t k = 0; k < scenario.followers.size(); ++k)
      result.optima[k] = sim::find_formation_optimum(model, scenario, k, poses);
  }
  result.runs.resize(static_cast<std::size_t>(slice.size()));
  const double b = scenario.span_m();
  detail::parallel_for(
      result.runs.size(), settings.threads,
      [&](std::size_t i) {
        config::Scenario sc = scenario;
        const int index = slice.first + static_cast<int>(i);
        const std::vector<Eigen::Vector3d> starts = monte_carlo_starts(scenario, g, settings.seed, index);
        for (std::size_t k = 0; k < sc.followers.size(); ++k) sc.followers[k].start_m = starts[k];
        sc.seed = splitmix64(settings.seed ^ splitmix64(static_cast<std::uint64_t>(index)));
        EnvelopeMonitor monitor(sc, settings.path_every_ticks, settings.envelope_tolerance_m);
        sim::RunOptions run_options = options;
        run_options.observer = &monitor;
        const sim::RunResult run = sim::run_scenario(sc, run_options);
        MonteCarloRun& out = result.runs[i];
        out.index = index;
        out.followers = std::move(monitor.followers());
        for (std::size_t k = 0; k < run.followers.size(); ++k) {
          MonteCarloFollower& f = out.followers[k];
          const sim::FollowerResult& r = run.followers[k];
          f.start_b = Eigen::Vector2d(starts[k].y(), starts[k].z()) / b;
          f.converged = r.metrics.converged;
          f.t_converge_s = r.metrics.t_converge_s;
          f.final_error_b = r.metrics.final_error_b;
          f.final_b = r.metrics.final_b;
          f.drag_reduction_pct = r.drag_reduction_pct;
        }
      },
      [&](std::size_t done) {
        if (settings.progress) settings.progress(static_cast<int>(done), slice.size());
      });
  result.summary = summarise(result.runs);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace upwash::study
