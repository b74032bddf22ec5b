// The robustness study and the qls controller on the wake model under the issue-13 conditions.
#include "upwash/study/robustness.hpp"

#include "upwash/sim/formation_sim.hpp"
#include "upwash/sim/optimum.hpp"

#include <gtest/gtest.h>

using namespace upwash;

namespace {

const study::RobustnessCondition& condition(const std::string& name) {
  static const std::vector<study::RobustnessCondition> all = study::default_conditions();
  for (const auto& c : all)
    if (c.name == name) return c;
  throw std::logic_error(name);
}

}  // namespace

TEST(Robustness, QlsConvergesOnTheWakeModelAtOnePercentNoiseBehindTheSecondOrderAutopilot) {
  // The full wake model (no table), the paper's start (2.4b, 0.6b), noise 1 % of the own induced
  // drag per sample, the 2 rad/s second-order autopilot and the meandering leader; seed fixed.
  config::Scenario sc = study::condition_scenario(config::paper_single_scenario(), condition("noise-1%"), "qls", 120.0);
  sc.seed = 4;
  const sim::RunResult r = sim::run_scenario(sc);  // finds the optimum with the global search
  ASSERT_EQ(r.followers.size(), 1u);
  const sim::FollowerResult& f = r.followers[0];
  const Eigen::Vector2d optimum(f.optimum.y_m, f.optimum.z_m);
  EXPECT_LT((f.final_offset_b.tail<2>() * sc.span_m() - optimum).norm(), 0.05 * sc.span_m())
      << "ends at " << f.final_offset_b.transpose() << " b";
  EXPECT_GT(f.drag_reduction_pct, 0.9 * f.optimum.reduction_pct);
}

TEST(Robustness, StudyCountsWhatTheRunsDid) {
  study::RobustnessSettings s;
  s.runs = 2;
  s.controllers = {"qls", "nr"};
  s.conditions = {condition("ideal"), condition("noise-1%")};
  s.duration_s = 100.0;
  const study::RobustnessResult r = study::run_robustness(config::paper_single_scenario(), s);
  ASSERT_EQ(r.cells.size(), 4u);
  EXPECT_EQ(r.cells[0].controller, "qls");
  EXPECT_EQ(r.cells[1].condition, "noise-1%");
  for (const study::RobustnessCell& c : r.cells) {
    ASSERT_EQ(c.runs.size(), 2u);
    EXPECT_EQ(c.violations, 0) << c.controller << " " << c.condition;
    for (const study::RobustnessRun& run : c.runs) {
      EXPECT_EQ(run.success, run.converged && run.t_converge_s <= condition(c.condition).deadline_s &&
                                 run.saving_kept >= 0.9 && !run.violated_envelope);
      EXPECT_EQ(run.converged, run.final_error_b <= s.radius_b);
    }
  }
  EXPECT_EQ(r.cells[0].successes, 2) << "qls, ideal";
  EXPECT_EQ(r.cells[1].successes, 2) << "qls, 1 % noise";
  EXPECT_EQ(r.cells[2].successes, 2) << "nr, ideal: the paper's case";
  EXPECT_GT(r.cells[2].saving_kept_p50, 0.99) << "nr's 0.003 b dither costs almost nothing";
  EXPECT_EQ(r.cells[0].runs[0].start_b, r.cells[3].runs[0].start_b) << "common random numbers";
  EXPECT_FALSE(r.cells[0].runs[0].centre_path.empty());
  EXPECT_TRUE(r.cells[0].runs[1].centre_path.empty());
}
