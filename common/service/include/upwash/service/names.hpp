// Who takes part in a run: participant names, the process table (docs/PROTOCOL.md) and the
// aircraft of a scenario in member order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "upwash/config/scenario.hpp"

namespace upwash::service {

inline constexpr std::string_view kClockName = "clock";
inline constexpr std::string_view kRecorderName = "recorder";

/// "uav/ID".
std::string uav_name(std::string_view aircraft_id);
/// "esc/ID".
std::string esc_name(std::string_view follower_id);
/// "wake/I".
std::string wake_name(int shard);

/// The partition a follower's DragSample and its ESC's EscCommand travel in, so that each
/// reaches its own ESC and its own follower only (and the recorder) instead of every ESC and every
/// follower: the same routing as the DragReply partitions of common/dds (dds::reply_partition).
std::string follower_partition(std::string_view follower_id);
/// Partition pattern matching every follower's partition (the recorder's readers).
inline constexpr std::string_view kAllFollowerPartitions = "upwash.follower.*";

/// The partition an aircraft's Pose travels in, so that a follower reads the Pose of the aircraft
/// it follows only (one sample a tick, not one per aircraft).
std::string aircraft_partition(std::string_view aircraft_id);
/// Partition pattern matching every aircraft's partition (the wake field's and recorder's readers).
inline constexpr std::string_view kAllAircraftPartitions = "upwash.aircraft.*";

/// The wake-field shard that serves follower number `follower_index` (0-based, scenario order).
inline int shard_of(std::size_t follower_index, int shards) {
  return static_cast<int>(follower_index % static_cast<std::size_t>(shards));
}

/// The number of wake-field shards `upwash-launch --shards auto` starts for a scenario with
/// `followers` followers on a machine with `cores` cores: min(followers, max(1, (cores - 2) / 2)).
/// Two cores are left to the recorder and the clock, which every tick waits on, and a shard gets
/// two of the rest: a shard is one more process among the N uav and F esc ones, so on a small
/// machine it buys context switches, not parallel work (README, performance: "Cost against size").
/// Never more shards than followers (an idle shard only costs), never fewer than one.
int auto_shards(std::size_t followers, unsigned cores) noexcept;

/// Why `id` cannot be a run id ("" when it can): 1 to 32 letters, digits or '-' (it goes into
/// partition names: dds::run_partition).
std::string run_id_reason(const std::string& id);

/// The programs a run is made of.
enum class Program { recorder, wake, esc, uav, clock };

/// The file name of `program`'s executable, e.g. "upwash-wake".
std::string_view executable_name(Program program) noexcept;

/// One process of a run.
struct ProcessSpec {
  std::string name;  ///< its participant name, e.g. "uav/follower1"
  Program program = Program::recorder;
  /// The flags the scenario decides, e.g. {"--id", "follower1"}; every process also takes
  /// --scenario and --domain, the recorder --out.
  std::vector<std::string> arguments;
  bool barrier = false;  ///< gates the clock's ticks (the recorder only)
};

/// Every process of a run of `scenario` with `shards` wake-field shards, in start order: the
/// recorder, wake/0 .. wake/shards-1, every esc, every uav (the leaders first), the clock, which
/// starts the run once it has heard from all the others.
std::vector<ProcessSpec> process_table(const config::Scenario& scenario, int shards);

/// A participant the clock waits for.
struct ExpectedParticipant {
  std::string name;
  bool barrier = false;  ///< gates the clock's ticks (the recorder only)
};

/// Everyone in the process table but the clock itself, in its order.
std::vector<ExpectedParticipant> expected_participants(const config::Scenario& scenario, int shards);

/// The aircraft of a scenario as formation members (config::Scenario's numbering: the leaders,
/// then the followers, in file order), the order in which every run superposes their wakes.
class AircraftIndex {
 public:
  explicit AircraftIndex(const config::Scenario& scenario);
  /// Number of aircraft (leaders and followers).
  [[nodiscard]] std::size_t size() const noexcept { return ids_.size(); }
  /// Member index of `id`, or -1 when it is not in the scenario.
  [[nodiscard]] int find(std::string_view id) const noexcept;
  /// Follower index (0-based, scenario order) of `id`, or -1 when it is not a follower.
  [[nodiscard]] int find_follower(std::string_view id) const noexcept;
  /// The id of member `member`.
  [[nodiscard]] const std::string& id(std::size_t member) const { return ids_[member]; }
  /// The id of follower `follower`.
  [[nodiscard]] const std::string& follower_id(std::size_t follower) const { return ids_[leaders_ + follower]; }
  /// Number of leaders (members 0 .. leaders() - 1).
  [[nodiscard]] std::size_t leaders() const noexcept { return leaders_; }
  /// Number of followers.
  [[nodiscard]] std::size_t followers() const noexcept { return ids_.size() - leaders_; }

 private:
  std::vector<std::string> ids_;
  std::size_t leaders_ = 0;
};

}  // namespace upwash::service
