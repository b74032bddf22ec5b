// Builds the components a scenario names; shared by the in-process simulation and the services.
#pragma once

#include "upwash/config/scenario.hpp"
#include "upwash/esc/extremum_seeker.hpp"
#include "upwash/flight/follower.hpp"
#include "upwash/flight/leader_path.hpp"

#include <memory>
#include <vector>

namespace upwash::sim {

/// A leader's path.
std::unique_ptr<flight::LeaderPath> make_leader_path(const config::LeaderSpec& leader);
/// Every member's state at tick 0 (members numbered as config::Scenario says): a leader where its
/// path starts, a follower at its start offset from the aircraft it follows, moving with it.
std::vector<flight::AircraftState> initial_states(const config::Scenario& scenario);
/// The follower's controller, started at its start offset.
std::unique_ptr<esc::ExtremumSeeker> make_seeker(const config::FollowerSpec& follower, double dt_s);
/// Follower `follower` of `scenario` (autopilot, noise stream derived from the scenario seed and
/// its id), at its start: `start` is initial_states(scenario).
std::unique_ptr<flight::Follower> make_follower(const config::Scenario& scenario, std::size_t follower,
                                                const std::vector<flight::AircraftState>& start);

}  // namespace upwash::sim
