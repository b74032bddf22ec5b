// The PIO/IPIO operators: eq. (28)'s lambda sequence, the landmark operator's halving and
// weighted centre (eq. (27)), eq. (29)'s weight and the frame it is evaluated in.
#include "test_support.hpp"
#include "upwash/optim/pigeon_inspired.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace upwash::optim::test {
namespace {

TEST(Eq28SineChaos, LambdaSequenceFollowsTheRecurrence) {
  const std::vector<double> lambda = sine_chaos_map_compass_factors(0.4, 0.4, 0.6, 12);
  ASSERT_EQ(lambda.size(), 12u);
  // t = 1: tau = 0.6 - 0.2/12, lambda = tau sin(0.4 pi).
  EXPECT_NEAR(lambda[0], (0.6 - 0.2 / 12.0) * std::sin(0.4 * std::numbers::pi), 1e-15);
  EXPECT_NEAR(lambda[0], 0.5547829, 1e-7);
  double previous = 0.4;
  for (int t = 1; t <= 12; ++t) {
    const double tau = 0.6 - t * (0.6 - 0.4) / 12.0;
    const double expected = tau * std::sin(std::numbers::pi * previous);
    EXPECT_NEAR(lambda[static_cast<std::size_t>(t - 1)], expected, 1e-15) << "t = " << t;
    EXPECT_GT(lambda[static_cast<std::size_t>(t - 1)], 0.0);
    EXPECT_LE(lambda[static_cast<std::size_t>(t - 1)], tau);  // |sin| <= 1
    previous = expected;
  }
  // tau reaches tau_min at t = t_max, so the last factor is 0.4 sin(pi lambda(11)).
  EXPECT_NEAR(lambda[11], 0.4 * std::sin(std::numbers::pi * lambda[10]), 1e-15);
  // Hand-checked values of the sequence.
  EXPECT_NEAR(lambda[1], 0.5582949, 1e-6);
  EXPECT_NEAR(lambda[11], 0.3826437, 1e-6);
  EXPECT_TRUE(sine_chaos_map_compass_factors(0.4, 0.4, 0.6, 0).empty());
}

TEST(LandmarkOperator, HalvesTheFlockEachIteration) {
  for (Algorithm a : {Algorithm::PIO, Algorithm::IPIO}) {
    const Result r = make_optimiser(a)->minimise(Problem{cube(4, -5.0, 10.0), rosenbrock}, table1_settings(7));
    ASSERT_EQ(r.generations.size(), 16u);
    for (int t = 0; t <= 12; ++t) {
      EXPECT_EQ(r.generations[static_cast<std::size_t>(t)].positions.size(), 32u) << t;
      EXPECT_EQ(r.generations[static_cast<std::size_t>(t)].phase, t == 0 ? "initial" : "map_compass");
    }
    EXPECT_EQ(r.generations[13].positions.size(), 16u);
    EXPECT_EQ(r.generations[14].positions.size(), 8u);
    EXPECT_EQ(r.generations[15].positions.size(), 4u);
    EXPECT_EQ(r.generations[15].phase, "landmark");
    EXPECT_EQ(r.evaluations, 32 + 12 * 32 + 16 + 8 + 4);  // 444, honestly fewer than 16 * 32
    EXPECT_EQ(r.best_f_history.size(), 16u);
  }
}

TEST(LandmarkOperator, StopsHalvingAtTheMinimumFlock) {
  EXPECT_EQ(landmark_flock_size(32, 2), 16);
  EXPECT_EQ(landmark_flock_size(5, 2), 2);
  EXPECT_EQ(landmark_flock_size(3, 2), 2);
  EXPECT_EQ(landmark_flock_size(2, 2), 2);
  EXPECT_EQ(landmark_flock_size(1, 2), 1);
  EXPECT_EQ(landmark_flock_size(2, 1), 1);
  PioParams params;
  params.flock.landmark_iterations = 5;
  RunSettings settings = table1_settings(1);
  settings.population = 8;
  settings.iterations = 6;
  const Result r = PigeonInspired(params).minimise(Problem{cube(3, -2, 2), rastrigin}, settings);
  std::vector<std::size_t> sizes;
  for (const auto& g : r.generations) sizes.push_back(g.positions.size());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{8, 8, 4, 2, 2, 2, 2}));
  EXPECT_EQ(r.evaluations, 8 + 8 + 4 + 2 + 2 + 2 + 2);
}

TEST(LandmarkOperator, KeepsTheBetterHalfAndMovesItTowardsTheWeightedCentre) {
  const Result r =
      make_optimiser(Algorithm::PIO)->minimise(Problem{cube(3, -5.0, 10.0), rosenbrock}, table1_settings(11));
  for (std::size_t t = 13; t <= 15; ++t) {
    const auto& before = r.generations[t - 1];
    const auto& after = r.generations[t];
    // The better half of the previous flock, best first (ties by index).
    std::vector<std::size_t> order(before.fitness.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return better_fitness(before.fitness[a], before.fitness[b]);
    });
    std::vector<Point> kept;
    std::vector<double> kept_f;
    for (std::size_t k = 0; k < after.positions.size(); ++k) {
      kept.push_back(before.positions[order[k]]);
      kept_f.push_back(before.fitness[order[k]]);
    }
    const Point centre = landmark_centre(kept, kept_f);
    // Eq. (27b): x_new = x_old + rand (x_c - x_old), rand in [0, 1) per dimension.
    for (std::size_t k = 0; k < kept.size(); ++k)
      for (std::size_t d = 0; d < 3; ++d) {
        const double step = centre[d] - kept[k][d];
        const double moved = after.positions[k][d] - kept[k][d];
        if (std::abs(step) < 1e-12) continue;
        const double fraction = moved / step;
        EXPECT_GE(fraction, -1e-9) << "t " << t << " pigeon " << k;
        EXPECT_LT(fraction, 1.0 + 1e-9) << "t " << t << " pigeon " << k;
      }
  }
}

TEST(LandmarkCentre, IsEq27WithWeightsOneOverFitness) {
  const std::vector<Point> x{{0.0, 0.0}, {1.0, 2.0}, {4.0, -1.0}};
  const std::vector<double> f{1.0, 2.0, 4.0};
  // weights 1, 1/2, 1/4: centre = (0 + 0.5 + 1, 0 + 1 - 0.25) / 1.75
  const Point c = landmark_centre(x, f);
  EXPECT_DOUBLE_EQ(c[0], 1.5 / 1.75);
  EXPECT_DOUBLE_EQ(c[1], 0.75 / 1.75);
  // A non-finite pigeon carries no weight.
  const Point c2 = landmark_centre({{0.0}, {1.0}, {100.0}}, {1.0, 1.0, std::nan("")});
  EXPECT_DOUBLE_EQ(c2[0], 0.5);
  // All non-finite: the plain mean.
  EXPECT_DOUBLE_EQ(landmark_centre({{0.0}, {3.0}}, {std::numeric_limits<double>::infinity(), std::nan("")})[0], 1.5);
  // Non-positive fitness is shifted so the best pigeon dominates (eq. (27)'s 1/fit limit as fit -> 0).
  const Point c3 = landmark_centre({{0.0}, {1.0}}, {-5.0, 5.0});
  EXPECT_NEAR(c3[0], 0.0, 1e-6);
  // Exactly zero fitness: the centre is (numerically) that pigeon.
  EXPECT_NEAR(landmark_centre({{2.0}, {1.0}}, {0.0, 1.0})[0], 2.0, 1e-6);
}

TEST(PositiveFitness, LeavesPositiveValuesAloneAndShiftsOtherwise) {
  EXPECT_EQ(positive_fitness({1.0, 3.0}), (std::vector<double>{1.0, 3.0}));
  const auto shifted = positive_fitness({-2.0, 0.0, std::nan("")});
  EXPECT_GT(shifted[0], 0.0);
  EXPECT_LT(shifted[0], 1e-6);
  EXPECT_NEAR(shifted[1], 2.0, 1e-6);
  EXPECT_TRUE(std::isinf(shifted[2]));
}

TEST(Eq29Weight, DefaultReadingIsTheIterationExponent) {
  // omega = sigma = e^{r} / (1 + e^{-r})^{t-1}, r = fit / mean fit (the printed y read as t).
  EXPECT_EQ(IpioParams{}.weight, Eq29Weight::IterationPower);
  EXPECT_DOUBLE_EQ(eq29_weight(Eq29Weight::IterationPower, 1.0, 1), std::exp(1.0));  // t = 1: e^{r} > 1
  EXPECT_DOUBLE_EQ(eq29_weight(Eq29Weight::IterationPower, 1.0, 4), std::exp(1.0) / std::pow(1.0 + std::exp(-1.0), 3));
  EXPECT_DOUBLE_EQ(eq29_weight(Eq29Weight::IterationPower, 0.0, 5), 1.0 / 16.0);  // good pigeon: 2^{-(t-1)}
  // Decays with t for every r, and a worse pigeon (larger r) always has the larger weight.
  for (double r : {0.1, 0.5, 1.0, 2.0, 5.0}) {
    for (int t = 1; t < 12; ++t)
      EXPECT_LT(eq29_weight(Eq29Weight::IterationPower, r, t + 1), eq29_weight(Eq29Weight::IterationPower, r, t));
    EXPECT_LT(eq29_weight(Eq29Weight::IterationPower, r, 6), eq29_weight(Eq29Weight::IterationPower, r + 0.5, 6));
  }
  // Capped, never inf or NaN, even for a pigeon far worse than the mean.
  EXPECT_EQ(eq29_weight(Eq29Weight::IterationPower, 1e3, 1), kMaxEq29Weight);
  EXPECT_TRUE(std::isfinite(eq29_weight(Eq29Weight::IterationPower, 1e308, 3)));
  EXPECT_LT(eq29_weight(Eq29Weight::IterationPower, 1.0, 2000), 1e-200);  // decays towards the PIO step
}

TEST(Eq29Weight, LogisticAlternativeIsInHalfOne) {
  EXPECT_DOUBLE_EQ(eq29_weight(Eq29Weight::Logistic, 0.0, 1), 0.5);
  EXPECT_DOUBLE_EQ(eq29_weight(Eq29Weight::Logistic, 1.0, 1), 1.0 / (1.0 + std::exp(-1.0)));
  for (double r = 0.0; r <= 20.0; r += 0.25) {
    const double w = eq29_weight(Eq29Weight::Logistic, r, 5);
    EXPECT_GE(w, 0.5);
    EXPECT_LE(w, 1.0);
    EXPECT_EQ(w, eq29_weight(Eq29Weight::Logistic, r, 1));  // independent of the iteration
  }
}

// Why the default weight is not the (0, 1) logistic: with it, eq. (29) only contracts towards
// X_gbest and the flock cannot leave the region where it started. On a linear cost with its
// minimum at a corner of the box, the logistic IPIO does worse than random search at equal
// cost, the default does better.
TEST(Eq29Weight, DefaultExploresBeyondTheFlockTheLogisticDoesNot) {
  const Problem problem{cube(4, 1.0, 2.0), [](const Point& x) { return x[0] + x[1] + x[2] + x[3] - 4.0; }};
  IpioParams logistic;
  logistic.weight = Eq29Weight::Logistic;
  std::vector<double> by_default, by_logistic, by_random;
  for (std::uint64_t seed = 1; seed <= 21; ++seed) {
    const Result r = ImprovedPigeonInspired().minimise(problem, table1_settings(seed));
    by_default.push_back(r.best_f);
    by_logistic.push_back(ImprovedPigeonInspired(logistic).minimise(problem, table1_settings(seed)).best_f);
    by_random.push_back(make_optimiser(Algorithm::Random)->minimise(problem, table1_settings(seed)).best_f);
  }
  for (auto* v : {&by_default, &by_logistic, &by_random}) std::sort(v->begin(), v->end());
  EXPECT_LT(by_default[10], by_random[10]);
  EXPECT_GT(by_logistic[10], by_random[10]);
}

// Eq. (29) as printed mixes absolute positions (omega X, sigma X_gbest): its result depends
// on where the origin is. The default takes the origin at the pigeon's own X(t-1), which makes
// IPIO invariant to translating the problem; in raw coordinates the flock is pulled to the origin.
Result ipio_on_translated_problem(Eq29Frame frame, double shift) {
  IpioParams params;
  params.frame = frame;
  const Problem problem{cube(4, -4.0 + shift, 4.0 + shift), [shift](const Point& x) {
                          double s = 0;
                          for (double v : x) s += (v - shift - 1.0) * (v - shift - 1.0);  // minimum off-centre
                          return s;
                        }};
  return ImprovedPigeonInspired(params).minimise(problem, table1_settings(3));
}

TEST(Eq29Frame, DefaultIsOwnPositionAndTranslationInvariant) {
  EXPECT_EQ(IpioParams{}.frame, Eq29Frame::OwnPosition);
  for (Eq29Frame frame : {Eq29Frame::OwnPosition, Eq29Frame::GlobalBest}) {
    const Result base = ipio_on_translated_problem(frame, 0.0);
    const Result moved = ipio_on_translated_problem(frame, 64.0);
    EXPECT_NEAR(moved.best_f, base.best_f, 1e-6 * (1.0 + base.best_f));
    for (std::size_t d = 0; d < 4; ++d) EXPECT_NEAR(moved.best_x[d] - 64.0, base.best_x[d], 1e-6);
  }
}

TEST(Eq29Frame, RawCoordinatesAreNotTranslationInvariant) {
  // Documents why Raw is not the default: moving the same problem by 64 changes the search.
  const Result base = ipio_on_translated_problem(Eq29Frame::Raw, 0.0);
  const Result moved = ipio_on_translated_problem(Eq29Frame::Raw, 64.0);
  EXPECT_GT(std::abs(moved.best_f - base.best_f), 1e-3 * (1.0 + base.best_f));
}

TEST(Eq29Weight, ALongRunStaysFiniteAndInsideTheBox) {
  // Far past Table 1: omega underflows to 0 for good pigeons and is capped for bad ones.
  RunSettings settings = table1_settings(1);
  settings.population = 4;
  settings.iterations = 1200;
  settings.record_population = false;
  const Result r = ImprovedPigeonInspired().minimise(Problem{cube(2, -1, 1), rastrigin}, settings);
  EXPECT_TRUE(std::isfinite(r.best_f));
  EXPECT_TRUE(cube(2, -1, 1).contains(r.best_x));
}

TEST(Table1Defaults, AreThePapers) {
  const IpioParams ipio;
  EXPECT_EQ(ipio.lambda0, 0.4);
  EXPECT_EQ(ipio.tau_min, 0.4);
  EXPECT_EQ(ipio.tau_max, 0.6);
  EXPECT_EQ(ipio.flock.landmark_iterations, 3);
  EXPECT_EQ(PioParams{}.flock.landmark_iterations, 3);
  const RunSettings settings;
  EXPECT_EQ(settings.population, 32);
  EXPECT_EQ(settings.iterations, 15);
}

}  // namespace
}  // namespace upwash::optim::test
