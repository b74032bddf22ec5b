#include "upwash/service/wire_adapter.hpp"

#include <array>
#include <cstddef>

namespace upwash::service {
namespace {

/// The wire's four-entry array from an estimate's vector, and back.
void copy(const Eigen::Vector4d& from, std::array<double, 4>& to) {
  for (std::size_t i = 0; i < to.size(); ++i) to[i] = from[static_cast<Eigen::Index>(i)];
}
Eigen::Vector4d vector(const std::array<double, 4>& from) { return {from[0], from[1], from[2], from[3]}; }

}  // namespace

void to_message(const aero::AircraftParams& a, dds::AircraftInfo& msg) {
  msg.span_m = a.span_m;
  msg.area_m2 = a.area_m2;
  msg.speed_mps = a.speed_mps;
  msg.alpha_rad = a.alpha_rad;
  msg.lift_coefficient = a.lift_coefficient;
  msg.oswald = a.oswald;
}

aero::AircraftParams from_message(const dds::AircraftInfo& msg) {
  aero::AircraftParams a;
  a.span_m = msg.span_m;
  a.area_m2 = msg.area_m2;
  a.speed_mps = msg.speed_mps;
  a.alpha_rad = msg.alpha_rad;
  a.lift_coefficient = msg.lift_coefficient;
  a.oswald = msg.oswald;
  return a;
}

void to_message(const aero::AircraftPose& pose, const Eigen::Vector3d& velocity_mps, dds::Pose& msg) {
  msg.x_m = pose.position_m.x();
  msg.y_m = pose.position_m.y();
  msg.z_m = pose.position_m.z();
  msg.yaw_rad = pose.yaw_rad;
  msg.vx_mps = velocity_mps.x();
  msg.vy_mps = velocity_mps.y();
  msg.vz_mps = velocity_mps.z();
}

aero::AircraftPose from_message(const dds::Pose& msg) {
  return {Eigen::Vector3d(msg.x_m, msg.y_m, msg.z_m), msg.yaw_rad};
}

Eigen::Vector3d velocity_from_message(const dds::Pose& msg) { return {msg.vx_mps, msg.vy_mps, msg.vz_mps}; }

void to_message(const aero::AircraftPose& pose, dds::DragRequest& msg) {
  msg.x_m = pose.position_m.x();
  msg.y_m = pose.position_m.y();
  msg.z_m = pose.position_m.z();
  msg.yaw_rad = pose.yaw_rad;
}

aero::AircraftPose from_message(const dds::DragRequest& msg) {
  return {Eigen::Vector3d(msg.x_m, msg.y_m, msg.z_m), msg.yaw_rad};
}

void to_message(const aero::InducedCoefficients& induced, dds::DragReply& msg) {
  msg.delta_cl = induced.delta_cl;
  msg.delta_cd = induced.delta_cd;
}

aero::InducedCoefficients from_message(const dds::DragReply& msg) { return {msg.delta_cl, msg.delta_cd}; }

void to_message(const Eigen::Vector3d& relative_m, double cost, const aero::InducedCoefficients& truth,
                dds::DragSample& msg) {
  msg.rel_x_m = relative_m.x();
  msg.rel_y_m = relative_m.y();
  msg.rel_z_m = relative_m.z();
  msg.cost = cost;
  msg.delta_cd_true = truth.delta_cd;
  msg.delta_cl = truth.delta_cl;
}

esc::Sample from_message(const dds::DragSample& msg) {
  return {msg.t_s, esc::Vec2(msg.rel_y_m, msg.rel_z_m), msg.cost};
}

void to_message(const esc::Vec2& command_m, dds::EscCommand& msg) {
  msg.rel_y_m = command_m.x();
  msg.rel_z_m = command_m.y();
}

esc::Vec2 from_message(const dds::EscCommand& msg) { return {msg.rel_y_m, msg.rel_z_m}; }

void to_message(const esc::Estimate& estimate, dds::EscState& msg) {
  msg.centre_y_m = estimate.centre_m.x();
  msg.centre_z_m = estimate.centre_m.y();
  copy(estimate.state, msg.state);
  copy(estimate.covariance, msg.covariance);
}

esc::Estimate from_message(const dds::EscState& msg) {
  esc::Estimate e;
  e.centre_m = {msg.centre_y_m, msg.centre_z_m};
  e.state = vector(msg.state);
  e.covariance = vector(msg.covariance);
  return e;
}

}  // namespace upwash::service
