// What a follower flies when its inputs are lost (wall-clock runs; docs/PROTOCOL.md, "Fail-safe"):
// a small state machine in front of its ESC's commands.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>

namespace upwash::flight {

/// The modes, as FollowerStatus.mode carries them (idl/upwash.idl, follower_mode).
enum class FollowerMode : std::int32_t {
  normal = 0,     ///< flying its ESC's commands
  hold = 1,       ///< no fresh command or drag reply for hold_after_s: holding the last commanded offset
  stand_off = 2,  ///< still nothing after stand_off_after_s (or the followed aircraft's Pose lost that
                  ///< long): moving, rate-limited, to its safe station outside the wake
  rejoin = 3,     ///< inputs back: returning, rate-limited, to its ESC's command; then normal
};

/// The machine's settings (scenario `recovery:`, docs/PARAMETERS.md). Offsets are (y, z) in the
/// followed aircraft's body frame [m].
struct FailSafeParams {
  double hold_after_s = 0.2;
  double stand_off_after_s = 2.0;
  double outboard_m = 9.144;  ///< the station: this far outboard of where the follower is, same height
  double rate_mps = 2.0;      ///< how fast the commanded offset moves in stand-off and rejoin
  double y_min_m = 0.0;       ///< the follower's envelope in y: the station stays inside it
  double y_max_m = 0.0;
};

/// Decides, tick by tick, what offset a follower flies. Why a station outboard at the same height:
/// the strongest wake is the followed aircraft's tip vortex, at |y| = (pi/8) b (half its rolled-up
/// span) and z = 0; a follower inside its envelope is outboard of it (the default envelope starts
/// at 0.5 b), and moving further outboard at constant height only increases its distance from
/// that vortex, so the path to the station never comes closer to it than the follower already was
/// (the keep-out region of the tests: 0.1 b around the vortex). The station is clamped to the
/// envelope, which the load-time checks keep clear of every other aircraft.
class FailSafe {
 public:
  /// Starts in normal mode; `dt_s` is the tick.
  FailSafe(const FailSafeParams& params, double dt_s) : p_(params), step_m_(params.rate_mps * dt_s) {}

  /// One tick at `t_s`: `inputs_at_s` is when the older of the last fresh EscCommand and the last
  /// drag reply came, `followed_at_s` when the followed aircraft's last Pose is from,
  /// `esc_command_m` the ESC's newest command, `position_m` where the follower is now. Returns the
  /// offset to fly this tick.
  Eigen::Vector2d update(double t_s, double inputs_at_s, double followed_at_s, const Eigen::Vector2d& esc_command_m,
                         const Eigen::Vector2d& position_m);
  /// The mode after the last update().
  [[nodiscard]] FollowerMode mode() const noexcept { return mode_; }
  /// The offset flown after the last update().
  [[nodiscard]] const Eigen::Vector2d& command_m() const noexcept { return command_m_; }

 private:
  /// Moves the command at most one rate-limited step towards `target_m`; true once there.
  bool move_towards(const Eigen::Vector2d& target_m);

  FailSafeParams p_;
  double step_m_;
  FollowerMode mode_ = FollowerMode::normal;
  Eigen::Vector2d command_m_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector2d station_m_ = Eigen::Vector2d::Zero();
};

}  // namespace upwash::flight
