#include "upwash/sim/formation_optimum.hpp"

#include "upwash/sim/factory.hpp"
#include "upwash/sim/optimum.hpp"

#include <gtest/gtest.h>

using namespace upwash;

namespace {

/// A leader and a chain of two: left2 flies behind left1, which flies behind the leader.
config::Scenario chain_of_two() {
  return config::parse_scenario(R"(name: chain
leaders:
  - id: leader
followers:
  - id: left1
    follows: leader
    start: [-3b, 1.4b, 0.3b]
    controller: nr
  - id: left2
    follows: left1
    start: [-3b, 1.4b, 0.3b]
    controller: nr
    nr: {dither: {omega_y_rps: 44, omega_z_rps: 44}}
)",
                                "chain");
}

std::vector<aero::AircraftPose> start_poses(const config::Scenario& sc) {
  std::vector<aero::AircraftPose> poses;
  for (const flight::AircraftState& s : sim::initial_states(sc)) poses.push_back(s.pose);
  return poses;
}

}  // namespace

TEST(FormationOptimum, PosesComposeDownAChain) {
  const config::Scenario sc = chain_of_two();
  const double b = sc.span_m();
  const std::vector<aero::AircraftPose> leaders = start_poses(sc);
  const std::vector<aero::AircraftPose> poses =
      sim::formation_poses(sc, leaders, {Eigen::Vector2d(1.0 * b, 0.2 * b), Eigen::Vector2d(1.0 * b, 0.2 * b)});
  const double alpha = sc.leaders[0].aircraft.alpha_rad;
  const Eigen::Vector3d one = aero::body_to_world(leaders[0], alpha, Eigen::Vector3d(-3 * b, b, 0.2 * b));
  EXPECT_NEAR((poses[1].position_m - one).norm(), 0.0, 1e-9);
  const Eigen::Vector3d two = aero::body_to_world(poses[1], alpha, Eigen::Vector3d(-3 * b, b, 0.2 * b));
  EXPECT_NEAR((poses[2].position_m - two).norm(), 0.0, 1e-9);
  // The same poses the run starts from, at the start offsets.
  const std::vector<aero::AircraftPose> at_start =
      sim::formation_poses(sc, leaders, {Eigen::Vector2d(1.4 * b, 0.3 * b), Eigen::Vector2d(1.4 * b, 0.3 * b)});
  for (std::size_t m = 0; m < sc.members(); ++m)
    EXPECT_NEAR((at_start[m].position_m - leaders[m].position_m).norm(), 0.0, 1e-9) << m;
}

TEST(FormationOptimum, JointBeatsIndividualOptimaAndIsALocalMinimum) {
  const config::Scenario sc = chain_of_two();
  const double b = sc.span_m();
  const aero::WakeModel model(sc.wake);
  const std::vector<aero::AircraftPose> leaders = start_poses(sc);
  // Individual optima, one after the other down the chain: left1's behind the leader (left2 is
  // behind it and does not count), then left2's behind left1 there.
  sim::FollowerOffsets individual{Eigen::Vector2d(1.4 * b, 0.3 * b), Eigen::Vector2d(1.4 * b, 0.3 * b)};
  for (std::size_t i = 0; i < 2; ++i) {
    const sim::Optimum o = sim::find_formation_optimum(model, sc, i, sim::formation_poses(sc, leaders, individual));
    individual[i] = Eigen::Vector2d(o.y_m, o.z_m);
  }
  const sim::FormationDrag at_individual = sim::formation_drag(model, sc, leaders, individual);
  EXPECT_LT(at_individual.total_delta_cd, 0.0);
  EXPECT_NEAR(at_individual.total_delta_cd, at_individual.delta_cd[0] + at_individual.delta_cd[1], 1e-15);

  const sim::FormationOptimum joint = sim::find_joint_optimum(model, sc, leaders, {individual});
  EXPECT_LE(joint.drag.total_delta_cd, at_individual.total_delta_cd);
  EXPECT_NEAR(joint.drag.total_saving_pct,
              -100 * joint.drag.total_delta_cd / (2 * sc.followers[0].aircraft.own_induced_drag()), 1e-9);
  // No coordinate step of 1e-3 b lowers the total: a local minimum.
  for (std::size_t i = 0; i < 2; ++i)
    for (int axis = 0; axis < 2; ++axis)
      for (const double sign : {1.0, -1.0}) {
        sim::FollowerOffsets p = joint.offsets_m;
        p[i][axis] += sign * 1e-3 * b;
        EXPECT_GE(sim::formation_drag(model, sc, leaders, p).total_delta_cd, joint.drag.total_delta_cd)
            << i << " " << axis << " " << sign;
      }
  // From a far start it finds the same minimum.
  const sim::FormationOptimum far = sim::find_joint_optimum(
      model, sc, leaders, {{Eigen::Vector2d(1.3 * b, 0.4 * b), Eigen::Vector2d(1.2 * b, 0.1 * b)}});
  EXPECT_NEAR(far.drag.total_delta_cd, joint.drag.total_delta_cd, 1e-6 * std::abs(joint.drag.total_delta_cd));
}

TEST(FormationOptimum, DepthCountsTheLinksToALeader) {
  const config::Scenario sc = chain_of_two();
  EXPECT_EQ(sim::follower_depth(sc, 0), 1);
  EXPECT_EQ(sim::follower_depth(sc, 1), 2);
}

TEST(FormationOptimum, RefusesStartsOfTheWrongSize) {
  const config::Scenario sc = chain_of_two();
  const aero::WakeModel model(sc.wake);
  EXPECT_THROW(sim::find_joint_optimum(model, sc, start_poses(sc), {}), std::invalid_argument);
  EXPECT_THROW(sim::find_joint_optimum(model, sc, start_poses(sc), {{Eigen::Vector2d::Zero()}}), std::invalid_argument);
}
