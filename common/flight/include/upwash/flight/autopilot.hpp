// How a follower's position answers its position command.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

namespace upwash::flight {

/// Position tracking of a commanded world position. Deterministic: the same commands give the same
/// positions, whichever process runs it.
class Autopilot {
 public:
  virtual ~Autopilot() = default;
  /// Place the aircraft at `position_m` with zero tracking error.
  virtual void reset(const Eigen::Vector3d& position_m) = 0;
  /// Advance one tick of dt_s towards `target_m` (world frame) and return the new position.
  /// `feedforward_mps` is the velocity the aircraft holds anyway (the leader's, in formation).
  virtual Eigen::Vector3d step(const Eigen::Vector3d& target_m, const Eigen::Vector3d& feedforward_mps,
                               double dt_s) = 0;
  /// Current world position [m].
  virtual Eigen::Vector3d position() const = 0;
  virtual std::string name() const = 0;
};

/// The paper's ideal autopilot: the aircraft is where it was commanded.
std::unique_ptr<Autopilot> make_ideal_autopilot();

/// Parameters of a second-order tracking loop with rate and acceleration limits.
struct SecondOrderParams {
  double natural_freq_rps = 2.0;  ///< bandwidth of the position loop [rad/s]
  double damping = 0.9;           ///< damping ratio [-]
  double rate_limit_mps = 5.0;    ///< largest speed relative to the moving target [m/s]
  double accel_limit_mps2 = 5.0;  ///< largest acceleration relative to the target [m/s^2]
};

/// A second-order autopilot: the aircraft flies at the feed-forward velocity plus a correction u,
/// u' = -wn^2 (p - target) - 2 zeta wn u, with |u| <= rate limit and |u'| <= acceleration limit.
std::unique_ptr<Autopilot> make_second_order_autopilot(const SecondOrderParams& params);

}  // namespace upwash::flight
