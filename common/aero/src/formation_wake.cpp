// Superposition of the wakes of every aircraft ahead of a follower.
#include "upwash/aero/formation_wake.hpp"

#include <cmath>

namespace upwash::aero {
namespace {

// Heading (yaw about world z) frame -> world frame.
Eigen::Matrix3d heading_to_world(double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  Eigen::Matrix3d rotation;
  rotation << c, -s, 0.0,  //
      s, c, 0.0,           //
      0.0, 0.0, 1.0;
  return rotation;
}

// Body frame -> world frame: yaw, then pitch up by alpha. In level flight the heading frame is the
// wind frame, so body -> heading is body_to_wind_rotation(alpha).
Eigen::Matrix3d body_to_world_rotation(const AircraftPose& pose, double alpha_rad) {
  return heading_to_world(pose.yaw_rad) * body_to_wind_rotation(alpha_rad);
}

// The frame the wake model works in (wind axes, or body axes with Axes::Body) -> the member's heading frame.
Eigen::Matrix3d model_to_heading_rotation(const WakeModel& model, const AircraftParams& params) {
  return body_to_wind_rotation(params.alpha_rad) * model.body_to_model_rotation(params).transpose();
}

}  // namespace

Eigen::Vector3d world_to_body(const AircraftPose& pose, double alpha_rad, const Eigen::Vector3d& point_world_m) {
  return body_to_world_rotation(pose, alpha_rad).transpose() * (point_world_m - pose.position_m);
}

Eigen::Vector3d body_to_world(const AircraftPose& pose, double alpha_rad, const Eigen::Vector3d& point_body_m) {
  return pose.position_m + body_to_world_rotation(pose, alpha_rad) * point_body_m;
}

InducedCoefficients formation_coefficients(const WakeModel& model, const std::vector<FormationMember>& others,
                                           const FormationMember& follower) {
  // Per member ahead, everything is carried into its model frame once: the follower's midpoint, its span
  // axis (station i at midpoint + offset_i * axis) and its own model-frame z, along which Delta alpha takes
  // the upwash (world z in wind axes). Rotations between the two heading frames go by the yaw difference,
  // so that a follower on the same heading has its span axis exactly along the member's y and shares
  // one set of per-line constants between its stations.
  const Eigen::Vector3d follower_up_heading = model_to_heading_rotation(model, follower.params) * Eigen::Vector3d::UnitZ();
  double sum_vz_mps = 0.0;
  for (const FormationMember& member : others) {
    // Which members the follower is behind: along each member's wind x (its heading in level flight).
    const Eigen::Vector3d offset_heading_m =
        heading_to_world(member.pose.yaw_rad).transpose() * (follower.pose.position_m - member.pose.position_m);
    if (offset_heading_m.x() <= -kMinStreamwiseGap_m) {
      const Eigen::Matrix3d heading_to_model = model_to_heading_rotation(model, member.params).transpose();
      const Eigen::Matrix3d follower_to_member_heading =
          heading_to_world(follower.pose.yaw_rad - member.pose.yaw_rad);
      sum_vz_mps += model.station_velocity_sum(
          member.params, follower.params, heading_to_model * offset_heading_m,
          heading_to_model * (follower_to_member_heading * Eigen::Vector3d::UnitY()),
          heading_to_model * (follower_to_member_heading * follower_up_heading));
    }
  }
  return model.coefficients_from_mean_upwash(follower.params, sum_vz_mps / model.options().stations);
}

}  // namespace upwash::aero
