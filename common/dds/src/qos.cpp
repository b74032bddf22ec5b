// The topic table: name, type, key and QoS of every topic, with the reason for
// each choice. This is the only place topic QoS is decided; the vendor
// backends translate a TopicQos to their own policy objects and set every
// policy listed in TopicQos explicitly on both writers and readers (the
// vendors' defaults differ: Fast DDS writers are RELIABLE + TRANSIENT_LOCAL
// and readers BEST_EFFORT; Cyclone writers RELIABLE + VOLATILE + KEEP_LAST 1,
// readers BEST_EFFORT). Policies not listed keep the DDS standard default,
// which both vendors share: ownership SHARED, destination order
// BY_RECEPTION_TIMESTAMP, infinite lifespan, no time-based filter.
#include <array>
#include <string>

#include "upwash/dds/qos.hpp"
#include "upwash/dds/topics.hpp"

namespace upwash::dds {
namespace {

using namespace std::chrono_literals;

/// A reliable write() that finds the history full (Cyclone also throttles on
/// unacknowledged bytes) may block this long before it fails with an Error.
/// 100 ms is both vendors' default, written down here so it is a choice.
constexpr std::chrono::nanoseconds kMaxBlocking = 100ms;

struct TopicRow {
  Topic topic;
  std::string_view name;       // DDS topic name
  std::string_view type_name;  // registered type name: the IDL's qualified name
  bool keyed;                  // has a @key: one instance per aircraft or participant
  Reliability reliability;
  Durability durability;
  std::int32_t history_depth;  // KEEP_LAST, per instance
  bool per_tick;               // published once per tick per instance: deadline applies
};

// Per-tick data is TRANSIENT_LOCAL at its KEEP_LAST depth: a reader that
// matches late still gets the writer's recent samples. That makes readiness
// exact for readers no writer can count (a second wake shard's Pose reader:
// without it a Pose(0) written before that match was lost and the run hung,
// the old two-shards flake) and lets a restarted process pick up what its
// live peers wrote while it was down (docs/PROTOCOL.md, "Faults"). The clock's
// window keeps every writer within kTickHistoryDepth ticks of the slowest
// reader, so the depth always still holds what a late reader needs. It costs
// nothing per sample: a reliable writer keeps that history anyway.
// All topics are RELIABLE: lockstep (DESIGN.md section 3) computes tick k only
// once every input tagged k is there, so one lost sample stalls the run rather
// than degrading it. Liveliness is AUTOMATIC with the deployment's lease
// (infinite by default: see QosOptions). Deadline applies to the per-tick
// topics only, and only when the deployment sets one (wall-clock runs).
constexpr std::array<TopicRow, kTopicCount> kTopicTable = {{
    // The static description of an aircraft. TRANSIENT_LOCAL so that a process
    // that starts late (a restarted wake-field shard, the recorder, a follower
    // in a reverse-order start) still learns the formation; KEEP_LAST 1 because
    // only the latest description of an aircraft matters. Not periodic.
    {Topic::AircraftInfo, "upwash/AircraftInfo", "upwash::msg::AircraftInfo", true, Reliability::reliable,
     Durability::transient_local, 1, false},
    // Every aircraft's pose every tick. Depth kPerTickHistoryDepth per
    // aircraft (64 ms at 1 kHz): a reader that falls further behind one aircraft
    // loses a sample, which then shows in sample_lost_count.
    {Topic::Pose, "upwash/Pose", "upwash::msg::Pose", true, Reliability::reliable, Durability::transient_local,
     kPerTickHistoryDepth, true},
    // A follower's drag request. Keyed by follower so that one follower's
    // requests can never displace another's (KEEP_LAST depth counts per
    // instance). Depth 16: a follower has one request per tick outstanding,
    // plus its resends.
    {Topic::DragRequest, "upwash/DragRequest", "upwash::msg::DragRequest", true, Reliability::reliable,
     Durability::transient_local, 16, true},
    // The wake-field service's reply, written into the asking follower's
    // partition (reply_partition()) so that it is not fanned out to every
    // client. Keyed and sized like the request it answers.
    {Topic::DragReply, "upwash/DragReply", "upwash::msg::DragReply", true, Reliability::reliable,
     Durability::transient_local, 16, true},
    // A follower's drag measurement, the ESC's input, every tick. Depth as Pose.
    {Topic::DragSample, "upwash/DragSample", "upwash::msg::DragSample", true, Reliability::reliable,
     Durability::transient_local, kPerTickHistoryDepth, true},
    // The ESC's command for one tick; a lost command stalls its follower.
    // Depth 16: the ESC is at most a tick or two ahead of its aircraft.
    {Topic::EscCommand, "upwash/EscCommand", "upwash::msg::EscCommand", true, Reliability::reliable,
     Durability::transient_local, 16, true},
    // The ESC's estimates, for the record only; still RELIABLE so the
    // recorder's table is complete and comparable with the in-process run.
    // Depth as Pose, for a recorder that falls behind while writing files.
    {Topic::EscState, "upwash/EscState", "upwash::msg::EscState", true, Reliability::reliable,
     Durability::transient_local, kPerTickHistoryDepth, true},
    // The lockstep clock (one writer, no key). TRANSIENT_LOCAL so a process
    // that joins late gets the current tick at once instead of waiting for the
    // next one (it drops the older ones as ticks from the past). Depth
    // kTickHistoryDepth: the clock never runs more than its window (at most
    // this depth) ahead of the slowest participant.
    {Topic::ClockTick, "upwash/Tick", "upwash::msg::ClockTick", false, Reliability::reliable,
     Durability::transient_local, kTickHistoryDepth, true},
    // "I finished tick k", one instance per participant. The clock advances
    // only when every participant has reported, so a lost report stalls the
    // run. Depth 16 per participant. VOLATILE: every participant repeats its
    // latest Progress every 50 ms, so a late reader (a restarted clock) learns
    // it at once without history.
    {Topic::Progress, "upwash/Progress", "upwash::msg::Progress", true, Reliability::reliable, Durability::volatile_,
     16, true},
    // Start or stop the run (no key). The latest command is the state of the
    // run: TRANSIENT_LOCAL KEEP_LAST 1, so a process that starts after the run
    // did still learns it has started (or stopped). Not periodic.
    {Topic::RunControl, "upwash/RunControl", "upwash::msg::RunControl", false, Reliability::reliable,
     Durability::transient_local, 1, false},
    // A follower's fail-safe mode, on change only (docs/PROTOCOL.md, Fail-safe). TRANSIENT_LOCAL
    // with depth 16 per follower: a late or restarted recorder still learns the recent changes.
    {Topic::FollowerStatus, "upwash/FollowerStatus", "upwash::msg::FollowerStatus", true, Reliability::reliable,
     Durability::transient_local, 16, false},
}};

constexpr bool table_is_in_topic_order() {
  for (std::size_t i = 0; i < kTopicTable.size(); ++i) {
    if (kTopicTable[i].topic != kAllTopics[i]) return false;
  }
  return true;
}
static_assert(table_is_in_topic_order(), "kTopicTable must list the topics in Topic order");

const TopicRow& row(Topic topic) noexcept { return kTopicTable[static_cast<std::size_t>(topic)]; }

}  // namespace

std::string_view topic_name(Topic topic) noexcept { return row(topic).name; }

std::string_view type_name(Topic topic) noexcept { return row(topic).type_name; }

bool topic_is_keyed(Topic topic) noexcept { return row(topic).keyed; }

std::string run_partition(std::string_view run_id, std::string_view partition) {
  if (run_id.empty()) return std::string(partition);
  std::string out = std::string("upwash.run.").append(run_id);
  if (!partition.empty()) out.append(".").append(partition);
  return out;
}

std::string reply_partition(std::string_view follower_id) { return std::string("upwash.reply.").append(follower_id); }

TopicQos topic_qos(Topic topic, const QosOptions& options) {
  const TopicRow& r = row(topic);
  TopicQos qos;
  qos.reliability = r.reliability;
  qos.durability = r.durability;
  qos.history_depth = r.history_depth;
  // Keyed topics hold one instance per aircraft (or participant): raise Fast
  // DDS's default of 10 instances, after which write() fails.
  qos.max_instances = r.keyed ? kMaxInstancesPerTopic : 1;
  qos.deadline = r.per_tick ? options.deadline : std::chrono::nanoseconds{0};
  qos.liveliness_lease = options.liveliness_lease;
  qos.max_blocking = kMaxBlocking;
  return qos;
}

}  // namespace upwash::dds
