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
