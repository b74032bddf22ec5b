// upwash-uav: one aircraft of the formation as a DDS participant (docs/PROTOCOL.md steps 3-4).
#pragma once

#include <string>

#include "fault_injection.hpp"
#include "upwash/service/cli.hpp"

namespace upwash::uav {

/// Parses "garbage", "crash-at=TICK" or "" (none); throws service::UsageError.
Fault parse_fault(const std::string& text);

/// Runs aircraft `id` of the context's scenario (the leader or a follower) until the run stops;
/// returns the exit code. Throws service::UsageError when `id` is not in the scenario.
int run_uav(const service::ServiceContext& context, const std::string& id, const Fault& fault);

}  // namespace upwash::uav
