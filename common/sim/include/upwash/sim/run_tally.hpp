// The per-follower results of a run (summary.json), tallied tick by tick from what each follower
// saw and did. One tally for both runs: run_scenario feeds it from its loop, the recorder from the
// topics, so the in-process and the distributed summary agree to the last bit.
#pragma once

#include "upwash/aero/formation_wake.hpp"
#include "upwash/config/scenario.hpp"
#include "upwash/sim/metrics.hpp"
#include "upwash/sim/optimum.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace upwash::sim {

/// Eq. (30)'s weights on diag(P): gradient 100, Hessian 1 (paper section 5.2).
inline const Eigen::Vector4d kEq30Weights{100.0, 100.0, 1.0, 1.0};

/// How one follower did.
struct FollowerResult {
  std::string id;
  Optimum optimum;  ///< its optimum on its side at its x, the others where they end (global search)
  ConvergenceMetrics metrics;
  Eigen::Vector3d final_offset_b = Eigen::Vector3d::Zero();  ///< last offset from the aircraft it follows [spans]
  double drag_reduction_pct = 0.0;                           ///< mean over the last second, % of its own induced drag
  std::vector<TrackPoint> track;                             ///< every tick (kept only when asked)
  double fitness_j = 0.0;  ///< eq. (30) with kEq30Weights: sum of weighted P diag * dt
};

/// The closest two aircraft came during a run.
struct ClosestApproach {
  double distance_m = std::numeric_limits<double>::infinity();
  std::uint64_t tick = 0;
  std::string first, second;  ///< their ids, in member order
};

/// How a run went.
struct RunResult {
  std::vector<FollowerResult> followers;
  std::uint64_t ticks = 0;
  ClosestApproach closest;  ///< over every pair of aircraft and every tick with all poses
};

/// What a RunTally works out besides the sums.
struct TallyOptions {
  bool keep_tracks = false;           ///< keep FollowerResult::track
  bool find_optima = true;            ///< run the global optimum search (at the end) for the metrics
  std::vector<Optimum> known_optima;  ///< one per follower: use these instead of searching (studies)
};

/// Refuses (std::length_error, "duration_s: ... REASON") a run whose tracks `options` needs kept in
/// memory would take more than half of this machine's physical memory; RunTally checks it too,
/// but a caller that creates files first calls it before them.
void check_tracks_fit(const config::Scenario& scenario, const TallyOptions& options);

/// Accumulates a run's results follower by follower and tick by tick.
class RunTally {
 public:
  /// One track per follower of `scenario` (which must outlive the tally). Without optima (none
  /// given, none to find) there are no metrics.
  RunTally(const config::Scenario& scenario, const TallyOptions& options);

  /// Every aircraft's world pose at tick `tick`, in member order: for the closest approach, and the
  /// last ones given are the formation in which finish() finds each follower's optimum.
  void add_poses(std::uint64_t tick, const std::vector<aero::AircraftPose>& poses);

  /// Follower `follower` at tick `tick`: its offset in the leader's body frame, the true Delta C_D
  /// there, the command its controller issued at this tick (the one for tick + 1) and the
  /// controller's covariance diagonal after the step. Call in tick order per follower.
  void add(std::size_t follower, std::uint64_t tick, const Eigen::Vector3d& relative_m, double delta_cd_true,
           const Eigen::Vector2d& command_m, const Eigen::Vector4d& covariance);

  /// The result of a run of `ticks` ticks: optimum (searched now, with every other aircraft where
  /// the last add_poses put it, or at the start without one), convergence metrics (with optima), final offset,
  /// drag reduction over the last second, fitness J, and the tracks if kept. Ends the tally.
  [[nodiscard]] RunResult finish(std::uint64_t ticks);

 private:
  struct Follower {
    std::vector<TrackPoint> track;
    double last_second_dcd = 0.0;
    int last_second_n = 0;
    Eigen::Vector3d last_rel_m = Eigen::Vector3d::Zero();
  };
  const config::Scenario& scenario_;
  bool keep_tracks_;
  bool have_optima_;
  bool need_tracks_;  ///< for the metrics or to keep
  bool find_optima_;
  std::vector<Follower> followers_;
  std::vector<FollowerResult> results_;
  std::vector<aero::AircraftPose> last_poses_;
  ClosestApproach closest_;
};

}  // namespace upwash::sim
