#include "upwash/flight/fail_safe.hpp"

#include <algorithm>
#include <cmath>

namespace upwash::flight {

bool FailSafe::move_towards(const Eigen::Vector2d& target_m) {
  const Eigen::Vector2d d = target_m - command_m_;
  if (d.norm() <= step_m_) {
    command_m_ = target_m;
    return true;
  }
  command_m_ += d * (step_m_ / d.norm());
  return false;
}

Eigen::Vector2d FailSafe::update(double t_s, double inputs_at_s, double followed_at_s,
                                 const Eigen::Vector2d& esc_command_m, const Eigen::Vector2d& position_m) {
  if (!command_m_.allFinite()) command_m_ = esc_command_m;  // the first tick
  const double silent_s = t_s - inputs_at_s;
  const bool lost = silent_s > p_.stand_off_after_s || t_s - followed_at_s > p_.stand_off_after_s;
  if (lost) {
    if (mode_ != FollowerMode::stand_off) {
      // Outboard on its own side (the envelope's), at the height it is at.
      const double side = p_.y_min_m + p_.y_max_m >= 0.0 ? 1.0 : -1.0;
      station_m_ = {std::clamp(position_m.x() + side * p_.outboard_m, p_.y_min_m, p_.y_max_m), position_m.y()};
      command_m_ = position_m;  // from where it is, not from where it was told to be
      mode_ = FollowerMode::stand_off;
    }
    move_towards(station_m_);
  } else if (silent_s > p_.hold_after_s) {
    // Stale, not yet lost: hold (a stand-off already begun goes on until the inputs are back).
    if (mode_ == FollowerMode::stand_off) {
      move_towards(station_m_);
    } else {
      mode_ = FollowerMode::hold;
    }
  } else if (mode_ == FollowerMode::stand_off || mode_ == FollowerMode::rejoin) {
    mode_ = FollowerMode::rejoin;
    if (move_towards(esc_command_m)) mode_ = FollowerMode::normal;
  } else {
    mode_ = FollowerMode::normal;
    command_m_ = esc_command_m;
  }
  return command_m_;
}

}  // namespace upwash::flight
