#include "upwash/flight/leader_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace upwash::flight {
namespace {

class StraightPath final : public LeaderPath {
 public:
  StraightPath(double speed_mps, const Eigen::Vector3d& start_m) : speed_mps_(speed_mps), start_m_(start_m) {}
  aero::AircraftPose pose_at(double t_s) const override {
    return {Eigen::Vector3d(start_m_.x() + speed_mps_ * t_s, start_m_.y(), start_m_.z()), 0.0};
  }
  std::string name() const override { return "straight"; }

 private:
  double speed_mps_;
  Eigen::Vector3d start_m_;
};

class MeanderPath final : public LeaderPath {
 public:
  MeanderPath(double speed_mps, const Eigen::Vector3d& start_m, double amplitude_m, double period_s)
      : speed_mps_(speed_mps),
        start_m_(start_m),
        amplitude_m_(amplitude_m),
        omega_rps_(2.0 * std::numbers::pi / period_s) {}
  aero::AircraftPose pose_at(double t_s) const override {
    const double y_m = amplitude_m_ * std::sin(omega_rps_ * t_s);
    const double dy_dt = amplitude_m_ * omega_rps_ * std::cos(omega_rps_ * t_s);
    return {Eigen::Vector3d(start_m_.x() + speed_mps_ * t_s, start_m_.y() + y_m, start_m_.z()),
            std::atan2(dy_dt, speed_mps_)};
  }
  std::string name() const override { return "meander"; }

 private:
  double speed_mps_;
  Eigen::Vector3d start_m_;
  double amplitude_m_, omega_rps_;
};

class TurnPath final : public LeaderPath {
 public:
  TurnPath(double speed_mps, const Eigen::Vector3d& start_m, double rate_rps, double turn_start_s,
           double turn_duration_s)
      : speed_mps_(speed_mps), start_m_(start_m), rate_rps_(rate_rps), t0_s_(turn_start_s), turn_s_(turn_duration_s) {}
  aero::AircraftPose pose_at(double t_s) const override {
    // Closed form, so the pose at any tick is exact (no integration drift): the straight leg up to
    // t0, the arc of radius V / rate, the straight leg on the final heading.
    const double V = speed_mps_;
    const double before_s = std::min(t_s, t0_s_);
    const double turning_s = std::clamp(t_s - t0_s_, 0.0, turn_s_);
    const double after_s = std::max(t_s - t0_s_ - turn_s_, 0.0);
    const double yaw = rate_rps_ * turning_s;
    Eigen::Vector3d p = start_m_ + Eigen::Vector3d(V * before_s, 0.0, 0.0);
    if (rate_rps_ != 0.0)
      p += Eigen::Vector3d(V / rate_rps_ * std::sin(yaw), V / rate_rps_ * (1.0 - std::cos(yaw)), 0.0);
    else
      p.x() += V * turning_s;
    p += V * after_s * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0);
    return {p, yaw};
  }
  std::string name() const override { return "turn"; }

 private:
  double speed_mps_;
  Eigen::Vector3d start_m_;
  double rate_rps_, t0_s_, turn_s_;
};

}  // namespace

std::unique_ptr<LeaderPath> make_turn_path(double speed_mps, const Eigen::Vector3d& start_m, double rate_rps,
                                           double turn_start_s, double turn_duration_s) {
  return std::make_unique<TurnPath>(speed_mps, start_m, rate_rps, turn_start_s, turn_duration_s);
}

std::unique_ptr<LeaderPath> make_straight_path(double speed_mps, const Eigen::Vector3d& start_m) {
  return std::make_unique<StraightPath>(speed_mps, start_m);
}

std::unique_ptr<LeaderPath> make_meander_path(double speed_mps, const Eigen::Vector3d& start_m, double amplitude_m,
                                              double period_s) {
  return std::make_unique<MeanderPath>(speed_mps, start_m, amplitude_m, period_s);
}

AircraftState path_state(const LeaderPath& path, std::uint64_t tick, double dt_s) {
  const double t = static_cast<double>(tick) * dt_s;
  const aero::AircraftPose now = path.pose_at(t);
  return {now, (path.pose_at(t + dt_s).position_m - now.position_m) / dt_s};
}

}  // namespace upwash::flight
