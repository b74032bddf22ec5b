// Newton-Raphson ESC (paper section 3, eqs. (10), (11), (12), (13), (14), (15)): EKF on s = [g1, g2, H11, H22],
// centre c_{k+1} = c_k - gamma H^-1 g with a guarded diagonal H.
#include "dithered_seeker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace upwash::esc {

// The single place the Newton-Raphson defaults live. gamma, N, dither, s0 and P0 are the paper's
// (section 5.2). The paper gives no tuned Q and R (IPIO tunes them), so these are ours, chosen on
// noise-free quadratic bowls in metres at dt = 1 ms (tests/unit/esc); retune on the wake model
// and for the sensor noise actually flown.
// - R = 1e-17 per delayed-difference row [cost^2] (a sensor noise of ~2e-9 in Delta C_D): the
//   measurement is trusted. The curvature term of a row is tiny (1/2 H d^2 ~ 1e-9 for the
//   paper's 27 mm dither) and the information on H grows like 1/R: at R = 1e-16 H takes ~10x
//   longer to learn at a fixed centre.
// - Q_g = 1e-9 per tick [(1/m)^2]: with an identity transition the filter does not know that the
//   gradient at the current point moves with the point (by H dx per tick). Letting g follow
//   freely is what makes H identifiable; a lagging g leaks into H (Q_g/R 100x smaller leaves H11
//   ~40 % off after 10 s at a fixed centre).
// - Q_H = 1e-13 per tick [(1/m^2)^2]: small, yet lets H drift where the wake's curvature changes
//   sign along the path.
// With these, every test bowl converges at the rate gamma of an exact Newton step. Only the
// ratios Q/R steer the closed loop; their level also scales P and so the fitness J (eq. (30)).
NewtonRaphsonParams::NewtonRaphsonParams() {
  filter.s0 = {0.2624e-4, 0.1368e-4, -0.0342e-4, 0.0327e-4};  // the paper's initial state
  filter.q_diag = {1e-9, 1e-9, 1e-13, 1e-13};
  filter.r_diag = {1e-17};
}

Vec2 newton_raphson_step(const Vec2& g, const Vec2& h_diag_per_m2, double gamma, HessianGuard guard,
                         double floor_per_m2) {
  Vec2 step;
  for (int i = 0; i < 2; ++i) {
    const double h = h_diag_per_m2[i];
    const double magnitude = std::max(std::abs(h), floor_per_m2);
    // SaddleFree divides by |H_ii|: where the curvature estimate is negative (the paper's own
    // start (2.4b, 0.6b) has H11 < 0) the raw Newton step points uphill, towards the stationary
    // point that is a maximum, and the aircraft walks away from the optimum. With |H_ii| the step
    // is always against the gradient; near a minimum (H_ii > 0) it is the plain Newton step.
    // The floor bounds the step where an estimate crosses zero.
    const double divisor = (guard == HessianGuard::SaddleFree || h >= 0.0) ? magnitude : -magnitude;
    step[i] = -gamma * g[i] / divisor;
  }
  return step;
}

namespace {

class NewtonRaphsonEsc final : public detail::FilteredSeeker<NewtonRaphsonFilter> {
 public:
  NewtonRaphsonEsc(const NewtonRaphsonParams& p, const EnvelopeLimits& env, double dt_s)
      : FilteredSeeker(p.dither, p.gate, env, dt_s, p.filter), params_(p) {
    if (!(p.gamma > 0.0) || !std::isfinite(p.gamma))
      throw std::invalid_argument("Newton-Raphson ESC: gamma must be > 0");
    if (!(p.hessian_floor_per_m2 > 0.0) || !std::isfinite(p.hessian_floor_per_m2))
      throw std::invalid_argument("Newton-Raphson ESC: hessian_floor_per_m2 must be > 0");
  }
  std::string name() const override { return "nr"; }

 private:
  Vec2 centre_step(const Sample& sample) override {
    filter().update(sample.position_m, sample.cost);
    const auto& s = filter().state();
    return newton_raphson_step(s.head<2>(), s.tail<2>(), params_.gamma, params_.guard, params_.hessian_floor_per_m2);
  }
  NewtonRaphsonParams params_;
};

}  // namespace

std::unique_ptr<ExtremumSeeker> make_newton_raphson(const NewtonRaphsonParams& p, const EnvelopeLimits& env,
                                                    double dt_s) {
  return std::make_unique<NewtonRaphsonEsc>(p, env, dt_s);
}

}  // namespace upwash::esc
