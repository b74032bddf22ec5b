// The studies run on cost tables instead of the wake model: check, at the study's own table
// spacing, that this changes neither the costs nor the closed loop's figures. Slow under the
// sanitizers (full-resolution tables and full-model runs): ctest label `slow`.
#include "upwash/study/ekf_tuning.hpp"
#include "upwash/study/montecarlo.hpp"

#include <gtest/gtest.h>

using namespace upwash;

TEST(StudyCostModel, TableMatchesTheWakeModelOnBothSides) {
  config::Scenario sc = config::paper_single_scenario();
  config::FollowerSpec right = sc.followers[0];
  right.start_m.y() = -right.start_m.y();
  right.envelope = config::default_envelope(right.start_m, sc.span_m());
  sc.followers.push_back(right);
  const study::StudyContext table(sc, study::CostSource::Table), wake(sc, study::CostSource::WakeModel);
  const double b = sc.span_m(), scale = sc.followers[0].aircraft.own_induced_drag();
  double worst = 0.0;
  for (double y : {0.55, 0.8, 0.9958, 1.2, 2.4, 3.9})  // inside the default envelope (|y| >= 0.5 b)
    for (double z : {-0.9, 0.0, 0.2361, 0.6, 1.4})
      for (std::size_t side : {0u, 1u}) {
        const Eigen::Vector3d p(-3 * b, (side ? -y : y) * b, z * b);
        worst = std::max(worst, std::abs(table.delta_cd(side, p) - wake.delta_cd(side, p)) / scale);
      }
  RecordProperty("worst_error_of_own_induced_drag", std::to_string(worst));
  EXPECT_LT(worst, 1e-4);
}

TEST(StudyCostModel, TunedFiguresOnTheTableMatchTheWakeModel) {
  // The fitness J and the convergence times of the paper's two starts, defaults and a tuned-like
  // point, on the table and on the full model. The tolerances are the closed loop's own
  // sensitivity, not the table's: scaling the model's cost by (1 + 1e-9) already moves J by
  // 1-2 %; measured table-vs-model differences at 0.02 b: J <= 0.9 %, t_converge <= 0.13 s.
  const config::Scenario sc = config::paper_single_scenario();
  const study::TuningProblem table(sc, study::CostSource::Table), wake(sc, study::CostSource::WakeModel);
  const esc::NewtonRaphsonParams nr;
  for (const study::NoiseCovariances& c : {study::NoiseCovariances{nr.filter.q_diag, nr.filter.r_diag},
                                           study::NoiseCovariances{nr.filter.q_diag * 3e-3, {3e-19}}}) {
    const study::TuningEvaluation t = table.evaluate(c), w = wake.evaluate(c);
    EXPECT_NEAR(t.j_sum / w.j_sum, 1.0, 0.05);
    ASSERT_EQ(t.starts.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_TRUE(t.starts[i].converged);
      EXPECT_TRUE(w.starts[i].converged);
      EXPECT_NEAR(t.starts[i].t_converge_s, w.starts[i].t_converge_s, 0.2);
    }
  }
}
