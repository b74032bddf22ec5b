// Classic EKF ESC (paper section 5.3): EKF on the gradient only, centre integrated
// c -= gain * g_hat * dt (gain per second, positions in metres: DESIGN.md 6).
#include "dithered_seeker.hpp"

#include <cmath>
#include <stdexcept>

namespace upwash::esc {

// The single place the classic EKF defaults live. Gain, N, dither, s0 and P0 are the paper's
// (section 5.3: "other parameters identical with those of the proposed ESC"), and so are Q and R:
// the gradient part of the Newton-Raphson defaults (see newton_raphson_esc.cpp for why).
// Q per tick on [g1, g2 per m], R per delayed-difference row [cost^2]. The unmodelled curvature
// term biases g by a few mm of centre offset on steep bowls; a smaller Q_g smooths it.
ClassicEkfParams::ClassicEkfParams() {
  filter.s0 = {0.2624e-4, 0.1368e-4};  // the paper's initial gradient
  filter.q_diag = {1e-9, 1e-9};
  filter.r_diag = {1e-17};
}

namespace {

class ClassicEkfEsc final : public detail::FilteredSeeker<GradientFilter> {
 public:
  ClassicEkfEsc(const ClassicEkfParams& p, const EnvelopeLimits& env, double dt_s)
      : FilteredSeeker(p.dither, p.gate, env, dt_s, p.filter), gain_(p.gain) {
    if (!(p.gain > 0.0) || !std::isfinite(p.gain)) throw std::invalid_argument("classic EKF ESC: gain must be > 0");
  }
  std::string name() const override { return "classic"; }

 private:
  Vec2 centre_step(const Sample& sample) override {
    filter().update(sample.position_m, sample.cost);
    return -gain_ * filter().state() * dt_s();
  }

  double gain_;
};

}  // namespace

std::unique_ptr<ExtremumSeeker> make_classic_ekf(const ClassicEkfParams& p, const EnvelopeLimits& env, double dt_s) {
  return std::make_unique<ClassicEkfEsc>(p, env, dt_s);
}

}  // namespace upwash::esc
