// Every command passes through this before an aircraft sees it.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace upwash::esc {

/// Limits on a follower's (y, z) command in the body frame of the aircraft it follows [m].
struct EnvelopeLimits {
  double y_min_m = -4.0 * 9.144, y_max_m = 4.0 * 9.144;  ///< lateral box
  double z_min_m = -1.0 * 9.144, z_max_m = 1.5 * 9.144;  ///< vertical box
  double x_m = -3.0 * 9.144;                             ///< the follower's (fixed) longitudinal offset
  double min_separation_m = 1.0 * 9.144;                 ///< least 3-D distance to the followed aircraft's reference point
  double max_rate_mps = 5.0;                             ///< command rate cap
};

/// Clamps commands into the box, outside the separation sphere and within the rate cap;
/// a non-finite request holds the last command. Counts what it changed.
class SafetyEnvelope {
 public:
  /// Validates the limits (ordered, finite, a non-empty static region, rate > 0, dt > 0);
  /// throws std::invalid_argument otherwise.
  SafetyEnvelope(const EnvelopeLimits& limits, double dt_s);
  /// Start again from `last_command_m` (where the aircraft is told to be now, clamped to the
  /// static region): the next command is rate-capped from there. A non-finite argument forgets the
  /// last command: the next one is then only clamped to the box and sphere.
  void reset(const Eigen::Vector2d& last_command_m);
  /// The command an aircraft may see for this request: in the static region and within
  /// max_rate_mps * dt of the previous command (3-D separation measured with x = limits.x_m).
  Eigen::Vector2d apply(const Eigen::Vector2d& requested_m);
  /// The nearest point of the static region (box and sphere, no rate cap); a NaN
  /// coordinate is replaced by the middle of the box first, +-inf goes to the box edge.
  Eigen::Vector2d clamp_static(const Eigen::Vector2d& p_m) const;
  /// Whether a point is inside the static region (tolerance tol_m).
  bool contains(const Eigen::Vector2d& p_m, double tol_m = 1e-9) const;
  /// The limits as validated.
  const EnvelopeLimits& limits() const { return limits_; }
  /// Largest command displacement per tick [m].
  double max_step_m() const { return limits_.max_rate_mps * dt_s_; }
  /// Commands changed by the box, sphere or rate cap.
  std::uint64_t clamped_count() const { return clamped_; }
  /// Non-finite requests replaced by the last command.
  std::uint64_t rejected_count() const { return rejected_; }

 private:
  EnvelopeLimits limits_;
  double dt_s_;
  Eigen::Vector2d last_ = Eigen::Vector2d::Zero();
  bool have_last_ = false;
  std::uint64_t clamped_ = 0, rejected_ = 0;
};

}  // namespace upwash::esc
