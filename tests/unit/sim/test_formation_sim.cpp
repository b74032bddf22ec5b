#include "upwash/sim/formation_sim.hpp"

#include "upwash/config/scenario.hpp"

#include <gtest/gtest.h>

using namespace upwash;

namespace {

/// Keeps every pose, to compare runs.
struct PoseLog final : sim::RunObserver {
  std::vector<sim::PoseRecord> poses;
  void on_pose(const sim::PoseRecord& r) override { poses.push_back(r); }
};

}  // namespace

TEST(FormationSim, NewtonRaphsonFromThePaperStartEndsAtTheMapOptimum) {
  // The acceptance test: NR-ESC from (2.4b, 0.6b) ends within 0.02 b of the optimum that
  // the global search (upwash-lab map) finds.
  const config::Scenario sc = config::paper_single_scenario();
  const sim::RunResult r = sim::run_scenario(sc);
  ASSERT_EQ(r.followers.size(), 1u);
  const sim::FollowerResult& f = r.followers[0];
  EXPECT_TRUE(f.metrics.converged) << "final error " << f.metrics.final_error_b << " b";
  EXPECT_LT(f.metrics.final_error_b, 0.02);
  EXPECT_GT(f.drag_reduction_pct, 0.9 * f.optimum.reduction_pct);
}

TEST(FormationSim, SameScenarioSameNumbers) {
  config::Scenario sc = config::paper_single_scenario();
  sc.duration_s = 1.0;
  sc.followers[0].noise_std = 1e-6;
  PoseLog a, b;
  sim::RunOptions oa, ob;
  oa.observer = &a;
  ob.observer = &b;
  oa.tally.find_optima = ob.tally.find_optima = false;
  sim::run_scenario(sc, oa);
  sim::run_scenario(sc, ob);
  ASSERT_EQ(a.poses.size(), 2000u);
  for (std::size_t i = 0; i < a.poses.size(); ++i) ASSERT_EQ(a.poses[i].position_m, b.poses[i].position_m) << i;
}

TEST(FormationSim, ThreeAircraftFollowersConvergeOnTheirOwnSides) {
  config::Scenario sc = config::paper_single_scenario();
  config::FollowerSpec right = sc.followers[0];
  right.id = "follower2";
  right.start_m.y() = -2.6 * sc.span_m();
  right.start_m.z() = 0.7 * sc.span_m();
  right.envelope = config::default_envelope(right.start_m, sc.span_m());
  sc.followers.push_back(right);
  const sim::RunResult r = sim::run_scenario(sc);
  ASSERT_EQ(r.followers.size(), 2u);
  EXPECT_GT(r.followers[0].final_offset_b.y(), 0.0);
  EXPECT_LT(r.followers[1].final_offset_b.y(), 0.0);
  for (const auto& f : r.followers) EXPECT_TRUE(f.metrics.converged) << f.id << " error " << f.metrics.final_error_b;
}
