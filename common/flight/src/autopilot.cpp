#include "upwash/flight/autopilot.hpp"

#include <algorithm>

namespace upwash::flight {
namespace {

class IdealAutopilot final : public Autopilot {
 public:
  void reset(const Eigen::Vector3d& position_m) override { position_m_ = position_m; }
  Eigen::Vector3d step(const Eigen::Vector3d& target_m, const Eigen::Vector3d& /*feedforward_mps*/,
                       double /*dt_s*/) override {
    position_m_ = target_m;
    return position_m_;
  }
  Eigen::Vector3d position() const override { return position_m_; }
  std::string name() const override { return "ideal"; }

 private:
  Eigen::Vector3d position_m_ = Eigen::Vector3d::Zero();
};

/// Scales v down to at most `limit` in norm.
Eigen::Vector3d limit_norm(const Eigen::Vector3d& v, double limit) {
  const double n = v.norm();
  return n > limit ? Eigen::Vector3d(v * (limit / n)) : v;
}

class SecondOrderAutopilot final : public Autopilot {
 public:
  explicit SecondOrderAutopilot(const SecondOrderParams& p) : p_(p) {}
  void reset(const Eigen::Vector3d& position_m) override {
    position_m_ = position_m;
    correction_mps_.setZero();
  }
  Eigen::Vector3d step(const Eigen::Vector3d& target_m, const Eigen::Vector3d& feedforward_mps, double dt_s) override {
    // Carry the aircraft along with the formation first, so the target (where it should be at the
    // end of this tick) is compared with where it would be without correction.
    position_m_ += feedforward_mps * dt_s;
    const double wn = p_.natural_freq_rps;
    const Eigen::Vector3d error_m = position_m_ - target_m;
    const Eigen::Vector3d accel =
        limit_norm(-wn * wn * error_m - 2.0 * p_.damping * wn * correction_mps_, p_.accel_limit_mps2);
    correction_mps_ = limit_norm(correction_mps_ + accel * dt_s, p_.rate_limit_mps);  // semi-implicit Euler
    position_m_ += correction_mps_ * dt_s;
    return position_m_;
  }
  Eigen::Vector3d position() const override { return position_m_; }
  std::string name() const override { return "second-order"; }

 private:
  SecondOrderParams p_;
  Eigen::Vector3d position_m_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d correction_mps_ = Eigen::Vector3d::Zero();
};

}  // namespace

std::unique_ptr<Autopilot> make_ideal_autopilot() { return std::make_unique<IdealAutopilot>(); }

std::unique_ptr<Autopilot> make_second_order_autopilot(const SecondOrderParams& params) {
  return std::make_unique<SecondOrderAutopilot>(params);
}

}  // namespace upwash::flight
