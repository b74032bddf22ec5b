// upwash-uav's test-only fault injection (--fault): an aircraft that misbehaves on purpose, so that
// the tests can show the other processes drop what it sends and notice when it dies.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "upwash/config/scenario.hpp"
#include "upwash/dds/participant.hpp"

namespace upwash::uav {

/// What to inject (--fault).
struct Fault {
  /// Each tick, besides the valid samples, publish invalid ones: a NaN Pose under our own id
  /// (before the valid one), a DragRequest from an id not in the scenario, a DragSample with a NaN
  /// cost, an EscCommand for another follower with a past tick.
  bool garbage = false;
  /// std::abort() on reaching this tick.
  std::optional<std::uint64_t> crash_at_tick;
  /// From this tick on publish no Pose, but stay alive and repeat Progress (a stalled run).
  std::optional<std::uint64_t> stall_at_tick;
};

class GarbageWriters;

/// Injects one aircraft's faults, tick by tick.
class FaultInjector {
 public:
  /// For aircraft `own_id` of `scenario`, which says `who` in its messages; the garbage fault's
  /// writers of their own on `participant`, so the valid streams stay untouched.
  FaultInjector(const dds::Participant& participant, const config::Scenario& scenario, const std::string& own_id,
                const Fault& fault, std::string who);
  ~FaultInjector();
  FaultInjector(const FaultInjector&) = delete;
  FaultInjector& operator=(const FaultInjector&) = delete;

  /// The faults due at `tick` (at `t_s`), before the aircraft publishes its pose of it: aborts
  /// on the crash tick, publishes the tick's invalid samples. False: publish no Pose (stalled).
  bool before_pose(std::uint64_t tick, double t_s);

 private:
  Fault fault_;
  std::string who_;
  std::unique_ptr<GarbageWriters> garbage_;
};

}  // namespace upwash::uav
