// Quadratic peak-seeking ESC (`controller: qls`): a windowed least-squares fit of a local
// quadratic to the measured cost (QuadraticFit) and a trust-region step on it. Built for what the
// paper's controllers do not survive (docs/RESULTS.md, "Robustness"): drag noise of 0.1-10 % of
// the follower's own induced drag per sample, a 1-2 rad/s autopilot, a manoeuvring leader.
#include "dithered_seeker.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace upwash::esc {

// The single place the qls defaults live, each with its reason.
// - Dither 0.08 b at 1.2 (y) and 1.6 rad/s (z), at or below the autopilot's bandwidth, where the
//   paper's 30 rad/s is passed at 0.5 % by a 2 rad/s autopilot: a 2 rad/s autopilot passes 80 %
//   and 67 % of these, a 1 rad/s one 45 % and 31 %, and the rest is made up by commanding more
//   (adapt_amplitude: the aircraft's measured oscillation is what is held at 0.08 b). 2.0 and
//   2.7 rad/s were as good behind the 2 rad/s autopilot but left 7 of 8 runs behind the 1 rad/s
//   one short of the optimum (the command needed would break the rate cap). Two frequencies make
//   H11, H22 and H12 separately observable (one frequency in sin and cos leaves trace(H)
//   unobservable, docs/RESULTS.md). 0.08 b far out because there the gradient is small (~1e-5
//   per m at 3 b, 2e-5 at the paper's start) and the signal is gradient times amplitude; near
//   the optimum the amplitude falls to 0.025 b, where the dither costs saving (1/2 H a^2 with the
//   bowl's curvature: 2-3 % in the robustness study).
// - Window 8 s, refit every 1 s: the window holds about 1.5 periods of the slower dither and
//   8000 samples; a longer window averages more noise but mixes positions further apart along
//   the path (the bowl is quadratic only within ~0.1 b of the optimum).
// - step_max 0.2 b per refit (1.8 m/s): the trust radius' ceiling; from the start region's far
//   corner (3 b, 0.9 b) to the optimum is 2.1 b, about 11 steps. The radius halves whenever the
//   gradient at the new centre points back along the last step (the step went past the minimum
//   along its direction) and grows by 1.5 after a full-length step that did not: a test of the
//   step by the sign of a significant gradient, which a noisy Hessian cannot fool.
// - significance 3: a bowl is used (Newton step to its minimum) only when its smaller curvature is
//   3 standard deviations above zero; a gradient step is taken only when the gradient is 3
//   standard deviations (Mahalanobis) from zero, and its length ramps from 0 at 3 to the trust
//   radius at 6, so a barely significant gradient moves the centre only a little.
QuadraticSeekerParams::QuadraticSeekerParams() {
  dither.amplitude_m = 0.08 * 9.144;
  dither.omega_y_rps = 1.2;
  dither.omega_z_rps = 1.6;
}

namespace {

class QuadraticSeeker final : public detail::DitheredSeeker {
 public:
  QuadraticSeeker(const QuadraticSeekerParams& p, const EnvelopeLimits& env, double dt_s)
      : DitheredSeeker(p.dither, p.gate, env, dt_s), p_(p), fit_(p.fit, dt_s), rate_cap_mps_(env.max_rate_mps) {
    const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
    if (!positive(p.refit_s) || !positive(p.step_max_m) || !positive(p.step_min_m) || p.step_min_m > p.step_max_m ||
        !positive(p.significance) || !positive(p.amplitude_tau_s) || !(p.near_amplitude_m >= 0.0) ||
        !std::isfinite(p.near_amplitude_m) || !(p.near_radius_m >= 0.0) || !std::isfinite(p.near_radius_m) ||
        !positive(p.dither.amplitude_m) || !positive(p.dither.omega_y_rps) || !positive(p.dither.omega_z_rps))
      throw std::invalid_argument(
          "qls ESC: refit_s, step_max_m >= step_min_m, significance and amplitude_tau_s must be > 0, "
          "near_amplitude_m and near_radius_m >= 0, the dither's amplitude and frequencies > 0");
    reset_estimator();
  }
  std::string name() const override { return "qls"; }

 private:
  Vec2 centre_step(const Sample& sample) override {
    fit_.add(sample.t_s, sample.position_m, sample.cost);
    // The dither amplitude follows its target through a first-order lag, so the command never
    // jumps when the mode or the autopilot's measured gain changes.
    const double pull = 1.0 - std::exp(-dt_s() / p_.amplitude_tau_s);
    scale_ += pull * (scale_target_ - scale_);
    if (!have_plan_time_) {
      next_plan_s_ = sample.t_s + p_.refit_s;
      have_plan_time_ = true;
    }
    if (sample.t_s >= next_plan_s_) {
      next_plan_s_ += p_.refit_s;
      plan();
    }
    // Move towards the planned target at the speed that gets there when the next plan is due:
    // a step is a ramp, not a jump, which a 2 rad/s autopilot can follow.
    const Vec2 to_go = target_m_ - centre_m();
    const double n = to_go.norm(), per_tick = speed_mps_ * dt_s();
    return n <= per_tick ? to_go : Vec2(to_go * (per_tick / n));
  }

  /// The dither's command scale that makes the aircraft's own oscillation (measured, not assumed)
  /// the amplitude wanted: an autopilot of 1-2 rad/s passes only part of the dither, and what
  /// the fit sees is the measured motion. Each axis' gain (measured amplitude over commanded) is
  /// bounded to [0.05, 1.5] and the commanded dither's speed to half the envelope's rate cap,
  /// leaving the other half for the centre's steps.
  void adapt_amplitude() {
    const double wanted = near_ ? p_.near_amplitude_m : p_.dither.amplitude_m;
    const Vec2 omega(p_.dither.omega_y_rps, p_.dither.omega_z_rps);
    const Vec2 measured = fit_.oscillation_amplitude_m(omega.x(), omega.y());
    for (int i = 0; i < 2; ++i) {
      const double commanded = scale_[i] * p_.dither.amplitude_m;
      const double gain = fit_.blocks() * p_.fit.block_s >= p_.fit.window_s - p_.fit.block_s && commanded > 0.0
                              ? std::clamp(measured[i] / commanded, 0.05, 1.5)
                              : 1.0;  // until the window is full: the commanded amplitude
      const double cap = 0.5 * rate_cap_mps_ / (omega[i] * p_.dither.amplitude_m);
      scale_target_[i] = std::min(wanted / (gain * p_.dither.amplitude_m), cap);
    }
  }

  void plan() {
    adapt_amplitude();
    const std::optional<QuadraticModel> m = fit_.fit();
    if (!m) return;  // not enough data or no excitation yet: hold
    model_ = *m;
    const Vec2 c = centre_m();
    const Vec2 g = m->gradient_at(c);
    const Eigen::Matrix2d C = m->gradient_covariance_at(c);
    // Mahalanobis length of the gradient; 0 when the covariance is singular and g is not large.
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(C);
    const double z = lu.isInvertible() ? std::sqrt(std::max(0.0, g.dot(lu.solve(g)))) : (g.norm() > 0 ? 1e9 : 0.0);
    const bool gradient_significant = z > p_.significance;

    // Trust radius update from the last step and the gradient where it led.
    if (gradient_significant && last_step_.norm() > 0.0) {
      if (g.dot(last_step_) > 0.0)
        radius_m_ = std::max(0.5 * radius_m_, p_.step_min_m);
      else if (last_step_.norm() >= 0.99 * radius_m_)
        radius_m_ = std::min(1.5 * radius_m_, p_.step_max_m);
    }

    const auto [lambda, lambda_std] = m->least_curvature();
    Vec2 step = Vec2::Zero();
    if (lambda > p_.significance * lambda_std && lambda > 0.0) {
      // A significant bowl: go to its minimum, no further than the trust radius.
      step = m->stationary_point() - c;
      near_ = step.norm() < p_.near_radius_m;
    } else if (gradient_significant) {
      // No trustworthy curvature: a bounded step down the gradient; its length says nothing about
      // the distance to the optimum, so only its direction and significance are used.
      const double ramp = std::min(1.0, (z - p_.significance) / p_.significance);
      step = -g.normalized() * (ramp * radius_m_);
      // Hysteresis: the small dither near the optimum can leave the bowl insignificant for a
      // while; only a clear slope (twice the significance) brings the large dither back.
      if (z > 2.0 * p_.significance) near_ = false;
    }  // neither: hold the centre and the dither mode
    if (!step.allFinite()) step.setZero();
    if (step.norm() > radius_m_) step *= radius_m_ / step.norm();
    last_step_ = step;
    target_m_ = c + step;
    speed_mps_ = step.norm() / p_.refit_s;
  }

  Vec2 dither_scale() const override { return scale_; }

  void reset_estimator() override {
    fit_.reset();
    model_ = QuadraticModel{};
    scale_ = scale_target_ = Vec2::Ones();
    near_ = false;
    have_plan_time_ = false;
    radius_m_ = p_.step_max_m;
    last_step_.setZero();
    target_m_ = centre_m();
    speed_mps_ = 0.0;
  }
  void fill_estimate(Estimate& e) const override {
    e.state << model_.gradient.x(), model_.gradient.y(), model_.hessian(0, 0), model_.hessian(1, 1);
    e.covariance << model_.covariance(0, 0), model_.covariance(1, 1), model_.covariance(2, 2),
        model_.covariance(4, 4);
    e.state_size = 4;
  }
  void add_estimator_counters(SeekerCounters& c) const override { c.rejected_rows += fit_.rejected_samples(); }

  QuadraticSeekerParams p_;
  QuadraticFit fit_;
  QuadraticModel model_;
  double rate_cap_mps_;
  Vec2 scale_ = Vec2::Ones(), scale_target_ = Vec2::Ones();  // dither amplitude factors, y and z
  bool near_ = false;
  bool have_plan_time_ = false;
  double next_plan_s_ = 0.0;
  double radius_m_ = 0.0;
  Vec2 last_step_ = Vec2::Zero();
  Vec2 target_m_ = Vec2::Zero();
  double speed_mps_ = 0.0;
};

}  // namespace

std::unique_ptr<ExtremumSeeker> make_quadratic_seeker(const QuadraticSeekerParams& p, const EnvelopeLimits& env,
                                                      double dt_s) {
  return std::make_unique<QuadraticSeeker>(p, env, dt_s);
}

}  // namespace upwash::esc
