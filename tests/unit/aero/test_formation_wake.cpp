// Formation superposition: frames, the single-leader limit, invariance, linearity, who counts as ahead.
#include "upwash/aero/formation_wake.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using upwash::aero::AircraftParams;
using upwash::aero::AircraftPose;
using upwash::aero::FormationMember;
using upwash::aero::InducedCoefficients;
using upwash::aero::WakeModel;
using upwash::aero::WakeOptions;

const double kSpan = AircraftParams{}.span_m;

FormationMember member_at(const Eigen::Vector3d& position_b, double yaw_rad = 0.0) {
  FormationMember m;
  m.pose.position_m = position_b * kSpan;
  m.pose.yaw_rad = yaw_rad;
  return m;
}

void expect_relative_near(double actual, double expected, double relative) {
  EXPECT_NEAR(actual, expected, relative * std::abs(expected));
}

TEST(FormationFrames, BodyFrameConvention) {
  const AircraftPose pose;  // at the origin, heading along world x
  const double alpha = AircraftParams{}.alpha_rad;
  // A point at the leader's altitude 3 b behind: z_body = +3b tan(alpha) once x_body = -3b.
  const Eigen::Vector3d behind = upwash::aero::world_to_body(pose, alpha, {-3.0 * kSpan / std::cos(alpha), 0.0, 0.0});
  EXPECT_NEAR(behind.x(), -3.0 * kSpan, 1e-12 * kSpan);
  EXPECT_NEAR(behind.z(), 3.0 * kSpan * std::tan(alpha), 1e-12 * kSpan);
  // Yaw by 90 degrees: world +y is body forward.
  AircraftPose turned;
  turned.yaw_rad = 0.5 * std::numbers::pi;
  const Eigen::Vector3d ahead = upwash::aero::world_to_body(turned, 0.0, {0.0, 5.0, 0.0});
  EXPECT_NEAR(ahead.x(), 5.0, 1e-12);
  EXPECT_NEAR(ahead.y(), 0.0, 1e-12);
}

TEST(FormationFrames, RoundTrip) {
  AircraftPose pose;
  pose.position_m = {12.0, -3.0, 100.0};
  pose.yaw_rad = 0.7;
  const Eigen::Vector3d p(1.0, 2.0, 3.0);
  const Eigen::Vector3d back = upwash::aero::body_to_world(pose, 0.1, upwash::aero::world_to_body(pose, 0.1, p));
  EXPECT_LT((back - p).norm(), 1e-12);
}

TEST(FormationWake, SingleLeaderEqualsFollowerCoefficients) {
  for (const auto axes : {WakeOptions::Axes::Wind, WakeOptions::Axes::Body}) {
    WakeOptions options;
    options.axes = axes;
    const WakeModel model(options);
    const FormationMember leader = member_at({50.0, -2.0, 30.0});
    for (const Eigen::Vector3d& offset_b : {Eigen::Vector3d(-3.0, 0.9, 0.0), Eigen::Vector3d(-3.0, 1.0, 0.24),
                                            Eigen::Vector3d(-1.2, -0.6, -0.1), Eigen::Vector3d(-8.0, 2.0, 0.5)}) {
      const FormationMember follower = member_at(Eigen::Vector3d(50.0, -2.0, 30.0) + offset_b);
      const Eigen::Vector3d p_rel_body =
          upwash::aero::world_to_body(leader.pose, leader.params.alpha_rad, follower.pose.position_m);
      const InducedCoefficients expected = model.follower_coefficients(leader.params, follower.params, p_rel_body);
      const InducedCoefficients actual = upwash::aero::formation_coefficients(model, {leader}, follower);
      expect_relative_near(actual.delta_cl, expected.delta_cl, 1e-12);
      expect_relative_near(actual.delta_cd, expected.delta_cd, 1e-12);
    }
  }
}

// Yaw rotation (heading frame -> world), written out.
Eigen::Matrix3d yaw_rotation(double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

// Eq. (4) for `follower` the long way round: every station carried into the world frame, from there into
// each member's body frame, its velocity back into the world, projected on the follower's own model z.
InducedCoefficients per_station_reference(const WakeModel& model, const std::vector<FormationMember>& others,
                                          const FormationMember& follower) {
  auto model_to_world = [&](const FormationMember& m) -> Eigen::Matrix3d {
    return yaw_rotation(m.pose.yaw_rad) * upwash::aero::body_to_wind_rotation(m.params.alpha_rad) *
           model.body_to_model_rotation(m.params).transpose();
  };
  const Eigen::Vector3d up_world = model_to_world(follower) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d span_world = yaw_rotation(follower.pose.yaw_rad) * Eigen::Vector3d::UnitY();
  double sum_vz = 0.0;
  for (double offset_m : model.station_offsets_m(follower.params)) {
    const Eigen::Vector3d station = follower.pose.position_m + offset_m * span_world;
    for (const FormationMember& m : others) {
      const Eigen::Vector3d ahead =
          yaw_rotation(m.pose.yaw_rad).transpose() * (follower.pose.position_m - m.pose.position_m);
      if (ahead.x() > -upwash::aero::kMinStreamwiseGap_m) continue;
      const Eigen::Vector3d p_body = upwash::aero::world_to_body(m.pose, m.params.alpha_rad, station);
      sum_vz += (model_to_world(m) * model.velocity_body(m.params, p_body)).dot(up_world);
    }
  }
  return model.coefficients_from_mean_upwash(follower.params, sum_vz / model.options().stations);
}

TEST(FormationWake, EqualsThePerStationSumAtAnyHeadings) {
  // The per-pair geometry (midpoint, span axis and up axis carried into each member's frame once) against
  // carrying every station separately, with headings that differ (span axis off the member's y: every
  // station its own line) and with body axes (the up axis then has a y part in a yawed member's frame).
  for (const auto axes : {WakeOptions::Axes::Wind, WakeOptions::Axes::Body}) {
    WakeOptions options;
    options.axes = axes;
    const WakeModel model(options);
    FormationMember lead = member_at({0.0, 0.0, 0.0}, 0.05);
    FormationMember wing = member_at({-2.5, -1.0, 0.1}, -0.03);
    wing.params.alpha_rad = 0.06;
    wing.params.span_m = 0.8 * kSpan;
    for (const double yaw : {0.0, 0.05, 0.2, -0.4}) {
      const FormationMember last = member_at({-5.5, 0.4, 0.15}, yaw);
      const InducedCoefficients expected = per_station_reference(model, {lead, wing}, last);
      const InducedCoefficients actual = upwash::aero::formation_coefficients(model, {lead, wing}, last);
      const double own = last.params.own_induced_drag();
      EXPECT_NEAR(actual.delta_cd, expected.delta_cd, 1e-12 * own) << "yaw " << yaw;
      expect_relative_near(actual.delta_cl, expected.delta_cl, 1e-12);
      EXPECT_GT(std::abs(actual.delta_cd), 0.05 * own);  // a real signal, not two zeros
    }
  }
}

TEST(FormationWake, InvariantUnderYawOfTheWholeFormation) {
  const WakeModel model;
  const FormationMember leader = member_at({0.0, 0.0, 0.0});
  const FormationMember follower = member_at({-3.0, 0.95, 0.02});
  const InducedCoefficients straight = upwash::aero::formation_coefficients(model, {leader}, follower);
  const double yaw = 0.6;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  FormationMember leader_turned = leader, follower_turned = follower;
  leader_turned.pose.yaw_rad = yaw;
  follower_turned.pose.yaw_rad = yaw;
  follower_turned.pose.position_m = r * follower.pose.position_m;
  const InducedCoefficients turned = upwash::aero::formation_coefficients(model, {leader_turned}, follower_turned);
  expect_relative_near(turned.delta_cd, straight.delta_cd, 1e-12);
}

TEST(FormationWake, WakesAddUp) {
  // Eq. (4) is linear in the upwash, so Delta C_L of two leaders is the sum of each alone.
  const WakeModel model;
  const FormationMember lead = member_at({0.0, 0.0, 0.0});
  const FormationMember wing = member_at({-3.0, -1.0, 0.0});
  const FormationMember last = member_at({-6.0, 0.95, 0.1});
  const double both = upwash::aero::formation_coefficients(model, {lead, wing}, last).delta_cl;
  const double from_lead = upwash::aero::formation_coefficients(model, {lead}, last).delta_cl;
  const double from_wing = upwash::aero::formation_coefficients(model, {wing}, last).delta_cl;
  expect_relative_near(both, from_lead + from_wing, 1e-12);
  EXPECT_GT(std::abs(from_wing), 0.1 * std::abs(from_lead));  // both matter here
}

TEST(FormationWake, OnlyMembersAheadCount) {
  const WakeModel model;
  const FormationMember lead = member_at({0.0, 0.0, 0.0});
  const FormationMember follower = member_at({-3.0, 1.0, 0.0});
  const FormationMember beside = member_at({-3.0 + 0.5 / kSpan, 2.0, 0.0});  // 0.5 m ahead: under the gap
  const FormationMember behind = member_at({-6.0, 1.0, 0.0});
  const double alone = upwash::aero::formation_coefficients(model, {lead}, follower).delta_cd;
  const double crowd = upwash::aero::formation_coefficients(model, {lead, beside, behind, follower}, follower).delta_cd;
  EXPECT_DOUBLE_EQ(crowd, alone);
  EXPECT_EQ(upwash::aero::formation_coefficients(model, {behind, beside}, follower).delta_cd, 0.0);
  // Just over the gap, the member counts.
  const FormationMember barely_ahead = member_at({-3.0 + 1.5 / kSpan, 2.0, 0.0});
  EXPECT_NE(upwash::aero::formation_coefficients(model, {barely_ahead}, follower).delta_cd, 0.0);
}

TEST(FormationWake, YawedLeaderMovesTheWake) {
  // A leader yawed 90 degrees flies along world +y and its left (body y) is world -x: a follower 3 b
  // behind it and one span to its left sits at world (-1b, -3b) and sees the same as in the straight case.
  const WakeModel model;
  const FormationMember straight_lead = member_at({0.0, 0.0, 0.0});
  const FormationMember straight_follower = member_at({-3.0, 1.0, 0.0});
  const double expected = upwash::aero::formation_coefficients(model, {straight_lead}, straight_follower).delta_cd;
  const double quarter = 0.5 * std::numbers::pi;
  const FormationMember turned_lead = member_at({0.0, 0.0, 0.0}, quarter);
  const FormationMember turned_follower = member_at({-1.0, -3.0, 0.0}, quarter);
  const double actual = upwash::aero::formation_coefficients(model, {turned_lead}, turned_follower).delta_cd;
  expect_relative_near(actual, expected, 1e-12);
}

}  // namespace
