// Bookkeeping shared by every optimiser: validates the input, evaluates generations
// through the thread pool, tracks the best point, records the flock and reports progress.
#pragma once

#include "batch_evaluator.hpp"
#include "upwash/optim/optimiser.hpp"

#include <optional>
#include <string>
#include <vector>

namespace upwash::optim::detail {

class SearchRun {
 public:
  /// Validates problem and settings (throws std::invalid_argument) and starts the pool.
  SearchRun(std::string algorithm, const Problem& problem, const RunSettings& settings, int min_population = 1);

  /// Evaluates `points` (clamped into the box first) as iteration `iteration`,
  /// updates the best, appends history and record, calls progress. Returns the fitness.
  std::vector<double> evaluate_generation(int iteration, const std::string& phase, std::vector<Point>& points);

  /// As above, but where known[i] has a value the point is not evaluated again
  /// (its fitness is reused and not counted as an evaluation).
  std::vector<double> evaluate_generation(int iteration, const std::string& phase, std::vector<Point>& points,
                                          const std::vector<std::optional<double>>& known);

  [[nodiscard]] const Point& best_x() const { return result_.best_x; }
  [[nodiscard]] double best_f() const { return result_.best_f; }
  [[nodiscard]] const Bounds& bounds() const { return problem_.bounds; }
  [[nodiscard]] const RunSettings& settings() const { return settings_; }
  [[nodiscard]] std::size_t dimensions() const { return problem_.bounds.dimensions(); }
  [[nodiscard]] long evaluations() const { return result_.evaluations; }

  /// Hands out the result; the run is finished afterwards.
  Result finish();

 private:
  const Problem& problem_;
  RunSettings settings_;
  BatchEvaluator evaluator_;
  Result result_;
  bool have_best_ = false;
};

/// n points uniform in the box, point i from stream (seed, iteration, i, Initial).
/// Every optimiser starts from uniform_population(box, seed, 0, N), and random
/// search's first batch is the same, so comparisons at one seed share their start.
std::vector<Point> uniform_population(const Bounds& box, std::uint64_t seed, std::uint64_t iteration, int n);

/// Indices 0..n-1 ordered best first by better_fitness; ties keep index order.
std::vector<std::size_t> rank_by_fitness(const std::vector<double>& fitness);

}  // namespace upwash::optim::detail
