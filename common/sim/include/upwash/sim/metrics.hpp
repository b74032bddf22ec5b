// Convergence figures of one follower's run (the compare table and summary.json).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace upwash::sim {

/// One tick of a follower's trajectory as the metrics need it.
struct TrackPoint {
  double t_s = 0.0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  ///< (y, z) in the leader's body frame
  Eigen::Vector2d command_m = Eigen::Vector2d::Zero();   ///< the command issued at this tick
  double delta_cd_true = 0.0;                            ///< noise-free Delta C_D at the position
};

/// What the paper's Fig. 9 compares, in spans and seconds.
struct ConvergenceMetrics {
  bool converged = false;      ///< within the radius at the end, having entered it and stayed
  double t_converge_s = -1.0;  ///< first time after which it stays within the radius; -1 if never
  Eigen::Vector2d final_b = Eigen::Vector2d::Zero();  ///< last (y, z) [spans]
  double final_error_b = 0.0;                         ///< distance of the last position from the optimum [spans]
  double overshoot_b = 0.0;           ///< largest travel past the optimum along the start->optimum line [spans]
  double max_step_b = 0.0;            ///< largest change of the command in one tick [spans]
  double total_variation_b = 0.0;     ///< sum of |command change| over the run [spans]
  double mean_delta_cd_last_s = 0.0;  ///< mean true Delta C_D over the last second
};

/// Compute the metrics of `track` against the optimum `optimum_m` with radius `radius_b` spans.
ConvergenceMetrics convergence_metrics(const std::vector<TrackPoint>& track, const Eigen::Vector2d& optimum_m,
                                       double span_m, double radius_b);

}  // namespace upwash::sim
