// Real-coded genetic algorithm (paper ref [35]; Table 1: p_c 0.9, p_m 0.1).
#pragma once

#include "upwash/optim/optimiser.hpp"

namespace upwash::optim {

/// Operators: binary tournament selection, BLX-alpha blend crossover applied to a
/// pair with probability p_c, Gaussian mutation applied to each gene with
/// probability p_m, and elitism (the best `elites` survive unchanged).
struct GeneticAlgorithmParams {
  double crossover_probability = 0.9;    ///< p_c, per pair of parents (Table 1)
  double mutation_probability = 0.1;     ///< p_m, per gene (Table 1)
  int tournament_size = 2;               ///< binary tournament
  double blend_alpha = 0.5;              ///< BLX-0.5: a child gene ~ U[min - a I, max + a I], I = |p1 - p2|
  double mutation_sigma_fraction = 0.1;  ///< Gaussian step sigma = this * (upper - lower)
  int elites = 1;                        ///< copied into the next generation without re-evaluation
};

/// Generational GA. Each generation evaluates population - elites children; a child that
/// is a bit-for-bit copy of its parent (no crossover, no mutation) reuses the parent's
/// fitness and is not evaluated again (the fitness is assumed deterministic).
class GeneticAlgorithm final : public Optimiser {
 public:
  /// A GA with the given operator parameters (defaults: Table 1).
  explicit GeneticAlgorithm(GeneticAlgorithmParams params = {});
  [[nodiscard]] std::string name() const override { return "ga"; }
  /// Runs iterations generations after the initial population (population >= 2).
  [[nodiscard]] Result minimise(const Problem& problem, const RunSettings& settings) const override;

 private:
  GeneticAlgorithmParams params_;
};

}  // namespace upwash::optim
