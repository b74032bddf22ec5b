// Wake-model hot paths. Run: upwash-bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include "upwash/aero/formation_wake.hpp"
#include "upwash/aero/wake_model.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace {

using upwash::aero::AircraftParams;
using upwash::aero::WakeModel;

// Positions near the x = -3b optimum, different on every call so that nothing can be hoisted out of the loop.
std::vector<Eigen::Vector3d> positions_near_optimum(const AircraftParams& leader) {
  const double b = leader.span_m;
  std::vector<Eigen::Vector3d> positions;
  for (int i = 0; i < 1024; ++i) {
    const double phase = 0.61803398874989 * i;  // golden-ratio sequence: spread, not periodic
    positions.emplace_back((-3.0 + 0.2 * std::sin(7.0 * phase)) * b, (1.0 + 0.3 * std::sin(phase)) * b,
                           (0.236 + 0.05 * std::cos(3.0 * phase)) * b);
  }
  return positions;
}

// One Delta C_D evaluation: one follower behind one leader, default options (21 stations).
void BM_DeltaCD(benchmark::State& state) {
  const WakeModel model;
  const AircraftParams leader, follower;
  const std::vector<Eigen::Vector3d> positions = positions_near_optimum(leader);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto coefficients = model.follower_coefficients(leader, follower, positions[i]);
    benchmark::DoNotOptimize(coefficients);
    i = (i + 1) % positions.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_DeltaCD);

// The same pair through formation_coefficients, as the simulator's and the wake shards' ticks call it (world
// poses, headings): the cost of one of the ~120 wake evaluations of a 16-aircraft tick.
void BM_FormationDeltaCD(benchmark::State& state) {
  const WakeModel model;
  const std::vector<upwash::aero::FormationMember> leaders(1);
  const std::vector<Eigen::Vector3d> positions = positions_near_optimum(leaders[0].params);
  upwash::aero::FormationMember follower;
  std::size_t i = 0;
  for (auto _ : state) {
    follower.pose.position_m = positions[i];
    const auto coefficients = upwash::aero::formation_coefficients(model, leaders, follower);
    benchmark::DoNotOptimize(coefficients);
    i = (i + 1) % positions.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_FormationDeltaCD);

// The induced velocity at one point (all three components).
void BM_InducedVelocity(benchmark::State& state) {
  const WakeModel model;
  const AircraftParams leader;
  const std::vector<Eigen::Vector3d> positions = positions_near_optimum(leader);
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d velocity = model.velocity_body(leader, positions[i]);
    benchmark::DoNotOptimize(velocity);
    i = (i + 1) % positions.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}
BENCHMARK(BM_InducedVelocity);

}  // namespace

BENCHMARK_MAIN();
