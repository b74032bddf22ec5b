// The mapping between the components' types and the wire messages: every field of a message's
// payload is carried, none is swapped, and the protocol's own fields are left alone.
#include <gtest/gtest.h>

#include "upwash/service/wire_adapter.hpp"

namespace upwash::service {
namespace {

// Each test fills every field of a message with a value of its own, reads the component's value
// back, writes it into a message that holds only the protocol fields, and expects the original:
// a field left out or two swapped fail it. Fields are set by name (the structs may be generated).

TEST(WireAdapter, AircraftInfoCarriesEveryParameter) {
  dds::AircraftInfo msg;
  msg.id = "follower1";
  msg.role = dds::AircraftRole::follower;
  msg.leader_id = "leader";
  msg.span_m = 9.25;
  msg.area_m2 = 27.5;
  msg.speed_mps = 152.5;
  msg.alpha_rad = 0.0785;
  msg.lift_coefficient = 0.2134;
  msg.oswald = 0.95;
  dds::AircraftInfo out;
  out.id = msg.id;
  out.role = msg.role;
  out.leader_id = msg.leader_id;
  to_message(from_message(msg), out);
  EXPECT_EQ(out, msg);
}

TEST(WireAdapter, PoseCarriesPositionYawAndVelocity) {
  dds::Pose msg;
  msg.id = "follower1";
  msg.tick = 7;
  msg.t_s = 0.007;
  msg.x_m = 1.5;
  msg.y_m = -2.5;
  msg.z_m = 3.5;
  msg.yaw_rad = 0.125;
  msg.vx_mps = 151.5;
  msg.vy_mps = -0.25;
  msg.vz_mps = 0.75;
  dds::Pose out;
  out.id = msg.id;
  out.tick = msg.tick;
  out.t_s = msg.t_s;
  to_message(from_message(msg), Eigen::Vector3d(151.5, -0.25, 0.75), out);
  EXPECT_EQ(out, msg);
}

TEST(WireAdapter, DragRequestCarriesThePoseAskedAbout) {
  dds::DragRequest msg;
  msg.follower_id = "follower1";
  msg.tick = 7;
  msg.request_id = 12;
  msg.x_m = 1.5;
  msg.y_m = -2.5;
  msg.z_m = 3.5;
  msg.yaw_rad = 0.125;
  dds::DragRequest out;
  out.follower_id = msg.follower_id;
  out.tick = msg.tick;
  out.request_id = msg.request_id;
  to_message(from_message(msg), out);
  EXPECT_EQ(out, msg);
}

TEST(WireAdapter, DragReplyCarriesTheInducedCoefficients) {
  dds::DragReply msg;
  msg.follower_id = "follower1";
  msg.tick = 7;
  msg.request_id = 12;
  msg.delta_cl = 0.0625;
  msg.delta_cd = -0.0125;
  msg.status = dds::drag_status::no_aircraft_ahead;
  msg.shard = 1;
  dds::DragReply out;
  out.follower_id = msg.follower_id;
  out.tick = msg.tick;
  out.request_id = msg.request_id;
  out.status = msg.status;
  out.shard = msg.shard;
  to_message(from_message(msg), out);
  EXPECT_EQ(out, msg);
  EXPECT_EQ(from_message(msg).delta_cl, 0.0625);
  EXPECT_EQ(from_message(msg).delta_cd, -0.0125);
}

TEST(WireAdapter, DragSampleCarriesTheMeasurementAndIsTheEscsInput) {
  dds::DragSample msg;
  msg.follower_id = "follower1";
  msg.tick = 7;
  msg.t_s = 0.007;
  to_message(Eigen::Vector3d(-18.5, 7.25, -0.125), -0.003, aero::InducedCoefficients{0.0625, -0.0025}, msg);
  EXPECT_EQ(msg.follower_id, "follower1");
  EXPECT_EQ(msg.tick, 7U);
  EXPECT_EQ(msg.t_s, 0.007);
  EXPECT_EQ(msg.rel_x_m, -18.5);
  EXPECT_EQ(msg.rel_y_m, 7.25);
  EXPECT_EQ(msg.rel_z_m, -0.125);
  EXPECT_EQ(msg.cost, -0.003);
  EXPECT_EQ(msg.delta_cd_true, -0.0025);
  EXPECT_EQ(msg.delta_cl, 0.0625);
  const esc::Sample sample = from_message(msg);
  EXPECT_EQ(sample.t_s, 0.007);
  EXPECT_EQ(sample.position_m, esc::Vec2(7.25, -0.125)) << "the ESC works in (y, z)";
  EXPECT_EQ(sample.cost, -0.003) << "the measured cost, not the noise-free one";
}

TEST(WireAdapter, EscCommandCarriesTheOffset) {
  dds::EscCommand msg;
  msg.follower_id = "follower1";
  msg.tick = 8;
  msg.rel_y_m = 7.25;
  msg.rel_z_m = -0.125;
  dds::EscCommand out;
  out.follower_id = msg.follower_id;
  out.tick = msg.tick;
  to_message(from_message(msg), out);
  EXPECT_EQ(out, msg);
  EXPECT_EQ(from_message(msg), esc::Vec2(7.25, -0.125));
}

TEST(WireAdapter, EscStateCarriesCentreStateAndCovariance) {
  dds::EscState msg;
  msg.follower_id = "follower1";
  msg.tick = 7;
  msg.centre_y_m = 7.25;
  msg.centre_z_m = -0.125;
  msg.state = {1.0, 2.0, 3.0, 4.0};
  msg.covariance = {5.0, 6.0, 7.0, 8.0};
  dds::EscState out;
  out.follower_id = msg.follower_id;
  out.tick = msg.tick;
  to_message(from_message(msg), out);
  EXPECT_EQ(out, msg);
  EXPECT_EQ(from_message(msg).state_size, 0) << "not on the wire";
}

}  // namespace
}  // namespace upwash::service
