#include "upwash/flight/leader_path.hpp"

#include <cmath>
#include <numbers>

namespace upwash::flight {
namespace {

class StraightPath final : public LeaderPath {
 public:
  StraightPath(double speed_mps, double altitude_m) : speed_mps_(speed_mps), altitude_m_(altitude_m) {}
  aero::AircraftPose pose_at(double t_s) const override {
    return {Eigen::Vector3d(speed_mps_ * t_s, 0.0, altitude_m_), 0.0};
  }
  std::string name() const override { return "straight"; }

 private:
  double speed_mps_, altitude_m_;
};

class MeanderPath final : public LeaderPath {
 public:
  MeanderPath(double speed_mps, double altitude_m, double amplitude_m, double period_s)
      : speed_mps_(speed_mps),
        altitude_m_(altitude_m),
        amplitude_m_(amplitude_m),
        omega_rps_(2.0 * std::numbers::pi / period_s) {}
  aero::AircraftPose pose_at(double t_s) const override {
    const double y_m = amplitude_m_ * std::sin(omega_rps_ * t_s);
    const double dy_dt = amplitude_m_ * omega_rps_ * std::cos(omega_rps_ * t_s);
    return {Eigen::Vector3d(speed_mps_ * t_s, y_m, altitude_m_), std::atan2(dy_dt, speed_mps_)};
  }
  std::string name() const override { return "meander"; }

 private:
  double speed_mps_, altitude_m_, amplitude_m_, omega_rps_;
};

}  // namespace

std::unique_ptr<LeaderPath> make_straight_path(double speed_mps, double altitude_m) {
  return std::make_unique<StraightPath>(speed_mps, altitude_m);
}

std::unique_ptr<LeaderPath> make_meander_path(double speed_mps, double altitude_m, double amplitude_m,
                                              double period_s) {
  return std::make_unique<MeanderPath>(speed_mps, altitude_m, amplitude_m, period_s);
}

}  // namespace upwash::flight
