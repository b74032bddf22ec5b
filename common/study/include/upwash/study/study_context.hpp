// What the thousands of closed-loop runs of a study (EKF tuning, Monte Carlo) share: each
// follower's optimum, found once instead of once per run, and the source of the true Delta C_D.
//
// With CostSource::Table the wake model is replaced by a CostTable per follower x (built once,
// read concurrently by every run): one run of 20 s at 1 kHz then costs ~10 ms instead of ~100 ms.
// The tables cover each follower's whole envelope box, so no command the envelope lets through
// ever reads an extrapolated patch, and they use |y|: the wake model is mirror-symmetric in y
// (DESIGN.md 4), so one table serves the left and the right follower.
//
// A table holds the leader's wake only. That is the whole truth when every follower flies at the
// same x (side-by-side followers do not see each other, aero::kMinStreamwiseGap_m); when one
// follower flies behind another the table would drop its wake, so StudyContext refuses the table.
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/sim/formation_sim.hpp"
#include "upwash/sim/optimum.hpp"
#include "upwash/study/cost_table.hpp"

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace upwash::study {

/// Where a study's runs take their true Delta C_D from.
enum class CostSource {
  Table,      ///< CostTable lookups (fast; the default for studies)
  WakeModel,  ///< the full wake model with superposition (the reference; ~10x slower)
};

/// "table" or "wake"; throws std::invalid_argument naming the valid values otherwise.
CostSource parse_cost_source(std::string_view name);
/// Inverse of parse_cost_source.
std::string_view to_string(CostSource source);

/// Node spacing of the study tables [spans]: the spacing tests/unit/study/test_cost_table.cpp
/// checks to 1e-4 of the follower's own induced drag.
inline constexpr double kStudyTableStep_b = 0.02;

/// The per-study constants of the runs of one scenario layout (its followers' x, side, aircraft
/// and envelope): built once, then shared read-only by runs on any number of threads.
class StudyContext {
 public:
  /// Finds each follower's optimum (one search per distinct x and side) and, with
  /// CostSource::Table, builds the tables. Throws std::invalid_argument for a table when the
  /// followers do not all fly at the same x (see the file comment).
  StudyContext(const config::Scenario& scenario, CostSource source, double table_step_b = kStudyTableStep_b);

  /// Run options for a scenario with the same followers (count, x, side, aircraft, envelope) as the
  /// one given to the constructor: known optima, and the table as cost model if the source is Table.
  /// Starts, controllers and their parameters may differ.
  [[nodiscard]] sim::RunOptions run_options() const;
  /// The source the runs use.
  [[nodiscard]] CostSource source() const { return source_; }
  /// The optimum of each follower, in scenario order.
  [[nodiscard]] const std::vector<sim::Optimum>& optima() const { return optima_; }
  /// Delta C_D the runs see for follower `index` at `relative_m` (leader's body frame) [-].
  [[nodiscard]] double delta_cd(std::size_t index, const Eigen::Vector3d& relative_m) const;

 private:
  CostSource source_;
  std::vector<sim::Optimum> optima_;
  std::vector<std::shared_ptr<const CostTable>> tables_;  // per follower (shared between equal x)
  std::shared_ptr<const aero::WakeModel> model_;          // for delta_cd() with CostSource::WakeModel
  config::Scenario scenario_;                             // for delta_cd() with CostSource::WakeModel
};

}  // namespace upwash::study
