// Bounds are never left (checked on every point the fitness sees), non-finite fitness
// is treated as the worst value and never selected as best, and errors propagate.
#include "test_support.hpp"
#include "upwash/optim/pigeon_inspired.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace upwash::optim::test {
namespace {

struct NamedOptimiser {
  std::string label;
  std::shared_ptr<Optimiser> optimiser;
};

// The paper's four, the baseline, IPIO with the fully literal reading of eq. (29) (raw
// coordinates: weights e^{fit/mean} > 1 throw pigeons far outside the box, the strongest
// test of the clamp) and IPIO with the logistic weight.
std::vector<NamedOptimiser> optimisers_under_test() {
  std::vector<NamedOptimiser> all;
  for (Algorithm a : {Algorithm::GA, Algorithm::PSO, Algorithm::PIO, Algorithm::IPIO, Algorithm::Random})
    all.push_back({std::string(to_string(a)), std::shared_ptr<Optimiser>(make_optimiser(a))});
  IpioParams literal;
  literal.weight = Eq29Weight::IterationPower;
  literal.frame = Eq29Frame::Raw;
  all.push_back({"ipio_literal", std::make_shared<ImprovedPigeonInspired>(literal)});
  IpioParams logistic;
  logistic.weight = Eq29Weight::Logistic;
  all.push_back({"ipio_logistic", std::make_shared<ImprovedPigeonInspired>(logistic)});
  return all;
}

TEST(Bounds, EveryEvaluatedPointIsInsideTheBox) {
  // Asymmetric box with one degenerate dimension (lower == upper).
  const Bounds box{{-3.0, 0.5, 2.0, -1e-3, 7.0}, {1.0, 4.0, 2.0, 1e-3, 70.0}};
  const std::vector<std::pair<std::string, std::function<double(const Point&)>>> fitnesses = {
      {"lower corner",
       [](const Point& x) {
         double s = 0;
         for (double v : x) s += v;
         return s;
       }},
      {"upper corner",
       [](const Point& x) {
         double s = 0;
         for (double v : x) s -= v;
         return s;
       }},
      {"rosenbrock", [](const Point& x) { return rosenbrock(x); }},
  };
  for (const auto& [label, optimiser] : optimisers_under_test()) {
    for (const auto& [fname, f] : fitnesses) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        std::atomic<long> outside{0};
        std::atomic<long> calls{0};
        const Problem problem{box, [&, &fn = f](const Point& x) {
                                ++calls;
                                if (!box.contains(x)) ++outside;
                                return fn(x);
                              }};
        RunSettings settings = table1_settings(seed);
        settings.threads = 2;
        const Result r = optimiser->minimise(problem, settings);
        SCOPED_TRACE(label + " on " + fname + " seed " + std::to_string(seed));
        EXPECT_EQ(outside.load(), 0);
        EXPECT_EQ(calls.load(), r.evaluations);
        EXPECT_TRUE(box.contains(r.best_x));
        for (const auto& g : r.generations)
          for (const auto& p : g.positions) EXPECT_TRUE(box.contains(p));
        EXPECT_EQ(r.best_x[2], 2.0);  // the degenerate dimension never moves
      }
    }
  }
}

TEST(Bounds, OvershootsAreClampedOntoTheBoundNotReflected) {
  // Minimum at the lower corner (1, 1, 1): a step past the bound must land exactly on it,
  // so points on the bound get evaluated and the corner is approached.
  const Problem problem{cube(3, 1.0, 2.0), [](const Point& x) { return x[0] + x[1] + x[2]; }};
  IpioParams literal;
  literal.weight = Eq29Weight::IterationPower;
  literal.frame = Eq29Frame::Raw;
  const std::vector<NamedOptimiser> overshooting = {
      {"pso", std::shared_ptr<Optimiser>(make_optimiser(Algorithm::PSO))},
      {"pio", std::shared_ptr<Optimiser>(make_optimiser(Algorithm::PIO))},
      {"ipio", std::shared_ptr<Optimiser>(make_optimiser(Algorithm::IPIO))},
      {"ipio_literal", std::make_shared<ImprovedPigeonInspired>(literal)},
  };
  for (const auto& [label, optimiser] : overshooting) {
    const Result r = optimiser->minimise(problem, table1_settings(5));
    long on_lower_bound = 0;
    for (const auto& g : r.generations)
      for (const auto& p : g.positions)
        for (double v : p) on_lower_bound += v == 1.0 ? 1 : 0;
    EXPECT_GT(on_lower_bound, 0) << label;
    EXPECT_LT(r.best_f, 3.0 + 0.3) << label;  // random search over 512 points: ~3.3
  }
}

// NaN where x0 > 0.5, +inf where x1 > 0.5, -inf where x2 > 0.5 (all "worst"), else a
// sphere centred in the NaN region's neighbourhood so the optimisers are pulled to it.
double partly_non_finite(const Point& x) {
  if (x[0] > 0.5) return std::numeric_limits<double>::quiet_NaN();
  if (x[1] > 0.5) return std::numeric_limits<double>::infinity();
  if (x[2] > 0.5) return -std::numeric_limits<double>::infinity();
  double s = 0;
  for (double v : x) s += (v - 0.6) * (v - 0.6);
  return s;
}

TEST(NonFiniteFitness, IsNeverSelectedAsBest) {
  const Problem problem{cube(4, -1.0, 1.0), partly_non_finite};
  for (const auto& [label, optimiser] : optimisers_under_test()) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const Result r = optimiser->minimise(problem, table1_settings(seed));
      SCOPED_TRACE(label + " seed " + std::to_string(seed));
      ASSERT_TRUE(std::isfinite(r.best_f));
      EXPECT_TRUE(std::isfinite(partly_non_finite(r.best_x)));
      EXPECT_EQ(partly_non_finite(r.best_x), r.best_f);
      // best_f is the minimum of the finite values ever evaluated, and the history is monotone.
      double lowest = std::numeric_limits<double>::infinity();
      bool saw_non_finite = false;
      for (const auto& g : r.generations)
        for (double f : g.fitness) {
          if (std::isfinite(f))
            lowest = std::min(lowest, f);
          else
            saw_non_finite = true;
        }
      EXPECT_TRUE(saw_non_finite);
      EXPECT_EQ(r.best_f, lowest);
      for (std::size_t t = 1; t < r.best_f_history.size(); ++t) EXPECT_LE(r.best_f_history[t], r.best_f_history[t - 1]);
    }
  }
}

TEST(NonFiniteFitness, AllNonFiniteGivesInfiniteBestAndNoCrash) {
  const Problem problem{cube(3, -1.0, 1.0), [](const Point&) { return std::nan(""); }};
  for (const auto& [label, optimiser] : optimisers_under_test()) {
    const Result r = optimiser->minimise(problem, table1_settings(1));
    SCOPED_TRACE(label);
    EXPECT_TRUE(std::isinf(r.best_f) && r.best_f > 0);
    EXPECT_EQ(r.best_x.size(), 3u);
    EXPECT_TRUE(problem.bounds.contains(r.best_x));
    EXPECT_GT(r.evaluations, 0);
  }
}

TEST(Errors, AnExceptionFromTheFitnessPropagatesAndThePoolShutsDown) {
  const Problem problem{cube(2, -1.0, 1.0), [](const Point& x) -> double {
                          if (x[0] > 0.0) throw std::runtime_error("simulation diverged");
                          return x[0];
                        }};
  RunSettings settings = table1_settings(1);
  settings.threads = 4;
  for (Algorithm a : paper_algorithms())
    EXPECT_THROW((void)make_optimiser(a)->minimise(problem, settings), std::runtime_error) << to_string(a);
}

TEST(Errors, InvalidInputIsRejected) {
  const auto pso = make_optimiser(Algorithm::PSO);
  const auto f = [](const Point& x) { return x[0]; };
  EXPECT_THROW((void)pso->minimise(Problem{Bounds{{}, {}}, f}, table1_settings(1)), std::invalid_argument);
  EXPECT_THROW((void)pso->minimise(Problem{Bounds{{0.0}, {1.0, 2.0}}, f}, table1_settings(1)), std::invalid_argument);
  EXPECT_THROW((void)pso->minimise(Problem{Bounds{{1.0}, {0.0}}, f}, table1_settings(1)), std::invalid_argument);
  EXPECT_THROW(
      (void)pso->minimise(Problem{Bounds{{0.0}, {std::numeric_limits<double>::infinity()}}, f}, table1_settings(1)),
      std::invalid_argument);
  EXPECT_THROW((void)pso->minimise(Problem{cube(1, 0, 1), nullptr}, table1_settings(1)), std::invalid_argument);
  RunSettings bad = table1_settings(1);
  bad.population = 1;
  EXPECT_THROW((void)make_optimiser(Algorithm::GA)->minimise(Problem{cube(1, 0, 1), f}, bad), std::invalid_argument);
  bad = table1_settings(1);
  bad.iterations = -1;
  EXPECT_THROW((void)pso->minimise(Problem{cube(1, 0, 1), f}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace upwash::optim::test
