#include "upwash/study/montecarlo.hpp"

#include <gtest/gtest.h>

using namespace upwash;

namespace {

const double kSpan = 9.144;

/// The paper's three-UAV formation as deploy/scenarios/paper-3uav.yaml says it.
config::Scenario paper_3uav() { return config::load_scenario(std::string(UPWASH_SCENARIO_DIR) + "/paper-3uav.yaml"); }

study::MonteCarloSettings quick_settings(int runs) {
  study::MonteCarloSettings s;
  s.runs = runs;
  s.seed = 9;
  s.table_step_b = 0.1;  // coarse: these tests check the bookkeeping, not the aerodynamics
  return s;
}

}  // namespace

TEST(MonteCarlo, ABiggerFormationDrawsAroundEachNominalSlot) {
  const config::Scenario paper = paper_3uav();
  const config::Scenario v5 = config::load_scenario(std::string(UPWASH_SCENARIO_DIR) + "/v5.yaml");
  EXPECT_TRUE(study::behind_one_leader(paper));
  EXPECT_FALSE(study::behind_one_leader(v5));
  study::StartRegion region;
  region.around_start_b = 0.3;
  for (int i = 0; i < 50; ++i) {
    const std::vector<Eigen::Vector3d> starts = study::monte_carlo_starts(v5, region, 4, i);
    ASSERT_EQ(starts.size(), v5.followers.size());
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const Eigen::Vector3d d = starts[k] - v5.followers[k].start_m;
      EXPECT_EQ(d.x(), 0.0);
      EXPECT_LE(std::abs(d.y()), 0.3 * kSpan);
      EXPECT_LE(std::abs(d.z()), 0.3 * kSpan);
    }
  }
  // The cost table holds the first leader's wake only: refused for a chain.
  study::MonteCarloSettings s = quick_settings(1);
  s.region = region;
  EXPECT_THROW(study::run_monte_carlo(v5, s), std::invalid_argument);
  // A region whose draws break the load-time checks is refused before any run flies.
  s.source = study::CostSource::WakeModel;
  s.region.around_start_b = 3.0;
  s.runs = 20;
  EXPECT_THROW(study::run_monte_carlo(v5, s), std::invalid_argument);
}

TEST(MonteCarlo, StartsAreDrawnInTheRegionOnEachFollowersSide) {
  const config::Scenario sc = paper_3uav();
  ASSERT_EQ(sc.followers.size(), 2u);
  const study::StartRegion region;
  std::vector<Eigen::Vector3d> previous;
  for (int i = 0; i < 50; ++i) {
    const std::vector<Eigen::Vector3d> starts = study::monte_carlo_starts(sc, region, 4, i);
    ASSERT_EQ(starts.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      const Eigen::Vector3d& p = starts[k];
      EXPECT_DOUBLE_EQ(p.x(), sc.followers[k].start_m.x());
      EXPECT_EQ(p.y() > 0, sc.followers[k].start_m.y() > 0) << "a follower keeps its side";
      EXPECT_GE(std::abs(p.y()), region.y_abs_min_b * kSpan);
      EXPECT_LE(std::abs(p.y()), region.y_abs_max_b * kSpan);
      EXPECT_GE(p.z(), region.z_min_b * kSpan);
      EXPECT_LE(p.z(), region.z_max_b * kSpan);
      EXPECT_EQ(study::envelope_excess_m(sc.followers[k].envelope, p), 0.0)
          << "the default region is inside the envelope";
    }
    EXPECT_EQ(starts, study::monte_carlo_starts(sc, region, 4, i)) << "run i's starts depend on (seed, i) only";
    EXPECT_NE(starts, study::monte_carlo_starts(sc, region, 5, i));
    if (!previous.empty()) {
      EXPECT_NE(starts, previous);
    }
    previous = starts;
  }
}

TEST(MonteCarlo, EnvelopeExcessMeasuresBoxAndSeparation) {
  esc::EnvelopeLimits e;
  e.y_min_m = 2.0;
  e.y_max_m = 30.0;
  e.z_min_m = -5.0;
  e.z_max_m = 10.0;
  e.min_separation_m = 9.0;
  EXPECT_EQ(study::envelope_excess_m(e, {-27.0, 9.0, 2.0}), 0.0);
  EXPECT_NEAR(study::envelope_excess_m(e, {-27.0, 1.5, 2.0}), 0.5, 1e-12);   // left of the box
  EXPECT_NEAR(study::envelope_excess_m(e, {-27.0, 9.0, 12.0}), 2.0, 1e-12);  // above it
  EXPECT_NEAR(study::envelope_excess_m(e, {-4.0, 3.0, 0.0}), 4.0, 1e-12);    // 5 m from the leader, 9 m required
  EXPECT_TRUE(std::isinf(study::envelope_excess_m(e, {-27.0, std::nan(""), 0.0})));
}

TEST(MonteCarlo, APlantedEnvelopeViolationIsCounted) {
  // Envelopes that end at |y| = 1.2b: every start drawn in |y| in [1.5b, 3b] lies outside, so
  // every run must count, and the first tick already violates.
  config::Scenario sc = paper_3uav();
  sc.duration_s = 0.5;
  for (config::FollowerSpec& f : sc.followers) {
    if (f.start_m.y() > 0)
      f.envelope.y_max_m = 1.2 * kSpan;
    else
      f.envelope.y_min_m = -1.2 * kSpan;
  }
  const study::MonteCarloResult r = study::run_monte_carlo(sc, quick_settings(3));
  EXPECT_EQ(r.summary.runs, 3);
  EXPECT_EQ(r.summary.envelope_violations, 3);
  for (const study::MonteCarloRun& run : r.runs)
    for (const study::MonteCarloFollower& f : run.followers) {
      EXPECT_GE(f.envelope_violation_ticks, 1u);
      EXPECT_GT(f.worst_violation_m, 0.25 * kSpan);
    }
}

TEST(MonteCarlo, ThePaperFormationConvergesInsideItsEnvelope) {
  const config::Scenario sc = paper_3uav();
  study::MonteCarloSettings s = quick_settings(3);
  s.path_every_ticks = 1000;
  const study::MonteCarloResult r = study::run_monte_carlo(sc, s);
  EXPECT_EQ(r.summary.envelope_violations, 0);
  EXPECT_EQ(r.summary.converged, 3);
  EXPECT_EQ(r.summary.follower_runs, 6);
  EXPECT_GT(r.summary.t_converge_s.p50, 1.0);
  EXPECT_LT(r.summary.t_converge_s.max, sc.duration_s);
  EXPECT_LT(r.summary.final_error_b.max, sc.converge_radius_b);
  ASSERT_EQ(r.optima.size(), 2u);
  EXPECT_NEAR(r.optima[0].y_m, -r.optima[1].y_m, 1e-6 * kSpan) << "mirror-symmetric optima";
  for (const study::MonteCarloRun& run : r.runs)
    for (const study::MonteCarloFollower& f : run.followers) {
      EXPECT_EQ(f.path_b.size(), 20u);  // every 1000 ticks of 20 000
      EXPECT_NEAR(f.path_b.front().x(), f.start_b.x(), 1e-12);
    }
}

TEST(MonteCarlo, SameSeedSameResultWhateverTheThreadCount) {
  config::Scenario sc = paper_3uav();
  sc.duration_s = 2.0;
  study::MonteCarloSettings s = quick_settings(5);
  s.threads = 1;
  const study::MonteCarloResult one = study::run_monte_carlo(sc, s);
  s.threads = 3;
  int progress_calls = 0;
  s.progress = [&](int done, int total) {
    EXPECT_EQ(total, 5);
    EXPECT_GE(done, 1);
    ++progress_calls;
  };
  const study::MonteCarloResult three = study::run_monte_carlo(sc, s);
  EXPECT_EQ(progress_calls, 5);
  ASSERT_EQ(one.runs.size(), three.runs.size());
  for (std::size_t i = 0; i < one.runs.size(); ++i)
    for (std::size_t k = 0; k < one.runs[i].followers.size(); ++k) {
      EXPECT_EQ(one.runs[i].followers[k].start_b, three.runs[i].followers[k].start_b);
      EXPECT_EQ(one.runs[i].followers[k].final_b, three.runs[i].followers[k].final_b);
    }
}

TEST(MonteCarlo, RefusesATableWhenOneFollowerFliesInAnothersWake) {
  config::Scenario sc = paper_3uav();
  sc.followers[1].start_m.x() = -6.0 * kSpan;
  sc.followers[1].envelope.x_m = -6.0 * kSpan;
  EXPECT_THROW(study::run_monte_carlo(sc, quick_settings(1)), std::invalid_argument);
  EXPECT_THROW(study::run_monte_carlo(sc, quick_settings(0)), std::invalid_argument);
}

TEST(MonteCarlo, SlicesCoverEveryRunOnceInContiguousBlocks) {
  for (int runs = 1; runs <= 40; ++runs)
    for (int parts = 1; parts <= runs; ++parts) {
      int next = 0;
      for (int part = 1; part <= parts; ++part) {
        const study::RunRange r = study::slice_runs(runs, part, parts);
        EXPECT_EQ(r.first, next) << runs << " runs, part " << part << "/" << parts;
        EXPECT_GE(r.size(), runs / parts);
        EXPECT_LE(r.size(), runs / parts + 1);
        next = r.end;
      }
      EXPECT_EQ(next, runs);
    }
  EXPECT_EQ(study::slice_runs(10000, 7, 7).end, 10000);
  EXPECT_THROW(study::slice_runs(7, 0, 3), std::invalid_argument);
  EXPECT_THROW(study::slice_runs(7, 4, 3), std::invalid_argument);
  EXPECT_THROW(study::slice_runs(7, 1, 0), std::invalid_argument);
  EXPECT_THROW(study::slice_runs(7, 1, 8), std::invalid_argument) << "a part without runs";
}

TEST(MonteCarlo, ASliceFliesTheSameRunsAsTheWholeStudy) {
  config::Scenario sc = paper_3uav();
  sc.duration_s = 1.0;
  study::MonteCarloSettings s = quick_settings(7);
  const study::MonteCarloResult whole = study::run_monte_carlo(sc, s);
  std::vector<study::MonteCarloRun> merged;
  s.parts = 3;
  for (s.part = 1; s.part <= 3; ++s.part) {
    int progress_total = 0;
    s.progress = [&](int, int total) { progress_total = total; };
    const study::MonteCarloResult slice = study::run_monte_carlo(sc, s);
    EXPECT_EQ(progress_total, study::slice_runs(7, s.part, 3).size());
    merged.insert(merged.end(), slice.runs.begin(), slice.runs.end());
  }
  ASSERT_EQ(merged.size(), whole.runs.size());
  for (std::size_t i = 0; i < merged.size(); ++i) {
    EXPECT_EQ(merged[i].index, whole.runs[i].index);
    for (std::size_t k = 0; k < merged[i].followers.size(); ++k) {
      EXPECT_EQ(merged[i].followers[k].start_b, whole.runs[i].followers[k].start_b);
      EXPECT_EQ(merged[i].followers[k].final_b, whole.runs[i].followers[k].final_b);
      EXPECT_EQ(merged[i].followers[k].final_error_b, whole.runs[i].followers[k].final_error_b);
    }
  }
  EXPECT_EQ(study::summarise(merged).final_error_b.p90, whole.summary.final_error_b.p90);
}
