// The in-process formation simulation: the same components the DDS services run, chained in one
// loop in lockstep order (poses at k -> drag at k -> ESC -> commands for k+1 -> poses at k+1).
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/sim/records.hpp"
#include "upwash/sim/run_tally.hpp"

#include <functional>
#include <string>
#include <vector>

namespace upwash::sim {

/// Options of one in-process run.
struct RunOptions {
  RunObserver* observer = nullptr;  ///< receives every record (may be null)
  TallyOptions tally;               ///< what the result holds besides the sums (tracks, optima)
  std::function<void(std::uint64_t tick, std::uint64_t ticks)> progress;  ///< called every ~1 % (may be empty)
  /// Replaces the wake model as the source of each follower's true Delta C_D, given the follower's
  /// index and its offset in the followed aircraft's body frame (e.g. a CostTable for tuning studies; Delta C_L
  /// is then reported as 0). Empty: the wake model with superposition.
  std::function<double(std::size_t follower, const Eigen::Vector3d& relative_m)> cost_model;
};

/// Run `scenario` to its end in this process.
RunResult run_scenario(const config::Scenario& scenario, const RunOptions& options = {});

}  // namespace upwash::sim
