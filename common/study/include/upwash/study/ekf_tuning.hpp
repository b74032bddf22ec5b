// Tuning the Newton-Raphson ESC's EKF noise covariances Q and R with GA, PSO, PIO or IPIO (paper
// section 4 and 5.2): the search space, the fitness, and repeated tuning runs.
//
// Search space. The paper prints "Q in [1, 10] x [1e-4, 1e0] and R in [1, 10] x [1e-9, 1e-7]". We
// read each as a mantissa in [1, 10] times a power of ten in the given range, i.e. Q in [1e-4, 10]
// (5 decades) and R in [1e-9, 1e-6] (3 decades), every diagonal entry searched independently
// (Q: 4 entries, R: one per delayed difference, N = 10: 14 dimensions). The paper's numbers belong
// to its own scaling (it does not state its units); with positions in metres and the cost in
// Delta C_D they would make the filter ignore its measurements (a delayed difference is ~3e-7 and
// R = 1e-9 would say its noise is ~3e-5). So we keep the paper's WIDTHS but centre the box on the
// working defaults of esc::NewtonRaphsonParams (Q = diag(1e-9, 1e-9, 1e-13, 1e-13), R = 1e-17):
//   log10 Q_i in log10 Q_i,default +- 2.5,   log10 R_n in log10 R_default +- 1.5.
// The optimiser sees log10 exponents: the paper's ranges span decades, and a uniform search over
// [1e-4, 10] would practically never try a value below 1e-1.
//
// Fitness. J of eq. (30) with sim::kEq30Weights (run_tally.hpp), summed over the starts of section 5.2
// ((2.4b, 0.6b) and (2.6b, 0.7b)), both flown in one closed-loop run as two independent followers.
// J only measures the filter's own covariance P: it is smaller the smaller Q is (P grows by Q each
// tick) whatever the aircraft does, so a filter that stops learning and leaves the follower far
// from the optimum can score well. We add a penalty per start that does not converge (within the
// scenario's converge_radius_b at the end, having stayed there): by default the J a filter would
// accumulate if P never left P0, w . diag(P0) * duration, which is ~1e4 times the J of a converged
// run here. A converged run is never penalised, so among converging (Q, R) the ranking is the
// paper's J.
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/optim/optimiser.hpp"
#include "upwash/study/noise_covariances.hpp"
#include "upwash/study/study_context.hpp"
#include "upwash/study/study_statistics.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace upwash::study {

/// The box the optimisers search, in log10 of each diagonal entry of Q and R.
struct TuningSpace {
  Eigen::Vector4d q_centre_log10{-9.0, -9.0, -13.0, -13.0};  ///< box centre for Q [log10]
  double r_centre_log10 = -17.0;                             ///< box centre for every R_n [log10]
  double q_half_width_decades = 2.5;                         ///< paper: Q spans 5 decades
  double r_half_width_decades = 1.5;                         ///< paper: R spans 3 decades
  int r_entries = 10;                                        ///< one per delayed difference (N)

  /// The box centred on `nr`'s Q and R (the geometric mean of its R entries), one R per difference.
  static TuningSpace centred_on(const esc::NewtonRaphsonParams& nr);
  /// 4 + r_entries.
  [[nodiscard]] std::size_t dimensions() const { return 4 + static_cast<std::size_t>(r_entries); }
  /// The search box in log10 exponents: Q entries first (g1, g2, H11, H22), then R_1..R_N.
  [[nodiscard]] optim::Bounds bounds() const;
  /// The covariances at a point of the box (10^x per entry). Throws std::invalid_argument on a
  /// point of the wrong size.
  [[nodiscard]] NoiseCovariances decode(const optim::Point& x) const;
  /// The point of `c` (a single R entry is repeated for every row); inverse of decode. Throws
  /// std::invalid_argument on a wrong R size or a non-positive entry.
  [[nodiscard]] optim::Point encode(const NoiseCovariances& c) const;
  /// Dimension names, in order: q_g1, q_g2, q_h11, q_h22, r_1 .. r_N.
  [[nodiscard]] std::vector<std::string> dimension_names() const;
};

/// How the fitness is built.
struct TuningFitnessSettings {
  std::vector<Eigen::Vector2d> starts_b = config::paper_starts_b();  ///< (|y|, z) starts [spans]
  /// Added per start that does not converge; < 0: w . diag(P0) * duration (see the file comment).
  double non_convergence_penalty = -1.0;
  double table_step_b = kStudyTableStep_b;  ///< node spacing of the cost table (CostSource::Table) [spans]
};

/// One start's part of a fitness evaluation.
struct StartOutcome {
  Eigen::Vector2d start_b = Eigen::Vector2d::Zero();
  double j = 0.0;  ///< eq. (30) over the run
  bool converged = false;
  double t_converge_s = -1.0;  ///< -1 if it did not converge
  double final_error_b = 0.0;  ///< distance from the optimum at the end [spans]
};

/// A full fitness evaluation.
struct TuningEvaluation {
  double fitness = 0.0;  ///< sum of J plus the penalties: what the optimisers minimise
  double j_sum = 0.0;    ///< sum of J over the starts, without penalties
  int penalised_starts = 0;
  std::vector<StartOutcome> starts;
};

/// The fitness of one tuning: closed-loop runs of the scenario's first follower (as a Newton-Raphson
/// ESC) from every start. Thread-safe and deterministic: the same point gives bitwise the same
/// value on any thread.
class TuningProblem {
 public:
  /// `base`: its first follower is the aircraft tuned (its x, side, aircraft, nr parameters and
  /// noise); the others are dropped. Builds the optimum and, for CostSource::Table, the tables.
  TuningProblem(const config::Scenario& base, CostSource source, TuningFitnessSettings settings = {});
  /// As above with an explicit search box.
  TuningProblem(const config::Scenario& base, CostSource source, TuningSpace space, TuningFitnessSettings settings);

  /// Closed-loop runs with `covariances` from every start.
  [[nodiscard]] TuningEvaluation evaluate(const NoiseCovariances& covariances) const;
  /// evaluate(space().decode(x)).fitness.
  [[nodiscard]] double fitness(const optim::Point& x) const;
  /// The box and fitness for an optimiser (the problem must outlive it).
  [[nodiscard]] optim::Problem problem() const;
  /// The penalty per non-converging start actually used.
  [[nodiscard]] double penalty() const { return penalty_; }
  [[nodiscard]] const TuningSpace& space() const { return space_; }
  /// The scenario flown by each evaluation: one follower per start.
  [[nodiscard]] const config::Scenario& scenario() const { return scenario_; }
  /// The runs' Delta C_D source and optima.
  [[nodiscard]] const StudyContext& context() const { return *context_; }
  /// The scenario with `covariances` applied (what evaluate() runs).
  [[nodiscard]] config::Scenario scenario_with(const NoiseCovariances& covariances) const;

 private:
  TuningSpace space_;
  TuningFitnessSettings settings_;
  config::Scenario scenario_;
  std::shared_ptr<const StudyContext> context_;
  double penalty_ = 0.0;
};

/// How one algorithm is run.
struct TuningRunSettings {
  optim::Algorithm algorithm = optim::Algorithm::IPIO;
  int repeats = 10;  ///< independent runs, seeds seed, seed + 1, ...
  std::uint64_t seed = 1;
  int threads = 0;                 ///< fitness workers; 0 = all cores
  int population = 32;             ///< Table 1
  int iterations = 15;             ///< Table 1 (PIO/IPIO: 12 map-and-compass + 3 landmark)
  bool record_population = false;  ///< keep every generation (fig 7)
  /// Called after each optimiser iteration of each repeat: (iterations done, total) over all repeats.
  std::function<void(int done, int total)> progress;
};

/// One repeat of one algorithm.
struct TuningRepeat {
  std::uint64_t seed = 0;
  optim::Result result;
  double wall_s = 0.0;
};

/// All repeats of one algorithm.
struct TuningStudy {
  std::string algorithm;
  std::vector<TuningRepeat> repeats;
  double wall_s = 0.0;  ///< all repeats

  /// The repeat with the smallest final best fitness (lowest index on ties).
  [[nodiscard]] const TuningRepeat& best() const;
  /// Final best fitness of each repeat, in repeat order.
  [[nodiscard]] std::vector<double> final_fitness() const;
  /// Fitness evaluations over all repeats.
  [[nodiscard]] long evaluations() const;
};

/// Runs `settings.repeats` independent tunings of `problem` with one algorithm.
TuningStudy run_tuning(const TuningProblem& problem, const TuningRunSettings& settings);

/// Where a point sits in a box, per dimension: -1 on (within `tolerance` of the width) the lower
/// bound, +1 on the upper bound, 0 inside. A tuned result that is -1/+1 everywhere is only a corner.
std::vector<int> bound_contacts(const optim::Bounds& bounds, const optim::Point& x, double tolerance = 0.01);

/// One-at-a-time sensitivity at x: for each dimension d, the fitness with x_d moved by
/// -step and +step (clamped to the box). Runs on `threads` workers (0 = all cores).
struct Sensitivity {
  std::vector<double> minus, plus;  ///< fitness per dimension
  double centre = 0.0;              ///< fitness at x
};
Sensitivity sensitivity(const TuningProblem& problem, const optim::Point& x, double step, int threads = 0);

}  // namespace upwash::study
