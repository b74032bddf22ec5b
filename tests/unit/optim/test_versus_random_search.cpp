// Each optimiser must beat uniform random search at equal cost: with the paper's
// Table 1 budget (population 32, 15 iterations), over 20 seeds, the median of the
// final best fitness must be lower than random search's median with exactly the
// same number of evaluations (RandomSearch gets Result::evaluations of the run,
// so PIO/IPIO's shrinking landmark flock and GA's reused copies are accounted for).
//
// Functions: Rastrigin on its standard box [-5.12, 5.12]^D (minimum at the box
// centre), the same Rastrigin with its minimum moved to x = 1.5 (so a search that
// is merely drawn to the box centre gets no credit), and Rosenbrock on the
// standard [-5, 10]^D (minimum at x = 1, off-centre). D = 4 and 14.
#include "test_support.hpp"
#include "upwash/optim/random_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>

namespace upwash::optim::test {
namespace {

struct TestFunction {
  const char* name;
  double (*f)(const Point&);
  double lower;
  double upper;
};

const TestFunction kFunctions[] = {
    {"rastrigin", rastrigin, -5.12, 5.12},
    {"shifted_rastrigin", shifted_rastrigin, -5.12, 5.12},
    {"rosenbrock", rosenbrock, -5.0, 10.0},
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

using Case = std::tuple<Algorithm, int /*function index*/, std::size_t /*dimensions*/>;

class VersusRandomSearch : public ::testing::TestWithParam<Case> {};

TEST_P(VersusRandomSearch, MedianFinalBestBeatsRandomSearchAtEqualEvaluations) {
  const auto [algorithm, function_index, dims] = GetParam();
  const TestFunction& fn = kFunctions[function_index];
  const Problem problem{cube(dims, fn.lower, fn.upper), fn.f};
  const auto optimiser = make_optimiser(algorithm);

  std::vector<double> optimiser_best, random_best;
  long evaluations = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    RunSettings settings = table1_settings(seed);
    settings.record_population = false;
    const Result result = optimiser->minimise(problem, settings);
    const Result baseline = RandomSearch({result.evaluations}).minimise(problem, settings);
    ASSERT_EQ(baseline.evaluations, result.evaluations);
    optimiser_best.push_back(result.best_f);
    random_best.push_back(baseline.best_f);
    evaluations += result.evaluations;
  }
  const double m_opt = median(optimiser_best);
  const double m_rand = median(random_best);
  std::printf("[ median  ] %-5s %-18s D=%-2zu evals/run %6.1f  median best %11.4g  random %11.4g  ratio %.3f\n",
              std::string(to_string(algorithm)).c_str(), fn.name, dims, static_cast<double>(evaluations) / 20.0, m_opt,
              m_rand, m_opt / m_rand);
  EXPECT_LT(m_opt, m_rand) << to_string(algorithm) << " on " << fn.name << " D=" << dims;
}

std::string case_name(const ::testing::TestParamInfo<Case>& case_info) {
  const Algorithm algorithm = std::get<0>(case_info.param);
  const int function_index = std::get<1>(case_info.param);
  const std::size_t dims = std::get<2>(case_info.param);
  return std::string(to_string(algorithm)) + "_" + kFunctions[function_index].name + "_" + std::to_string(dims) + "d";
}

INSTANTIATE_TEST_SUITE_P(
    Table1Budget, VersusRandomSearch,
    ::testing::Combine(::testing::Values(Algorithm::GA, Algorithm::PSO, Algorithm::PIO, Algorithm::IPIO),
                       ::testing::Values(0, 1, 2), ::testing::Values(std::size_t{4}, std::size_t{14})),
    case_name);

}  // namespace
}  // namespace upwash::optim::test
