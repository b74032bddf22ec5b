// The paper's Fig. 12 study: closed-loop runs of a formation from random initial positions of its
// followers, and whether each converged and stayed inside its safety envelope.
//
// Start region (per follower, on the side of its scenario start, at its scenario x): |y| uniform in
// [y_abs_min_b, y_abs_max_b], z uniform in [z_min_b, z_max_b], in spans. The default,
// |y| in [1.5b, 3.0b] and z in [-0.2b, 0.9b] at x = -3b, holds the paper's starts (2.4b, 0.6b) and
// (2.6b, 0.7b), lies wholly inside the default envelope (|y| in [0.25b, 4b], z in [-1b, 1.5b]) and
// outside the optimum's convergence radius, so every run has to seek. It is the region of a
// formation whose followers all fly behind its one leader (paper-3uav.yaml). For any other
// formation (chains, several leaders: v5, echelon8, v9, v16, two-formations) `upwash-lab
// montecarlo` draws around each follower's nominal slot instead (around_start_b, default 0.3 b):
// y and z each uniform in [start - 0.3 b, start + 0.3 b], relative to the aircraft it follows.
// Around the nominal slots, every run's starts pass the load-time checks (config::parse_scenario: envelope boxes, minimum
// separations over config::reach_boxes) before any run flies, or the study is refused.
//
// Optima: behind a lone leader each follower's optimum is searched once per study; in a chain or
// beside another formation a follower's optimum depends on where the others end, so each run
// searches it at its end (RunTally, sim::find_formation_optimum), and the cost table (the
// leader's wake only) is refused: such a study runs on the wake model.
//
// Envelope check: every tick, each follower's true position (the offset the simulation flew, not
// the command) is checked against its envelope's box and 3-D minimum separation from the leader.
// A run with any violating tick counts once in envelope_violations.
//
// Reproducible: run i draws its starts from a stream seeded by (seed, i) and flies with scenario
// seed mixed from (seed, i), so a result depends on neither the thread count, nor the order runs
// finish in, nor which slice of the study ran it.
//
// Slices (`upwash-lab montecarlo --part I/N`): slice I of N (1-based) holds a contiguous block of
// run indices, the blocks in order of I, their sizes differing by at most one (slice_runs). Every
// run flies the scenario's whole duration, so equal counts are equal work, and a contiguous block
// keeps a slice's files a piece of the whole study's files (runs.csv rows in run order).
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/study/study_context.hpp"
#include "upwash/study/study_statistics.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace upwash::study {

/// Where the followers' random starts are drawn from [spans].
struct StartRegion {
  double y_abs_min_b = 1.5, y_abs_max_b = 3.0;  ///< |y|; the sign is the follower's scenario side
  double z_min_b = -0.2, z_max_b = 0.9;
  /// > 0: instead of the box above, y and z each uniform within +-around_start_b of the follower's
  /// scenario start (relative to the aircraft it follows) [spans]
  double around_start_b = 0.0;
};

/// Whether every follower of `scenario` flies behind its only leader (the paper's layout: one
/// optimum per follower for the whole study, the cost table allowed, the paper's start box).
bool behind_one_leader(const config::Scenario& scenario);

/// The run indices [first, end) of one slice of a study.
struct RunRange {
  int first = 0, end = 0;
  /// Number of runs in the slice.
  [[nodiscard]] int size() const { return end - first; }
};

/// Slice `part` of `parts` (1-based) of a study of `runs` runs: runs [floor((part-1) runs / parts),
/// floor(part runs / parts)). The slices 1..parts cover 0..runs-1 exactly once, none empty.
/// Throws std::invalid_argument unless 1 <= part <= parts <= runs.
RunRange slice_runs(int runs, int part, int parts);

/// How a Monte Carlo study is run.
struct MonteCarloSettings {
  int runs = 100;  ///< of the whole study
  int part = 1;    ///< run only slice `part` of `parts` (slice_runs); 1 of 1: every run
  int parts = 1;
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0 = all cores
  StartRegion region;
  CostSource source = CostSource::Table;
  double table_step_b = kStudyTableStep_b;  ///< node spacing of the cost table [spans]
  int path_every_ticks = 0;                 ///< keep every n-th tick of each path (0: no paths)
  double envelope_tolerance_m = 1e-9;
  std::function<void(int done, int total)> progress;  ///< after each run (serialised; any thread)
};

/// One follower in one run.
struct MonteCarloFollower {
  std::string id;
  Eigen::Vector2d start_b = Eigen::Vector2d::Zero();  ///< (y, z) [spans]
  bool converged = false;
  double t_converge_s = -1.0;
  double final_error_b = 0.0;
  Eigen::Vector2d final_b = Eigen::Vector2d::Zero();
  double drag_reduction_pct = 0.0;
  std::uint64_t envelope_violation_ticks = 0;  ///< ticks outside the box or inside the separation sphere
  double worst_violation_m = 0.0;              ///< largest distance outside [m]
  std::vector<Eigen::Vector2d> path_b;         ///< (y, z) [spans], every path_every_ticks ticks
};

/// One run of the formation.
struct MonteCarloRun {
  int index = 0;
  std::vector<MonteCarloFollower> followers;
  /// Every follower converged.
  [[nodiscard]] bool converged() const;
  /// Some follower left its envelope at some tick.
  [[nodiscard]] bool violated_envelope() const;
};

/// Median, 90th percentile and maximum of a sample (NaN when empty).
struct Percentiles {
  double p50 = 0.0, p90 = 0.0, max = 0.0;
  /// The percentiles of `values`.
  static Percentiles of(const std::vector<double>& values);
};

/// Summary of a study.
struct MonteCarloSummary {
  int runs = 0;
  int converged = 0;            ///< runs in which every follower converged
  int envelope_violations = 0;  ///< runs in which some follower left its envelope
  int follower_runs = 0;        ///< runs x followers
  int followers_converged = 0;  ///< follower-runs that converged
  Percentiles t_converge_s;     ///< over the follower-runs that converged [s]
  Percentiles final_error_b;    ///< distance from the optimum at the end, over all follower-runs [spans]
};

/// A whole study, or one slice of it.
struct MonteCarloResult {
  std::vector<MonteCarloRun> runs;   ///< the slice's runs, in index order
  std::vector<sim::Optimum> optima;  ///< per follower
  MonteCarloSummary summary;
  double wall_s = 0.0;
};

/// The starts of run `index` (one per follower of `scenario`, in the leader's body frame [m]).
std::vector<Eigen::Vector3d> monte_carlo_starts(const config::Scenario& scenario, const StartRegion& region,
                                                std::uint64_t seed, int index);

/// Distance [m] by which `relative_m` (leader's body frame) lies outside `envelope`'s box or inside
/// its minimum separation; 0 if it is inside.
double envelope_excess_m(const esc::EnvelopeLimits& envelope, const Eigen::Vector3d& relative_m);

/// Runs the study, or its slice settings.part of settings.parts: closed-loop runs of `scenario` with
/// random starts. Throws std::invalid_argument on bad settings (runs < 1, an empty region, a bad slice).
MonteCarloResult run_monte_carlo(const config::Scenario& scenario, const MonteCarloSettings& settings);

/// The summary of a list of runs (of one call, or the runs of every slice merged: the same figures).
MonteCarloSummary summarise(const std::vector<MonteCarloRun>& runs);

}  // namespace upwash::study
