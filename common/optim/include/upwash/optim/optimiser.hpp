// One interface for the population-based optimisers of the paper (section 4, Table 1):
// GA, PSO, PIO and IPIO, plus a uniform random search used as the baseline.
//
// Everything here is generic: a box in R^D and a fitness to MINIMISE. Mapping the
// paper's (Q, R) search space onto a box (log scale, units) is the caller's job.
//
// Conventions shared by every implementation:
//  - Iteration 0 evaluates the random initial population; iterations 1..N each
//    evaluate one generation. Every evaluation is counted in Result::evaluations.
//  - Positions never leave the box: every update is CLAMPED to [lower, upper]
//    per dimension (not reflected). Clamping keeps an optimum that lies on a bound
//    reachable and never turns a long overshoot into a jump to an arbitrary point.
//  - A fitness that is NaN or +-inf is treated as the worst possible value: it is
//    never selected as best, is eliminated first by the landmark operator and
//    carries no weight in any centre. It is recorded as returned.
//  - Ties are broken by the lower index (earlier iteration, earlier individual).
//  - Reproducible: all randomness is drawn from counter-based streams seeded by
//    (seed, iteration, individual), and the optimiser's own updates run on the
//    calling thread; only fitness evaluations run on the thread pool. The result
//    is bitwise identical for any `threads`, provided the fitness is a
//    deterministic function of x.
//
// Usage:
//   using namespace upwash::optim;
//   Problem problem{Bounds{{0.0, -4.0}, {1.0, 0.0}},                 // a box in R^2
//                   [](const Point& x) { return run_closed_loop(x); }};  // thread-safe cost
//   RunSettings settings;           // Table 1: population 32, 15 iterations
//   settings.seed = 7;
//   settings.threads = 0;           // all cores
//   settings.progress = [](int done, int total) { draw_bar(done, total); };
//   Result r = make_optimiser(Algorithm::IPIO)->minimise(problem, settings);
//   // r.best_x, r.best_f, r.best_f_history (16 values), r.generations (the flock), r.evaluations
//   Result baseline = RandomSearch({r.evaluations}).minimise(problem, settings);  // equal cost
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace upwash::optim {

using Point = std::vector<double>;

/// The fitness to minimise. Called concurrently from up to `threads` workers:
/// it must be thread-safe (no unsynchronised shared mutable state).
using FitnessFunction = std::function<double(const Point&)>;

/// Called on the calling thread after each iteration: (iterations done, iterations total).
/// It is first called with done = 0 once the initial population is evaluated.
using ProgressCallback = std::function<void(int iterations_done, int iterations_total)>;

/// Axis-aligned search box; lower[d] <= upper[d], both finite.
struct Bounds {
  Point lower;
  Point upper;

  /// Number of dimensions D.
  [[nodiscard]] std::size_t dimensions() const { return lower.size(); }
  /// True when x has D components, each within [lower, upper].
  [[nodiscard]] bool contains(const Point& x) const;
  /// x with each component clamped into [lower, upper].
  [[nodiscard]] Point clamped(Point x) const;
  /// Throws std::invalid_argument unless the box is non-empty, finite and ordered.
  void validate() const;
};

/// What to minimise and where.
struct Problem {
  Bounds bounds;
  FitnessFunction fitness;
};

/// Settings common to all optimisers; the defaults are the paper's Table 1 / section 5.2.
struct RunSettings {
  int population = 32;            ///< individuals per generation (pigeons, particles, chromosomes)
  int iterations = 15;            ///< generations after the initial population
  std::uint64_t seed = 1;         ///< the only source of randomness
  int threads = 1;                ///< fitness-evaluation workers (incl. the caller); 0 = all hardware
                                  ///< threads; never more than the population
  bool record_population = true;  ///< keep every generation's positions and fitness (fig 7)
  ProgressCallback progress;      ///< optional
};

/// One evaluated generation.
struct GenerationRecord {
  int iteration = 0;             ///< 0 = initial population
  std::string phase;             ///< "initial", "generation", "map_compass", "landmark", "batch"
  std::vector<Point> positions;  ///< the points evaluated (or carried, see `evaluated`) this iteration
  std::vector<double> fitness;   ///< their fitness, as returned by the callback
  std::vector<bool> evaluated;   ///< false where the value was reused (GA elite / unchanged copy)
};

/// Outcome of one run.
struct Result {
  std::string algorithm;                                    ///< "ga", "pso", "pio", "ipio", "random"
  Point best_x;                                             ///< best point ever evaluated
  double best_f = std::numeric_limits<double>::infinity();  ///< its fitness; +inf if none was finite
  std::vector<double> best_f_history;         ///< best-so-far after each iteration, [0] = initial population
  std::vector<GenerationRecord> generations;  ///< one per iteration if RunSettings::record_population
  long evaluations = 0;                       ///< fitness calls actually made
};

/// A population-based minimiser over a box.
class Optimiser {
 public:
  virtual ~Optimiser() = default;
  /// Short lower-case name: "ga", "pso", "pio", "ipio" or "random".
  [[nodiscard]] virtual std::string name() const = 0;
  /// Minimises problem.fitness over problem.bounds. Throws std::invalid_argument on bad
  /// input; an exception thrown by the fitness is rethrown (the lowest-index one of a batch).
  [[nodiscard]] virtual Result minimise(const Problem& problem, const RunSettings& settings) const = 0;
};

enum class Algorithm { GA, PSO, PIO, IPIO, Random };

/// The optimiser for `algorithm` with the paper's Table 1 parameters.
[[nodiscard]] std::unique_ptr<Optimiser> make_optimiser(Algorithm algorithm);
/// "ga", "pso", "pio", "ipio", "random".
[[nodiscard]] std::string_view to_string(Algorithm algorithm);
/// Inverse of to_string (case-insensitive); throws std::invalid_argument for an unknown name.
[[nodiscard]] Algorithm parse_algorithm(std::string_view name);

/// True when a should rank before b in a minimisation: finite beats non-finite.
[[nodiscard]] bool better_fitness(double a, double b);

}  // namespace upwash::optim
