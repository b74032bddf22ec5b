#include "dithered_seeker.hpp"

#include <cmath>
#include <stdexcept>

namespace upwash::esc::detail {

DitheredSeeker::DitheredSeeker(const Dither& dither, const SampleGate& gate, const EnvelopeLimits& env, double dt_s)
    : dither_(dither), gate_(gate), envelope_(env, dt_s), dt_s_(dt_s), centre_m_(envelope_.clamp_static(Vec2::Zero())) {
  if (!std::isfinite(dither.amplitude_m) || dither.amplitude_m < 0.0 || !std::isfinite(dither.omega_y_rps) ||
      !std::isfinite(dither.omega_z_rps))
    throw std::invalid_argument("ExtremumSeeker: dither amplitude and frequencies must be finite, amplitude >= 0");
}

void DitheredSeeker::reset(const Vec2& start_m) {
  centre_m_ = envelope_.clamp_static(start_m);
  envelope_.reset(centre_m_);  // the aircraft is assumed at the start: rate-cap from there
  have_time_ = false;
  t_last_s_ = 0.0;
  reset_estimator();
}

Vec2 DitheredSeeker::step(const Sample& sample) {
  if (gate_.accepts(sample, envelope_.limits())) {
    t_last_s_ = sample.t_s;
    have_time_ = true;
    const Vec2 delta = centre_step(sample);
    if (delta.allFinite()) {
      // Anti-windup: the centre stays in the static region and moves no faster than a command
      // may, so it can never run ahead of where the aircraft can follow (with the rate cap of the
      // envelope, an unlimited integrator would overshoot by metres once the cap binds).
      const Vec2 wanted = envelope_.clamp_static(centre_m_ + delta);
      const Vec2 move = wanted - centre_m_;
      const double n = move.norm(), max_step = envelope_.max_step_m();
      centre_m_ = envelope_.clamp_static(n > max_step ? Vec2(centre_m_ + move * (max_step / n)) : wanted);
    } else {
      ++dropped_steps_;
    }
  } else {
    ++skipped_samples_;
    if (have_time_) t_last_s_ += dt_s_;  // keep the dither running on the controller's own clock
  }
  const double t_next_s = have_time_ ? t_last_s_ + dt_s_ : 0.0;
  return envelope_.apply(centre_m_ + dither_scale().cwiseProduct(dither_.at(t_next_s)));
}

Estimate DitheredSeeker::estimate() const {
  Estimate e;
  e.centre_m = centre_m_;
  fill_estimate(e);
  return e;
}

SeekerCounters DitheredSeeker::counters() const {
  SeekerCounters c;
  c.skipped_samples = skipped_samples_;
  c.rejected_updates = dropped_steps_;
  c.envelope_clamped = envelope_.clamped_count();
  c.envelope_rejected = envelope_.rejected_count();
  add_estimator_counters(c);
  return c;
}

}  // namespace upwash::esc::detail
