#include "upwash/study/ekf_tuning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace upwash;

namespace {

/// A cheap tuning problem: one start near the optimum that the default ESC reaches in ~2-3 s, a
/// 5 s run, and a coarse table (the tests check the logic, not the numbers of the study).
study::TuningProblem small_problem(study::CostSource source = study::CostSource::Table) {
  config::Scenario sc = config::paper_single_scenario();
  sc.duration_s = 5.0;
  study::TuningFitnessSettings fitness;
  fitness.starts_b = {{1.5, 0.4}};
  fitness.table_step_b = 0.1;
  return study::TuningProblem(sc, source, fitness);
}

study::NoiseCovariances project_defaults() {
  const esc::NewtonRaphsonParams nr;
  return {nr.filter.q_diag, nr.filter.r_diag};
}

}  // namespace

TEST(TuningSpace, FourteenLog10DimensionsWithThePaperWidths) {
  const study::TuningSpace space = study::TuningSpace::centred_on(esc::NewtonRaphsonParams{});
  ASSERT_EQ(space.dimensions(), 14u);
  const optim::Bounds b = space.bounds();
  ASSERT_EQ(b.dimensions(), 14u);
  for (std::size_t d = 0; d < 4; ++d) EXPECT_DOUBLE_EQ(b.upper[d] - b.lower[d], 5.0) << "Q spans 5 decades";
  for (std::size_t d = 4; d < 14; ++d) EXPECT_DOUBLE_EQ(b.upper[d] - b.lower[d], 3.0) << "R spans 3 decades";
  // Centred on the project's working defaults.
  const study::NoiseCovariances centre = space.decode([&] {
    optim::Point x;
    for (std::size_t d = 0; d < 14; ++d) x.push_back(0.5 * (b.lower[d] + b.upper[d]));
    return x;
  }());
  const study::NoiseCovariances defaults = project_defaults();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(centre.q_diag[i] / defaults.q_diag[i], 1.0, 1e-12);
  for (double r : centre.r_diag) EXPECT_NEAR(r / defaults.r_diag[0], 1.0, 1e-12);
  EXPECT_EQ(space.dimension_names().front(), "q_g1");
  EXPECT_EQ(space.dimension_names().back(), "r_10");
}

TEST(TuningSpace, EncodeAndDecodeRoundTrip) {
  const study::TuningSpace space;
  const optim::Bounds b = space.bounds();
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200; ++k) {
    optim::Point x;
    for (std::size_t d = 0; d < space.dimensions(); ++d)
      x.push_back(std::uniform_real_distribution<double>(b.lower[d], b.upper[d])(rng));
    const study::NoiseCovariances c = space.decode(x);
    ASSERT_EQ(c.r_diag.size(), 10u);
    const optim::Point back = space.encode(c);
    ASSERT_EQ(back.size(), x.size());
    for (std::size_t d = 0; d < x.size(); ++d) EXPECT_NEAR(back[d], x[d], 1e-12);
  }
  // One R for every row is spread over the N coordinates.
  const optim::Point x = space.encode(project_defaults());
  for (std::size_t d = 4; d < x.size(); ++d) EXPECT_DOUBLE_EQ(x[d], -17.0);
  EXPECT_THROW((void)space.decode(optim::Point(13, 0.0)), std::invalid_argument);
  EXPECT_THROW((void)space.encode({Eigen::Vector4d::Ones(), {1.0, 2.0}}), std::invalid_argument);
  EXPECT_THROW((void)space.encode({Eigen::Vector4d(1, 1, 0, 1), {1.0}}), std::invalid_argument);
}

TEST(TuningProblem, FitnessIsJWhenEveryStartConverges) {
  const study::TuningProblem problem = small_problem();
  const study::TuningEvaluation e = problem.evaluate(project_defaults());
  ASSERT_EQ(e.starts.size(), 1u);
  EXPECT_TRUE(e.starts[0].converged) << "final error " << e.starts[0].final_error_b << " b";
  EXPECT_EQ(e.penalised_starts, 0);
  EXPECT_GT(e.j_sum, 0.0);
  EXPECT_DOUBLE_EQ(e.fitness, e.j_sum);
  // The default penalty is the J of a filter that never leaves P0: w . diag(P0) * duration.
  EXPECT_DOUBLE_EQ(problem.penalty(), 202.0 * 1e-6 * 5.0);
  EXPECT_LT(e.j_sum, 0.01 * problem.penalty());
}

TEST(TuningProblem, AStartThatDoesNotConvergeIsPenalised) {
  const study::TuningProblem problem = small_problem();
  // Q 1e12 times below the default: P, and so J, stays small, but the filter cannot follow the
  // gradient as the aircraft moves and the follower stops short of the optimum.
  const study::NoiseCovariances defaults = project_defaults();
  const study::TuningEvaluation e = problem.evaluate({defaults.q_diag * 1e-12, defaults.r_diag});
  ASSERT_EQ(e.starts.size(), 1u);
  EXPECT_FALSE(e.starts[0].converged);
  EXPECT_EQ(e.penalised_starts, 1);
  EXPECT_DOUBLE_EQ(e.fitness, e.j_sum + problem.penalty());
  // ... and its smaller J alone would have ranked it above the converging defaults.
  EXPECT_LT(e.j_sum, problem.evaluate(defaults).j_sum);
  EXPECT_GT(e.fitness, problem.evaluate(defaults).fitness);
}

TEST(TuningProblem, BothStartsAreFlownAndSummed) {
  config::Scenario sc = config::paper_single_scenario();
  sc.duration_s = 1.0;
  study::TuningFitnessSettings fitness;
  fitness.table_step_b = 0.1;
  const study::TuningProblem problem(sc, study::CostSource::Table, fitness);
  ASSERT_EQ(problem.scenario().followers.size(), 2u);
  const double b = sc.span_m();
  EXPECT_NEAR(problem.scenario().followers[0].start_m.y(), 2.4 * b, 1e-12);
  EXPECT_NEAR(problem.scenario().followers[1].start_m.z(), 0.7 * b, 1e-12);
  const study::TuningEvaluation e = problem.evaluate(project_defaults());
  ASSERT_EQ(e.starts.size(), 2u);
  EXPECT_DOUBLE_EQ(e.j_sum, e.starts[0].j + e.starts[1].j);
  EXPECT_NE(e.starts[0].j, e.starts[1].j);
}

TEST(TuningProblem, SamePointSameFitnessOnAnyThread) {
  const study::TuningProblem problem = small_problem();
  const optim::Point x = problem.space().encode({Eigen::Vector4d(3e-10, 2e-9, 1e-14, 5e-13), {3e-18}});
  const double here = problem.fitness(x);
  double there = 0.0;
  std::thread([&] { there = problem.fitness(x); }).join();
  EXPECT_EQ(here, there);
}

TEST(RunTuning, SameSeedSameResultWhateverTheThreadCount) {
  const study::TuningProblem problem = small_problem();
  study::TuningRunSettings s;
  s.algorithm = optim::Algorithm::IPIO;
  s.repeats = 2;
  s.seed = 5;
  s.population = 6;
  s.iterations = 2;
  s.threads = 1;
  const study::TuningStudy one = study::run_tuning(problem, s);
  s.threads = 3;
  const study::TuningStudy three = study::run_tuning(problem, s);
  ASSERT_EQ(one.repeats.size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    EXPECT_EQ(one.repeats[r].seed, 5u + r);
    EXPECT_EQ(one.repeats[r].result.best_f_history, three.repeats[r].result.best_f_history);
    EXPECT_EQ(one.repeats[r].result.best_x, three.repeats[r].result.best_x);
  }
  EXPECT_NE(one.repeats[0].result.best_x, one.repeats[1].result.best_x) << "repeats use different seeds";
}

TEST(RunTuning, ATinyBudgetImprovesOnTheInitialPopulation) {
  const study::TuningProblem problem = small_problem();
  for (const optim::Algorithm a : {optim::Algorithm::IPIO, optim::Algorithm::PSO}) {
    study::TuningRunSettings s;
    s.algorithm = a;
    s.repeats = 1;
    s.seed = 3;
    s.population = 8;
    s.iterations = 4;
    int last_done = 0, calls = 0;
    s.progress = [&](int done, int total) {
      EXPECT_EQ(total, 5);
      EXPECT_GT(done, last_done);
      last_done = done;
      ++calls;
    };
    const study::TuningStudy study = study::run_tuning(problem, s);
    const std::vector<double>& h = study.best().result.best_f_history;
    ASSERT_EQ(h.size(), 5u);
    EXPECT_LT(h.back(), h.front()) << study.algorithm << ": no improvement on the initial population";
    EXPECT_EQ(calls, 5);
    EXPECT_DOUBLE_EQ(problem.fitness(study.best().result.best_x), study.best().result.best_f);
  }
}

TEST(BoundContacts, FlagsCoordinatesOnTheBounds) {
  const optim::Bounds b{{0.0, 0.0, 0.0}, {10.0, 10.0, 10.0}};
  EXPECT_EQ(study::bound_contacts(b, {0.05, 5.0, 9.95}), (std::vector<int>{-1, 0, 1}));
  EXPECT_EQ(study::bound_contacts(b, {0.2, 5.0, 9.8}), (std::vector<int>{0, 0, 0}));
}

TEST(StudyStatistics, QuantilesInterpolateLikeNumpy) {
  const std::vector<double> v{4.0, 1.0, 3.0, 2.0};
  EXPECT_DOUBLE_EQ(study::quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(study::quantile(v, 0.9), 3.7);
  EXPECT_DOUBLE_EQ(study::quantile(v, 1.0), 4.0);
  const study::Spread s = study::spread_of(v);
  EXPECT_DOUBLE_EQ(s.best, 1.0);
  EXPECT_DOUBLE_EQ(s.p25, 1.75);
  EXPECT_DOUBLE_EQ(s.worst, 4.0);
  EXPECT_DOUBLE_EQ(s.iqr(), 1.5);
  EXPECT_TRUE(std::isnan(study::quantile({}, 0.5)));
}
