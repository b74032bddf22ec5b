#include "upwash/service/names.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace upwash::service {

std::string uav_name(std::string_view aircraft_id) { return std::string("uav/").append(aircraft_id); }

std::string esc_name(std::string_view follower_id) { return std::string("esc/").append(follower_id); }

std::string wake_name(int shard) { return "wake/" + std::to_string(shard); }

std::string follower_partition(std::string_view follower_id) {
  return std::string("upwash.follower.").append(follower_id);
}

std::string aircraft_partition(std::string_view aircraft_id) {
  return std::string("upwash.aircraft.").append(aircraft_id);
}

int auto_shards(std::size_t followers, unsigned cores) noexcept {
  const std::size_t by_cores = cores > 2 ? (cores - 2) / 2 : 0;  // 0 cores: unknown
  return static_cast<int>(std::max<std::size_t>(1, std::min(followers, by_cores)));
}

std::string_view executable_name(Program program) noexcept {
  switch (program) {
    case Program::recorder:
      return "upwash-recorder";
    case Program::wake:
      return "upwash-wake";
    case Program::esc:
      return "upwash-esc";
    case Program::uav:
      return "upwash-uav";
    case Program::clock:
      return "upwash-clock";
  }
  return {};
}

std::vector<ProcessSpec> process_table(const config::Scenario& sc, int shards) {
  const std::string shard_count = std::to_string(shards);
  std::vector<ProcessSpec> table;
  // Only the recorder gates the ticks: it counts a tick done once it holds every aircraft's and
  // every follower's samples of it, so its progress bounds everyone's, at one Progress sample
  // per tick instead of one per aircraft too (docs/PROTOCOL.md, step 2).
  table.push_back({std::string(kRecorderName), Program::recorder, {}, true});
  for (int i = 0; i < shards; ++i)
    table.push_back({wake_name(i), Program::wake, {"--shard", std::to_string(i), "--shards", shard_count}, false});
  for (const config::FollowerSpec& f : sc.followers)
    table.push_back({esc_name(f.id), Program::esc, {"--id", f.id}, false});
  for (const config::LeaderSpec& l : sc.leaders) table.push_back({uav_name(l.id), Program::uav, {"--id", l.id}, false});
  for (const config::FollowerSpec& f : sc.followers)
    table.push_back({uav_name(f.id), Program::uav, {"--id", f.id}, false});
  table.push_back({std::string(kClockName), Program::clock, {"--shards", shard_count}, false});
  return table;
}

std::vector<ExpectedParticipant> expected_participants(const config::Scenario& sc, int shards) {
  std::vector<ExpectedParticipant> out;
  for (ProcessSpec& p : process_table(sc, shards))
    if (p.program != Program::clock) out.push_back({std::move(p.name), p.barrier});
  return out;
}

AircraftIndex::AircraftIndex(const config::Scenario& sc) : leaders_(sc.leaders.size()) {
  for (std::size_t m = 0; m < sc.members(); ++m) ids_.push_back(sc.member_id(m));
}

int AircraftIndex::find(std::string_view id) const noexcept {
  // A formation has a handful of aircraft: a linear scan beats hashing the id.
  for (std::size_t i = 0; i < ids_.size(); ++i)
    if (ids_[i] == id) return static_cast<int>(i);
  return -1;
}

int AircraftIndex::find_follower(std::string_view id) const noexcept {
  const int member = find(id);
  return member >= static_cast<int>(leaders_) ? member - static_cast<int>(leaders_) : -1;
}

std::string run_id_reason(const std::string& id) {
  const bool ok = !id.empty() && id.size() <= 32 &&
                  std::all_of(id.begin(), id.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-'; });
  return ok ? std::string() : std::string("1 to 32 letters, digits or '-'");
}

}  // namespace upwash::service
