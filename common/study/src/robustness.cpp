#include "upwash/flight/splitmix64.hpp"
#include "upwash/study/robustness.hpp"

#include "parallel_for.hpp"

#include "upwash/sim/formation_sim.hpp"
#include "upwash/study/study_context.hpp"
#include "upwash/study/study_statistics.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace upwash::study {
namespace {

using flight::splitmix64;

/// Follows each follower's centre, true position and true drag tick by tick, for the run's figures.
class RobustnessMonitor final : public sim::RunObserver {
 public:
  RobustnessMonitor(const config::Scenario& sc, const std::vector<sim::Optimum>& optima, const RobustnessSettings& s,
                    bool keep_path)
      : sc_(sc), s_(s), keep_path_(keep_path), b_(sc.span_m()), followers_(sc.followers.size()) {
    for (std::size_t i = 0; i < followers_.size(); ++i) {
      followers_[i].optimum_m = Eigen::Vector2d(optima[i].y_m, optima[i].z_m);
      followers_[i].id = sc.followers[i].id;
    }
  }
  void on_sample(const sim::SampleRecord& r) override {
    Track& f = find(r.id);
    if (envelope_excess_m(sc_.followers[&f - followers_.data()].envelope, r.relative_m) > 1e-9) f.violated = true;
    if (r.t_s >= s_.duration_s - s_.saving_window_s) {
      f.last_dcd += r.delta_cd_true;
      ++f.last_n;
    }
  }
  void on_esc_state(const sim::EscStateRecord& r) override {
    Track& f = find(r.id);
    const double t = static_cast<double>(r.tick) * sc_.dt_s;
    const Eigen::Vector2d& c = r.estimate.centre_m;
    f.error_m = (c - f.optimum_m).norm();
    if (!(f.error_m <= s_.radius_b * b_)) f.last_outside_t = t;
    f.last_t = t;
    if (keep_path_ && s_.path_every_ticks > 0 && r.tick % static_cast<std::uint64_t>(s_.path_every_ticks) == 0)
      f.path.emplace_back(t, c.x() / b_, c.y() / b_);
  }

  struct Track {
    std::string id;
    Eigen::Vector2d optimum_m = Eigen::Vector2d::Zero();
    bool violated = false;
    double last_dcd = 0.0;
    long last_n = 0;
    double error_m = 0.0;
    double last_outside_t = -1.0, last_t = 0.0;  // -1: never outside
    std::vector<Eigen::Vector3d> path;
  };
  std::vector<Track>& tracks() { return followers_; }

 private:
  Track& find(const std::string& id) {
    for (Track& f : followers_)
      if (f.id == id) return f;
    throw std::logic_error("robustness: unknown follower " + id);
  }
  const config::Scenario& sc_;
  const RobustnessSettings& s_;
  bool keep_path_;
  double b_;
  std::vector<Track> followers_;
};

}  // namespace

std::vector<RobustnessCondition> default_conditions() {
  using config::AutopilotKind;
  using config::PathKind;
  return {
      {"ideal", 0.0, AutopilotKind::Ideal, 2.0, PathKind::Straight, 120.0},
      {"noise-0.1%", 0.001, AutopilotKind::SecondOrder, 2.0, PathKind::Meander, 60.0},
      {"noise-1%", 0.01, AutopilotKind::SecondOrder, 2.0, PathKind::Meander, 120.0},
      {"noise-10%", 0.1, AutopilotKind::SecondOrder, 2.0, PathKind::Meander, 120.0},
      {"ap1-noise-1%", 0.01, AutopilotKind::SecondOrder, 1.0, PathKind::Meander, 120.0},
      {"turn-noise-1%", 0.01, AutopilotKind::SecondOrder, 2.0, PathKind::Turn, 120.0},
  };
}

config::Scenario condition_scenario(const config::Scenario& base, const RobustnessCondition& c,
                                    const std::string& controller, double duration_s) {
  config::Scenario sc = base;
  sc.duration_s = duration_s;
  const double b = sc.span_m();
  for (config::LeaderSpec& l : sc.leaders) {
    l.path = c.path;
    l.meander_amplitude_m = 0.2 * b;  // DESIGN's meander: 0.2 b, 40 s (meander-second-order.yaml)
    l.meander_period_s = 40.0;
    l.turn_rate_dps = 3.0;  // the turn studied: 3 deg/s for 30 s, from 30 s (the follower is still seeking)
    l.turn_start_s = 30.0;
    l.turn_duration_s = 30.0;
  }
  for (config::FollowerSpec& f : sc.followers) {
    f.controller.choose(controller);
    f.noise_std = 0.0;
    f.noise_fraction = c.noise_fraction;
    f.autopilot = c.autopilot;
    f.second_order.natural_freq_rps = c.autopilot_rps;
  }
  return sc;
}

RobustnessResult run_robustness(const config::Scenario& base, const RobustnessSettings& settings) {
  if (settings.runs < 1) throw std::invalid_argument("robustness: runs must be >= 1");
  if (!behind_one_leader(base)) throw std::invalid_argument("robustness: every follower must fly behind the one leader");
  RobustnessResult result;
  result.conditions = settings.conditions.empty() ? default_conditions() : settings.conditions;
  result.controllers = settings.controllers;
  if (result.controllers.empty())
    for (const esc::ControllerType& t : esc::controller_types()) result.controllers.push_back(t.word);
  for (const std::string& c : result.controllers) (void)esc::controller_type(c);  // throws for an unknown word

  const auto start = std::chrono::steady_clock::now();
  // One context for every cell: the optima and the cost table depend only on the followers' x,
  // side, aircraft and envelope, which no condition changes. The table is exact for the meander and
  // the turn too: the wake model's wake is rigid in the leader's body frame (the turn's wake swings
  // with the heading), so Delta C_D depends on the body-frame offset alone.
  const StudyContext context(base, settings.source);
  sim::RunOptions options = context.run_options();
  options.tally.known_optima.clear();  // the monitor measures convergence; no tracks kept by the tally
  options.tally.find_optima = false;
  result.optimum_b = Eigen::Vector2d(context.optima()[0].y_m, context.optima()[0].z_m) / base.span_m();

  const std::size_t n_cond = result.conditions.size(), n_runs = static_cast<std::size_t>(settings.runs);
  const std::size_t cells = result.controllers.size() * n_cond;
  result.cells.resize(cells);
  for (std::size_t k = 0; k < cells; ++k) {
    result.cells[k].controller = result.controllers[k / n_cond];
    result.cells[k].condition = result.conditions[k % n_cond].name;
    result.cells[k].runs.resize(n_runs * base.followers.size());
  }
  const double b = base.span_m();
  detail::parallel_for(
      cells * n_runs, settings.threads,
      [&](std::size_t job) {
        const std::size_t cell = job / n_runs, run = job % n_runs;
        const RobustnessCondition& cond = result.conditions[cell % n_cond];
        config::Scenario sc = condition_scenario(base, cond, result.cells[cell].controller, settings.duration_s);
        const int index = static_cast<int>(run);
        const std::vector<Eigen::Vector3d> starts = monte_carlo_starts(base, settings.region, settings.seed, index);
        for (std::size_t k = 0; k < sc.followers.size(); ++k) sc.followers[k].start_m = starts[k];
        sc.seed = splitmix64(settings.seed ^ splitmix64(static_cast<std::uint64_t>(index)));
        RobustnessMonitor monitor(sc, context.optima(), settings, run == 0);
        sim::RunOptions run_options = options;
        run_options.observer = &monitor;
        (void)sim::run_scenario(sc, run_options);
        for (std::size_t k = 0; k < sc.followers.size(); ++k) {
          RobustnessMonitor::Track& t = monitor.tracks()[k];
          RobustnessRun& out = result.cells[cell].runs[run * sc.followers.size() + k];
          out.index = index;
          out.start_b = Eigen::Vector2d(starts[k].y(), starts[k].z()) / b;
          out.final_error_b = t.error_m / b;
          out.converged = out.final_error_b <= settings.radius_b;
          out.t_converge_s = !out.converged ? -1.0 : t.last_outside_t < 0.0 ? 0.0 : t.last_outside_t + sc.dt_s;
          const double opt_dcd = context.delta_cd(k, Eigen::Vector3d(sc.followers[k].start_m.x(),
                                                                     context.optima()[k].y_m, context.optima()[k].z_m));
          out.saving_kept = t.last_n > 0 ? (t.last_dcd / static_cast<double>(t.last_n)) / opt_dcd : 0.0;
          out.violated_envelope = t.violated;
          out.success = out.converged && out.t_converge_s <= cond.deadline_s &&
                        out.saving_kept >= settings.min_saving_kept && !out.violated_envelope;
          out.centre_path = std::move(t.path);
        }
      },
      [&](std::size_t done) {
        if (settings.progress) settings.progress(static_cast<int>(done), static_cast<int>(cells * n_runs));
      });

  for (RobustnessCell& c : result.cells) {
    std::vector<double> t, err, kept;
    for (const RobustnessRun& r : c.runs) {
      c.successes += r.success ? 1 : 0;
      c.violations += r.violated_envelope ? 1 : 0;
      if (r.converged) {
        ++c.converged;
        t.push_back(r.t_converge_s);
      }
      err.push_back(r.final_error_b);
      kept.push_back(r.saving_kept);
    }
    c.t_converge_s = Percentiles::of(t);
    c.final_error_b = Percentiles::of(err);
    c.saving_kept_p50 = quantile(kept, 0.5);
    c.saving_kept_p10 = quantile(kept, 0.1);
  }
  result.follower_ticks = static_cast<std::uint64_t>(cells * n_runs * base.followers.size()) *
                          condition_scenario(base, result.conditions[0], result.controllers[0], settings.duration_s).ticks();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace upwash::study
