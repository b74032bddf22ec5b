// The robustness study (docs/RESULTS.md, "Robustness"): every registered controller under every
// condition outside the paper's ideal (drag noise, a real autopilot, a manoeuvring leader), over Monte Carlo starts.
//
// Conditions (default_conditions(); each one a change of the base scenario's single follower and
// its leader, so any scenario option can be studied the same way):
//   ideal            no noise, ideal autopilot, straight leader
//   noise-0.1%       noise 0.1 % of the own induced drag per sample, 2 rad/s autopilot, meander
//   noise-1%         1 %, 2 rad/s, meander
//   noise-10%        10 %, 2 rad/s, meander
//   ap1-noise-1%     1 %, 1 rad/s autopilot, meander
//   turn-noise-1%    1 %, 2 rad/s, a 3 deg/s turn from 30 s for 30 s
// The second-order autopilot keeps its 5 m/s, 5 m/s^2 and damping 0.9; the meander is 0.2 b with a
// 40 s period; runs last 150 s.
//
// What counts, per run (the criteria):
// - converged: the controller's centre (its command without dither, Estimate::centre_m) is within
//   radius_b of the optimum from t_converge_s to the end of the run;
// - success: converged with t_converge_s <= the condition's deadline (60 s at 0.1 %, 120 s
//   otherwise), saving kept >= 90 % and no envelope violation;
// - saving kept: the mean true -Delta C_D over the last saving_window_s, as a fraction of the
//   optimum's -Delta C_D (so 1 is the optimum's saving);
// - envelope violation: some tick's true position outside the envelope box or its separation sphere.
// Run i of every controller and condition starts at the same point with the same noise seed
// (common random numbers), so differences between cells are the controllers', not the draws'.
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/study/montecarlo.hpp"

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace upwash::study {

/// One condition: what changes from the base scenario.
struct RobustnessCondition {
  std::string name;
  double noise_fraction = 0.0;  ///< of the own induced drag, per sample [-]
  config::AutopilotKind autopilot = config::AutopilotKind::Ideal;
  double autopilot_rps = 2.0;  ///< natural frequency of the second-order autopilot [rad/s]
  config::PathKind path = config::PathKind::Straight;
  double deadline_s = 120.0;  ///< success needs convergence by then [s]
};

/// The six conditions studied, in the order above.
std::vector<RobustnessCondition> default_conditions();

/// `base` (one leader, one or more followers behind it) with condition `c` and controller `controller`
/// applied to every follower and its leader, lasting duration_s.
config::Scenario condition_scenario(const config::Scenario& base, const RobustnessCondition& c,
                                    const std::string& controller, double duration_s);

/// How the study runs.
struct RobustnessSettings {
  int runs = 200;  ///< per controller and condition
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0: all cores
  double duration_s = 150.0;
  double radius_b = 0.05;
  double saving_window_s = 10.0;
  double min_saving_kept = 0.9;
  StartRegion region;  ///< the paper's box by default
  CostSource source = CostSource::Table;
  std::vector<std::string> controllers;           ///< empty: every registered controller
  std::vector<RobustnessCondition> conditions;    ///< empty: default_conditions()
  int path_every_ticks = 100;                     ///< example trajectory of run 0 of each cell (0: none)
  std::function<void(int done, int total)> progress;  ///< after each run (serialised)
};

/// One follower-run of one cell.
struct RobustnessRun {
  int index = 0;
  Eigen::Vector2d start_b = Eigen::Vector2d::Zero();
  bool converged = false;
  double t_converge_s = -1.0;
  bool success = false;
  double final_error_b = 0.0;  ///< the centre's distance from the optimum at the end [spans]
  double saving_kept = 0.0;    ///< see the file comment [-]
  bool violated_envelope = false;
  std::vector<Eigen::Vector3d> centre_path;  ///< (t [s], y, z [spans]) of the centre, run 0 only
};

/// One controller under one condition.
struct RobustnessCell {
  std::string controller, condition;
  std::vector<RobustnessRun> runs;  ///< follower-runs in run order
  int successes = 0, converged = 0, violations = 0;
  Percentiles t_converge_s;   ///< over the converged runs [s]
  Percentiles final_error_b;  ///< over all runs [spans]
  double saving_kept_p50 = 0.0, saving_kept_p10 = 0.0;  ///< median and 10th percentile over all runs [-]
};

/// The whole study.
struct RobustnessResult {
  std::vector<RobustnessCell> cells;  ///< controller-major: every condition of the first controller, ...
  std::vector<RobustnessCondition> conditions;
  std::vector<std::string> controllers;
  Eigen::Vector2d optimum_b = Eigen::Vector2d::Zero();  ///< the first follower's [spans]
  double wall_s = 0.0;
  std::uint64_t follower_ticks = 0;  ///< simulated follower ticks, for the speed figure
};

/// Runs the study on `base` (one leader, followers behind it, e.g. config::paper_single_scenario()).
/// Throws std::invalid_argument on bad settings or an unknown controller.
RobustnessResult run_robustness(const config::Scenario& base, const RobustnessSettings& settings);

}  // namespace upwash::study
