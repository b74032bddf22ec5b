// Particle swarm optimisation (paper ref [33]; Table 1: w 0.4, c1 = c2 = 2).
#pragma once

#include "upwash/optim/optimiser.hpp"

namespace upwash::optim {

/// v <- w v + c1 r1 (pbest - x) + c2 r2 (gbest - x), x <- x + v, with r1, r2 ~ U[0,1)
/// drawn per dimension. With w = 0.4 and c1 + c2 = 4 the swarm is not convergent
/// without a limit, so each velocity component is clamped to +-vmax_d,
/// vmax_d = max_velocity_fraction * (upper_d - lower_d). A particle that hits a bound
/// is clamped onto it and that velocity component is set to zero (absorbing wall).
struct ParticleSwarmParams {
  double inertia = 0.4;                ///< w (Table 1)
  double cognitive = 2.0;              ///< c1, self learning factor (Table 1)
  double social = 2.0;                 ///< c2, group learning factor (Table 1)
  double max_velocity_fraction = 0.2;  ///< velocity clamp, fraction of each dimension's range
};

/// Global-best PSO; the initial velocities are uniform in [-vmax, vmax].
class ParticleSwarm final : public Optimiser {
 public:
  /// A PSO with the given coefficients (defaults: Table 1).
  explicit ParticleSwarm(ParticleSwarmParams params = {});
  [[nodiscard]] std::string name() const override { return "pso"; }
  /// Runs iterations swarm moves after the initial population.
  [[nodiscard]] Result minimise(const Problem& problem, const RunSettings& settings) const override;

 private:
  ParticleSwarmParams params_;
};

}  // namespace upwash::optim
