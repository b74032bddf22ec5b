// The formation optimum: the followers' offsets that minimise the formation's total induced drag
// jointly, against which the point where the followers' ESCs end (each seeking its own drag) is judged.
#pragma once

#include "upwash/aero/formation_wake.hpp"
#include "upwash/aero/wake_model.hpp"
#include "upwash/config/scenario.hpp"

#include <Eigen/Core>
#include <vector>

namespace upwash::sim {

/// Every follower's (y, z) [m] in the body frame of the aircraft it follows (its x stays its start x).
using FollowerOffsets = std::vector<Eigen::Vector2d>;

/// The induced drag of a formation at given offsets.
struct FormationDrag {
  std::vector<double> delta_cd;   ///< per follower, Delta C_D in the superposed wake of every aircraft ahead [-]
  double total_delta_cd = 0.0;    ///< sum over the followers [-] (leaders fly ahead of everyone)
  double total_saving_pct = 0.0;  ///< -total_delta_cd as a percentage of the followers' summed own induced drag
};

/// A joint optimum and where it was found.
struct FormationOptimum {
  FollowerOffsets offsets_m;
  FormationDrag drag;
};

/// Every member's world pose with the leaders where `leader_poses` (member order; only the leaders'
/// entries are read) has them and follower i at (start x, offsets_m[i]) in the body frame of the
/// aircraft it follows, that aircraft's heading: chains compose.
std::vector<aero::AircraftPose> formation_poses(const config::Scenario& scenario,
                                                const std::vector<aero::AircraftPose>& leader_poses,
                                                const FollowerOffsets& offsets_m);

/// The formation's induced drag with the followers at `offsets_m` (formation_poses).
FormationDrag formation_drag(const aero::WakeModel& model, const config::Scenario& scenario,
                             const std::vector<aero::AircraftPose>& leader_poses, const FollowerOffsets& offsets_m);

/// Joint search of the formation's total Delta C_D over all followers' (y, z) at once (2F
/// dimensions): a cyclic compass search (each coordinate in turn, +-step, moving on any
/// improvement; the step halves from 0.05 b after a sweep without one, down to 1e-6 b), started
/// from each of `starts` (e.g. the ESCs' end formation and the individual optima); the lowest wins.
/// Each follower stays inside its envelope box and on its start side. Throws std::invalid_argument
/// when `starts` is empty or a start has not one offset per follower.
FormationOptimum find_joint_optimum(const aero::WakeModel& model, const config::Scenario& scenario,
                                    const std::vector<aero::AircraftPose>& leader_poses,
                                    const std::vector<FollowerOffsets>& starts);

/// Number of `follows` links from follower `follower` to a leader (1: it follows a leader).
int follower_depth(const config::Scenario& scenario, std::size_t follower);

}  // namespace upwash::sim
