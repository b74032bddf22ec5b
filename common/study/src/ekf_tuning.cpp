#include "upwash/study/ekf_tuning.hpp"

#include "parallel_for.hpp"
#include "upwash/sim/run_tally.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace upwash::study {

TuningSpace TuningSpace::centred_on(const esc::NewtonRaphsonParams& nr) {
  TuningSpace space;
  const esc::NewtonRaphsonFilter::Config& filter = nr.filter;
  for (int i = 0; i < 4; ++i) space.q_centre_log10[i] = std::log10(filter.q_diag[i]);
  double sum_log = 0.0;
  for (double r : filter.r_diag) sum_log += std::log10(r);
  space.r_centre_log10 =
      filter.r_diag.empty() ? space.r_centre_log10 : sum_log / static_cast<double>(filter.r_diag.size());
  space.r_entries = filter.differences;
  return space;
}

optim::Bounds TuningSpace::bounds() const {
  optim::Bounds b;
  for (int i = 0; i < 4; ++i) {
    b.lower.push_back(q_centre_log10[i] - q_half_width_decades);
    b.upper.push_back(q_centre_log10[i] + q_half_width_decades);
  }
  for (int n = 0; n < r_entries; ++n) {
    b.lower.push_back(r_centre_log10 - r_half_width_decades);
    b.upper.push_back(r_centre_log10 + r_half_width_decades);
  }
  return b;
}

NoiseCovariances TuningSpace::decode(const optim::Point& x) const {
  if (x.size() != dimensions())
    throw std::invalid_argument("tuning point has " + std::to_string(x.size()) + " coordinates, expected " +
                                std::to_string(dimensions()));
  NoiseCovariances c;
  for (int i = 0; i < 4; ++i) c.q_diag[i] = std::pow(10.0, x[static_cast<std::size_t>(i)]);
  for (std::size_t n = 4; n < x.size(); ++n) c.r_diag.push_back(std::pow(10.0, x[n]));
  return c;
}

optim::Point TuningSpace::encode(const NoiseCovariances& c) const {
  if (c.r_diag.size() != 1 && c.r_diag.size() != static_cast<std::size_t>(r_entries))
    throw std::invalid_argument("R has " + std::to_string(c.r_diag.size()) + " entries, expected 1 or " +
                                std::to_string(r_entries));
  const auto log_of = [](double v) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument("Q and R entries must be finite and > 0");
    return std::log10(v);
  };
  optim::Point x;
  for (int i = 0; i < 4; ++i) x.push_back(log_of(c.q_diag[i]));
  for (int n = 0; n < r_entries; ++n)
    x.push_back(log_of(c.r_diag[c.r_diag.size() == 1 ? 0 : static_cast<std::size_t>(n)]));
  return x;
}

std::vector<std::string> TuningSpace::dimension_names() const {
  std::vector<std::string> names{"q_g1", "q_g2", "q_h11", "q_h22"};
  for (int n = 1; n <= r_entries; ++n) names.push_back("r_" + std::to_string(n));
  return names;
}

TuningProblem::TuningProblem(const config::Scenario& base, CostSource source, TuningFitnessSettings settings)
    : TuningProblem(base, source,
                    base.followers.empty()
                        ? TuningSpace{}
                        : TuningSpace::centred_on(base.followers.front().controller.params<esc::NewtonRaphsonParams>()),
                    std::move(settings)) {}

TuningProblem::TuningProblem(const config::Scenario& base, CostSource source, TuningSpace space,
                             TuningFitnessSettings settings)
    : space_(std::move(space)), settings_(std::move(settings)), scenario_(base) {
  if (base.followers.empty()) throw std::invalid_argument("tune: the scenario has no follower");
  if (settings_.starts_b.empty()) throw std::invalid_argument("tune: no start");
  const double b = base.span_m();
  config::FollowerSpec tuned = base.followers.front();
  tuned.controller.choose<esc::NewtonRaphsonParams>();
  const esc::NewtonRaphsonFilter::Config& filter = tuned.controller.params<esc::NewtonRaphsonParams>().filter;
  if (space_.r_entries != filter.differences)
    throw std::invalid_argument("tune: the box has " + std::to_string(space_.r_entries) +
                                " R entries but nr.differences is " + std::to_string(filter.differences));
  const double side = tuned.start_m.y() >= 0.0 ? 1.0 : -1.0;
  scenario_.followers.clear();
  for (std::size_t i = 0; i < settings_.starts_b.size(); ++i) {
    const Eigen::Vector2d& s = settings_.starts_b[i];
    config::FollowerSpec f = tuned;
    f.id = tuned.id + "_start" + std::to_string(i + 1);
    f.start_m = Eigen::Vector3d(tuned.start_m.x(), side * s.x() * b, s.y() * b);
    if (!esc::SafetyEnvelope(f.envelope, base.dt_s).contains(Eigen::Vector2d(f.start_m.y(), f.start_m.z())))
      throw std::invalid_argument("tune: start (" + std::to_string(s.x()) + " b, " + std::to_string(s.y()) +
                                  " b) lies outside the follower's envelope");
    scenario_.followers.push_back(std::move(f));
  }
  context_ = std::make_shared<const StudyContext>(scenario_, source, settings_.table_step_b);
  const double p0 = filter.p0;
  penalty_ = settings_.non_convergence_penalty >= 0.0 ? settings_.non_convergence_penalty
                                                      : sim::kEq30Weights.sum() * p0 * scenario_.duration_s;
}

config::Scenario TuningProblem::scenario_with(const NoiseCovariances& covariances) const {
  config::Scenario sc = scenario_;
  apply_to_newton_raphson_followers(sc, covariances);
  return sc;
}

TuningEvaluation TuningProblem::evaluate(const NoiseCovariances& covariances) const {
  const sim::RunResult run = sim::run_scenario(scenario_with(covariances), context_->run_options());
  TuningEvaluation e;
  const double b = scenario_.span_m();
  for (std::size_t i = 0; i < run.followers.size(); ++i) {
    const sim::FollowerResult& f = run.followers[i];
    StartOutcome s;
    s.start_b = Eigen::Vector2d(std::abs(scenario_.followers[i].start_m.y()), scenario_.followers[i].start_m.z()) / b;
    s.j = f.fitness_j;
    s.converged = f.metrics.converged;
    s.t_converge_s = f.metrics.t_converge_s;
    s.final_error_b = f.metrics.final_error_b;
    e.j_sum += s.j;
    e.fitness += s.j + (s.converged ? 0.0 : penalty_);
    e.penalised_starts += s.converged ? 0 : 1;
    e.starts.push_back(s);
  }
  return e;
}

double TuningProblem::fitness(const optim::Point& x) const { return evaluate(space_.decode(x)).fitness; }

optim::Problem TuningProblem::problem() const {
  return {space_.bounds(), [this](const optim::Point& x) { return fitness(x); }};
}

const TuningRepeat& TuningStudy::best() const {
  if (repeats.empty()) throw std::logic_error("TuningStudy::best: no repeat");
  std::size_t best = 0;
  for (std::size_t i = 1; i < repeats.size(); ++i)
    if (optim::better_fitness(repeats[i].result.best_f, repeats[best].result.best_f)) best = i;
  return repeats[best];
}

std::vector<double> TuningStudy::final_fitness() const {
  std::vector<double> out;
  for (const TuningRepeat& r : repeats) out.push_back(r.result.best_f);
  return out;
}

long TuningStudy::evaluations() const {
  long n = 0;
  for (const TuningRepeat& r : repeats) n += r.result.evaluations;
  return n;
}

TuningStudy run_tuning(const TuningProblem& problem, const TuningRunSettings& settings) {
  if (settings.repeats < 1) throw std::invalid_argument("tune: repeats must be >= 1");
  const auto optimiser = optim::make_optimiser(settings.algorithm);
  TuningStudy study;
  study.algorithm = optimiser->name();
  const optim::Problem p = problem.problem();
  const int steps_per_repeat = settings.iterations + 1;  // progress reports iterations 0..I
  const auto study_start = std::chrono::steady_clock::now();
  for (int r = 0; r < settings.repeats; ++r) {
    optim::RunSettings s;
    s.population = settings.population;
    s.iterations = settings.iterations;
    s.seed = settings.seed + static_cast<std::uint64_t>(r);
    s.threads = settings.threads;
    s.record_population = settings.record_population;
    if (settings.progress)
      s.progress = [&, r](int done, int) {
        settings.progress(r * steps_per_repeat + done + 1, settings.repeats * steps_per_repeat);
      };
    const auto start = std::chrono::steady_clock::now();
    TuningRepeat repeat;
    repeat.seed = s.seed;
    repeat.result = optimiser->minimise(p, s);
    repeat.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    study.repeats.push_back(std::move(repeat));
  }
  study.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - study_start).count();
  return study;
}

std::vector<int> bound_contacts(const optim::Bounds& bounds, const optim::Point& x, double tolerance) {
  std::vector<int> contact(x.size(), 0);
  for (std::size_t d = 0; d < x.size() && d < bounds.dimensions(); ++d) {
    const double margin = tolerance * (bounds.upper[d] - bounds.lower[d]);
    if (x[d] <= bounds.lower[d] + margin)
      contact[d] = -1;
    else if (x[d] >= bounds.upper[d] - margin)
      contact[d] = +1;
  }
  return contact;
}

Sensitivity sensitivity(const TuningProblem& problem, const optim::Point& x, double step, int threads) {
  const optim::Bounds bounds = problem.space().bounds();
  const std::size_t dims = x.size();
  std::vector<optim::Point> points{x};
  for (std::size_t d = 0; d < dims; ++d)
    for (double sign : {-1.0, 1.0}) {
      optim::Point moved = x;
      moved[d] = std::clamp(x[d] + sign * step, bounds.lower[d], bounds.upper[d]);
      points.push_back(std::move(moved));
    }
  std::vector<double> f(points.size());
  detail::parallel_for(points.size(), threads, [&](std::size_t i) { f[i] = problem.fitness(points[i]); });
  Sensitivity s;
  s.centre = f[0];
  for (std::size_t d = 0; d < dims; ++d) {
    s.minus.push_back(f[1 + 2 * d]);
    s.plus.push_back(f[2 + 2 * d]);
  }
  return s;
}

}  // namespace upwash::study
