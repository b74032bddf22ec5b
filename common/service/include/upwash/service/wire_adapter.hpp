// The one mapping between the components' types (common/aero, common/esc) and the wire messages
// (upwash/dds/messages.hpp). Each to_message writes the fields of a message that carry the
// component's value and leaves the protocol's own fields (key, tick, request id, status, shard) to
// the caller; each from_message reads the value back. Copies only: the bits go through unchanged,
// which keeps the distributed run bit-identical to the in-process one.
#pragma once

#include <Eigen/Core>

#include "upwash/aero/formation_wake.hpp"
#include "upwash/aero/wake_model.hpp"
#include "upwash/dds/messages.hpp"
#include "upwash/esc/extremum_seeker.hpp"

namespace upwash::service {

/// AircraftInfo's wing and flight condition (span, area, speed, angle of attack, C_L, e0).
void to_message(const aero::AircraftParams& aircraft, dds::AircraftInfo& msg);
/// The aircraft an AircraftInfo describes.
[[nodiscard]] aero::AircraftParams from_message(const dds::AircraftInfo& msg);

/// Pose's position, yaw and velocity [m/s] (world frame).
void to_message(const aero::AircraftPose& pose, const Eigen::Vector3d& velocity_mps, dds::Pose& msg);
/// Where a Pose puts its aircraft.
[[nodiscard]] aero::AircraftPose from_message(const dds::Pose& msg);
/// How a Pose says its aircraft moves (world frame) [m/s]: for dead reckoning to a later tick.
[[nodiscard]] Eigen::Vector3d velocity_from_message(const dds::Pose& msg);

/// DragRequest's pose of the asking follower (world frame).
void to_message(const aero::AircraftPose& pose, dds::DragRequest& msg);
/// The pose a DragRequest asks about.
[[nodiscard]] aero::AircraftPose from_message(const dds::DragRequest& msg);

/// DragReply's induced coefficients.
void to_message(const aero::InducedCoefficients& induced, dds::DragReply& msg);
/// The induced coefficients a DragReply carries.
[[nodiscard]] aero::InducedCoefficients from_message(const dds::DragReply& msg);

/// DragSample's measurement: the follower's offset from its leader (leader body frame), the cost
/// it measured (with noise) and the noise-free induced coefficients it measured it from.
void to_message(const Eigen::Vector3d& relative_m, double cost, const aero::InducedCoefficients& truth,
                dds::DragSample& msg);
/// A DragSample as its ESC's input: (y, z) of the offset, the measured cost, the sample's t_s.
[[nodiscard]] esc::Sample from_message(const dds::DragSample& msg);

/// EscCommand's (y, z) offset from the leader (leader body frame).
void to_message(const esc::Vec2& command_m, dds::EscCommand& msg);
/// The (y, z) offset an EscCommand commands.
[[nodiscard]] esc::Vec2 from_message(const dds::EscCommand& msg);

/// EscState's centre, estimator state and covariance diagonal.
void to_message(const esc::Estimate& estimate, dds::EscState& msg);
/// The estimate an EscState carries; state_size is not on the wire (0).
[[nodiscard]] esc::Estimate from_message(const dds::EscState& msg);

}  // namespace upwash::service
