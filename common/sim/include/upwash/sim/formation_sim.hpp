// The in-process formation simulation: the same components the DDS services run, chained in one
// loop in lockstep order (poses at k -> drag at k -> ESC -> commands for k+1 -> poses at k+1).
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/sim/metrics.hpp"
#include "upwash/sim/optimum.hpp"
#include "upwash/sim/records.hpp"

#include <functional>
#include <string>
#include <vector>

namespace upwash::sim {

/// Eq (30)'s weights on diag(P): gradient 100, Hessian 1 (paper section 5.2).
inline const Eigen::Vector4d kEq30Weights{100.0, 100.0, 1.0, 1.0};

/// How one follower did.
struct FollowerResult {
  std::string id;
  Optimum optimum;               ///< the optimum on its side at its x (global search)
  ConvergenceMetrics metrics;
  Eigen::Vector3d final_offset_b = Eigen::Vector3d::Zero();  ///< last offset in the leader's body frame [spans]
  double drag_reduction_pct = 0.0;  ///< mean over the last second, % of its own induced drag
  std::vector<TrackPoint> track;    ///< every tick (kept only when asked)
  double fitness_j = 0.0;           ///< eq (30) with kEq30Weights: sum of weighted P diag * dt
};

/// How a run went.
struct RunResult {
  std::vector<FollowerResult> followers;
  std::uint64_t ticks = 0;
};

/// Options of one in-process run.
struct RunOptions {
  RunObserver* observer = nullptr;  ///< receives every record (may be null)
  bool keep_tracks = false;         ///< keep FollowerResult::track
  bool find_optima = true;          ///< run the global optimum search for the metrics
  std::vector<Optimum> known_optima;  ///< one per follower: use these instead of searching (studies)
  std::function<void(std::uint64_t tick, std::uint64_t ticks)> progress;  ///< called every ~1 % (may be empty)
  /// Replaces the wake model as the source of each follower's true Delta C_D, given the follower's
  /// index and its offset in the leader's body frame (e.g. a CostTable for tuning studies; Delta C_L
  /// is then reported as 0). Empty: the wake model with superposition.
  std::function<double(std::size_t follower, const Eigen::Vector3d& relative_m)> cost_model;
};

/// Run `scenario` to its end in this process.
RunResult run_scenario(const config::Scenario& scenario, const RunOptions& options = {});

}  // namespace upwash::sim
