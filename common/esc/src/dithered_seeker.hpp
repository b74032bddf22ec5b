// What the three controllers share: the sample gate, time keeping, the centre with its
// anti-windup, the dither and the safety envelope. Each controller only says how its centre moves.
#pragma once

#include "upwash/esc/extremum_seeker.hpp"

namespace upwash::esc::detail {

class DitheredSeeker : public ExtremumSeeker {
 public:
  void reset(const Vec2& start_m) final;
  Vec2 step(const Sample& sample) final;
  Estimate estimate() const final;
  SeekerCounters counters() const final;

 protected:
  DitheredSeeker(const Dither& dither, const SampleGate& gate, const EnvelopeLimits& env, double dt_s);

  /// The centre displacement this accepted sample asks for [m] (non-finite: dropped and counted).
  virtual Vec2 centre_step(const Sample& sample) = 0;
  /// Back to the initial estimator state.
  virtual void reset_estimator() = 0;
  /// Fill state, covariance and state_size (the centre is filled in by the caller).
  virtual void fill_estimate(Estimate& e) const = 0;
  /// The estimator's own counts of dropped rows and updates.
  virtual void add_estimator_counters(SeekerCounters& c) const = 0;

  /// The dither's amplitude factors in y and z at the next command (1: the Dither as given).
  virtual Vec2 dither_scale() const { return Vec2::Ones(); }
  /// The centre as it stands [m].
  const Vec2& centre_m() const { return centre_m_; }

  double dt_s() const { return dt_s_; }
  const Dither& dither() const { return dither_; }

 private:
  Dither dither_;
  SampleGate gate_;
  SafetyEnvelope envelope_;
  double dt_s_;
  Vec2 centre_m_ = Vec2::Zero();
  double t_last_s_ = 0.0;  // time of the last accepted sample
  bool have_time_ = false;
  std::uint64_t skipped_samples_ = 0, dropped_steps_ = 0;
};

/// A dithered seeker whose centre step reads a DifferenceKalmanFilter (Newton-Raphson, classic):
/// the filter's reset, estimate and counters, written once.
template <class Filter>
class FilteredSeeker : public DitheredSeeker {
 protected:
  /// Validates `filter` (std::invalid_argument) after the dither and the envelope.
  FilteredSeeker(const Dither& dither, const SampleGate& gate, const EnvelopeLimits& env, double dt_s,
                 const typename Filter::Config& filter)
      : DitheredSeeker(dither, gate, env, dt_s), filter_(filter) {}

  Filter& filter() { return filter_; }
  const Filter& filter() const { return filter_; }

  void reset_estimator() override { filter_.reset(); }
  void fill_estimate(Estimate& e) const override {
    e.state = Eigen::Vector4d::Zero();
    e.state.head<Filter::kSize>() = filter_.state();
    e.covariance = Eigen::Vector4d::Zero();
    e.covariance.head<Filter::kSize>() = filter_.covariance().diagonal();
    e.state_size = Filter::kSize;
  }
  void add_estimator_counters(SeekerCounters& c) const override {
    c.skipped_samples += filter_.skipped_samples();
    c.rejected_rows += filter_.rejected_rows();
    c.rejected_updates += filter_.rejected_updates();
  }

 private:
  Filter filter_;
};

}  // namespace upwash::esc::detail
