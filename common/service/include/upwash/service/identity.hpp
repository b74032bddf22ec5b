// What a process says of itself in its DDS participant's user data, so that every other process
// (and the run's summary.json) knows which run, scenario, protocol and build it is, and a process
// started with another scenario or another protocol is refused (docs/PROTOCOL.md, "Identity").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "upwash/config/scenario.hpp"

namespace upwash::service {

/// One process's identity.
struct Identity {
  std::string run_id;           ///< the run it belongs to ("" = none)
  std::string scenario_digest;  ///< scenario_digest() of the scenario it was given
  std::int32_t protocol = 0;    ///< the IDL's protocol::version it was built with
  std::string vendor;           ///< its DDS vendor, e.g. "cyclonedds"
  std::string vendor_version;   ///< e.g. "0.10.2"
  std::string git_revision;     ///< the commit it was built from, or "unknown"
  std::int64_t pid = 0;         ///< its process id (on its own host)
};

/// This process's identity in run `run_id` with `scenario` (its build from program::build_info()).
Identity own_identity(std::string_view run_id, const config::Scenario& scenario);

/// 16 hex digits: FNV-1a (64 bit) of the resolved scenario (config::to_yaml), so two processes
/// given the same scenario (file, defaults filled in) agree and any differing value shows.
std::string scenario_digest(const config::Scenario& scenario);

/// The user-data text: "upwash/1 run=R scenario=D protocol=P vendor=V version=X git=G pid=N".
std::string encode(const Identity& identity);

/// The identity in a user-data text; none when it is not one of ours (another program's
/// participant, or no user data).
std::optional<Identity> parse_identity(std::string_view text);

/// Why `theirs` cannot run with `mine` ("" when it can): another scenario or another protocol.
/// A process of another run is never a conflict (runs do not meet: dds::run_partition).
std::string conflict(const Identity& mine, const Identity& theirs);

}  // namespace upwash::service
