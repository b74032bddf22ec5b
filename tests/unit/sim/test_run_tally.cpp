// RunTally fed from the records (as the recorder feeds it from the topics) gives exactly what
// run_scenario returns.
#include "upwash/sim/run_tally.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "upwash/sim/formation_sim.hpp"

namespace upwash::sim {
namespace {

/// The paper's 3-UAV scenario, 1.5 s (the last second is a window of its own).
config::Scenario short_three_uav() {
  return config::parse_scenario(R"(name: three
duration_s: 1.5
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
  - id: follower2
    start: [-3b, -2.6b, 0.7b]
)",
                                "test");
}

/// Keeps the records the recorder would take from the topics.
struct Records : RunObserver {
  std::vector<SampleRecord> samples;
  std::vector<CommandRecord> commands;
  std::vector<EscStateRecord> states;
  void on_sample(const SampleRecord& r) override { samples.push_back(r); }
  void on_command(const CommandRecord& r) override { commands.push_back(r); }
  void on_esc_state(const EscStateRecord& r) override { states.push_back(r); }
};

TEST(RunTally, RebuildsTheInProcessResultToTheLastBit) {
  const config::Scenario sc = short_three_uav();
  Records records;
  RunOptions options;
  options.observer = &records;
  const RunResult expected = run_scenario(sc, options);

  RunTally tally(sc, {});
  const std::size_t n = sc.followers.size();
  ASSERT_EQ(records.samples.size(), sc.ticks() * n);
  for (std::size_t i = 0; i < records.samples.size(); ++i) {
    const SampleRecord& s = records.samples[i];
    ASSERT_EQ(records.commands[i].tick, s.tick + 1);
    ASSERT_EQ(records.states[i].tick, s.tick);
    tally.add(i % n, s.tick, s.relative_m, s.delta_cd_true, records.commands[i].command_m,
              records.states[i].estimate.covariance);
  }
  const RunResult got = tally.finish(sc.ticks());

  ASSERT_EQ(got.ticks, expected.ticks);
  ASSERT_EQ(got.followers.size(), expected.followers.size());
  for (std::size_t i = 0; i < n; ++i) {
    const FollowerResult& g = got.followers[i];
    const FollowerResult& e = expected.followers[i];
    SCOPED_TRACE(e.id);
    EXPECT_EQ(g.id, e.id);
    EXPECT_EQ(g.final_offset_b, e.final_offset_b);
    EXPECT_EQ(g.drag_reduction_pct, e.drag_reduction_pct);
    EXPECT_EQ(g.fitness_j, e.fitness_j);
    EXPECT_EQ(g.optimum.y_m, e.optimum.y_m);
    EXPECT_EQ(g.optimum.z_m, e.optimum.z_m);
    EXPECT_EQ(g.optimum.reduction_pct, e.optimum.reduction_pct);
    EXPECT_EQ(g.metrics.converged, e.metrics.converged);
    EXPECT_EQ(g.metrics.t_converge_s, e.metrics.t_converge_s);
    EXPECT_EQ(g.metrics.final_error_b, e.metrics.final_error_b);
    EXPECT_EQ(g.metrics.overshoot_b, e.metrics.overshoot_b);
    EXPECT_EQ(g.metrics.max_step_b, e.metrics.max_step_b);
    EXPECT_EQ(g.metrics.total_variation_b, e.metrics.total_variation_b);
    EXPECT_EQ(g.metrics.mean_delta_cd_last_s, e.metrics.mean_delta_cd_last_s);
    EXPECT_NE(g.drag_reduction_pct, 0.0) << "the last-second window must hold samples";
  }
}

TEST(RunTally, WithoutSamplesThereIsNoDragReduction) {
  const config::Scenario sc = short_three_uav();
  const RunResult got = RunTally(sc, {}).finish(0);
  ASSERT_EQ(got.followers.size(), 2U);
  EXPECT_EQ(got.followers[0].drag_reduction_pct, 0.0);
  EXPECT_FALSE(got.followers[0].metrics.converged);
}

TEST(RunTally, KnownOptimaAreUsedAndNoOptimaMeansNoMetrics) {
  const config::Scenario sc = short_three_uav();
  RunTally none(sc, {.keep_tracks = true, .find_optima = false, .known_optima = {}});
  RunTally known(sc, {.keep_tracks = false, .find_optima = false, .known_optima = {{1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}}});
  for (std::uint64_t k = 0; k < 10; ++k)
    for (std::size_t i = 0; i < 2; ++i) {
      none.add(i, k, {-27.0, 20.0, 5.0}, -1e-4, {20.0, 5.0}, Eigen::Vector4d::Ones());
      known.add(i, k, {-27.0, 20.0, 5.0}, -1e-4, {20.0, 5.0}, Eigen::Vector4d::Ones());
    }
  const RunResult n = none.finish(10), k = known.finish(10);
  EXPECT_EQ(n.followers[0].track.size(), 10U) << "tracks kept when asked";
  EXPECT_EQ(n.followers[0].metrics.final_error_b, 0.0) << "no optimum, no metrics";
  EXPECT_TRUE(k.followers[1].track.empty()) << "tracks dropped unless asked";
  EXPECT_EQ(k.followers[1].optimum.z_m, 5.0);
  EXPECT_GT(k.followers[1].metrics.final_error_b, 0.0) << "metrics against the known optimum";
  EXPECT_DOUBLE_EQ(k.followers[1].fitness_j, 10 * kEq30Weights.sum() * sc.dt_s);
}

}  // namespace
}  // namespace upwash::sim
