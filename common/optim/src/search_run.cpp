#include "search_run.hpp"

#include "random_stream.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <utility>

namespace upwash::optim::detail {

namespace {

const Problem& validated(const Problem& problem, const RunSettings& settings, int min_population) {
  problem.bounds.validate();
  if (!problem.fitness) throw std::invalid_argument("optim: the fitness callback is empty");
  if (settings.population < min_population)
    throw std::invalid_argument("optim: population must be at least " + std::to_string(min_population));
  if (settings.iterations < 0) throw std::invalid_argument("optim: iterations must be >= 0");
  return problem;
}

// More workers than individuals would only idle.
int worker_count(const RunSettings& settings) {
  int n = settings.threads;
  if (n <= 0) n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, std::min(n, settings.population));
}

}  // namespace

SearchRun::SearchRun(std::string algorithm, const Problem& problem, const RunSettings& settings, int min_population)
    : problem_(validated(problem, settings, min_population)),
      settings_(settings),
      evaluator_(problem.fitness, worker_count(settings)) {
  result_.algorithm = std::move(algorithm);
  result_.best_f_history.reserve(static_cast<std::size_t>(settings.iterations) + 1);
}

std::vector<double> SearchRun::evaluate_generation(int iteration, const std::string& phase,
                                                   std::vector<Point>& points) {
  return evaluate_generation(iteration, phase, points, std::vector<std::optional<double>>(points.size()));
}

std::vector<double> SearchRun::evaluate_generation(int iteration, const std::string& phase, std::vector<Point>& points,
                                                   const std::vector<std::optional<double>>& known) {
  for (auto& p : points) p = problem_.bounds.clamped(std::move(p));

  std::vector<Point> to_evaluate;
  std::vector<std::size_t> slot;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (known[i]) continue;
    to_evaluate.push_back(points[i]);
    slot.push_back(i);
  }
  const std::vector<double> values = evaluator_.evaluate(to_evaluate);
  result_.evaluations += static_cast<long>(values.size());

  std::vector<double> fitness(points.size());
  std::vector<bool> evaluated(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (known[i]) fitness[i] = *known[i];
  for (std::size_t k = 0; k < slot.size(); ++k) {
    fitness[slot[k]] = values[k];
    evaluated[slot[k]] = true;
  }

  // Fixed-order reduction: the first strictly better point wins.
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!have_best_ || better_fitness(fitness[i], result_.best_f)) {
      // Before anything finite was seen, keep the very first point so best_x is never empty.
      if (!have_best_ || std::isfinite(fitness[i])) {
        result_.best_x = points[i];
        result_.best_f = std::isfinite(fitness[i]) ? fitness[i] : std::numeric_limits<double>::infinity();
        have_best_ = true;
      }
    }
  }
  result_.best_f_history.push_back(result_.best_f);

  if (settings_.record_population) {
    GenerationRecord record;
    record.iteration = iteration;
    record.phase = phase;
    record.positions = points;
    record.fitness = fitness;
    record.evaluated = std::move(evaluated);
    result_.generations.push_back(std::move(record));
  }
  if (settings_.progress) settings_.progress(iteration, settings_.iterations);
  return fitness;
}

Result SearchRun::finish() { return std::move(result_); }

std::vector<Point> uniform_population(const Bounds& box, std::uint64_t seed, std::uint64_t iteration, int n) {
  std::vector<Point> points(static_cast<std::size_t>(n), Point(box.dimensions()));
  for (int i = 0; i < n; ++i) {
    RandomStream rng(seed, iteration, static_cast<std::uint64_t>(i), Stream::Initial);
    for (std::size_t d = 0; d < box.dimensions(); ++d)
      points[static_cast<std::size_t>(i)][d] = rng.uniform(box.lower[d], box.upper[d]);
  }
  return points;
}

std::vector<std::size_t> rank_by_fitness(const std::vector<double>& fitness) {
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return better_fitness(fitness[a], fitness[b]); });
  return order;
}

}  // namespace upwash::optim::detail
