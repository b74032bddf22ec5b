// What a run produces, tick by tick: the same records whether the run is in-process or over DDS
// (the recorder turns topic samples into these), so the two can be compared file to file.
#pragma once

#include "upwash/aero/wake_model.hpp"
#include "upwash/esc/extremum_seeker.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace upwash::sim {

/// An aircraft's world pose at a tick.
struct PoseRecord {
  std::uint64_t tick = 0;
  double t_s = 0.0;
  std::string id;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< world frame
  double yaw_rad = 0.0;
};

/// A follower's drag measurement at a tick.
struct SampleRecord {
  std::uint64_t tick = 0;
  double t_s = 0.0;
  std::string id;
  Eigen::Vector3d relative_m = Eigen::Vector3d::Zero();  ///< offset in the leader's body frame
  double cost = 0.0;                                     ///< measured Delta C_D (with noise)
  double delta_cd_true = 0.0;                            ///< noise-free Delta C_D
  double delta_cl = 0.0;
};

/// The command an ESC issued for a tick.
struct CommandRecord {
  std::uint64_t tick = 0;  ///< the tick the command is for
  std::string id;
  Eigen::Vector2d command_m = Eigen::Vector2d::Zero();  ///< (y, z) in the leader's body frame
};

/// An ESC's estimate after consuming a tick's sample.
struct EscStateRecord {
  std::uint64_t tick = 0;
  std::string id;
  esc::Estimate estimate;
};

/// A drag reply as a distributed run's recorder took it (the in-process run has no replies).
struct ReplyRecord {
  std::uint64_t tick = 0;
  std::string follower_id;
  std::uint64_t request_id = 0;
  double delta_cl = 0.0;
  double delta_cd = 0.0;
  int status = 0;  ///< the reply's drag status (0: ok)
  int shard = 0;   ///< the wake-field shard that answered
};

/// An aircraft of a distributed run as it announced itself.
struct AircraftRecord {
  std::string id;
  bool leader = false;
  std::string leader_id;  ///< aircraft flown behind; empty for the lead aircraft
  aero::AircraftParams aircraft;
};

/// Receives a run's records as they are made.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_pose(const PoseRecord&) {}
  virtual void on_sample(const SampleRecord&) {}
  virtual void on_command(const CommandRecord&) {}
  virtual void on_esc_state(const EscStateRecord&) {}
};

}  // namespace upwash::sim
