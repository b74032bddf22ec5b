// Vendor-neutral QoS: what every topic gets, described once (src/qos.cpp) and
// applied by each backend. Vendor defaults differ, so every policy that
// matters is set explicitly.
#pragma once

#include <chrono>
#include <cstdint>

#include "upwash/dds/topics.hpp"

namespace upwash::dds {

/// Deployment-wide timing choices; every process of one run must use the same
/// values, because DDS refuses to match a writer that offers a longer deadline
/// or liveliness lease than its reader requests.
struct QosOptions {
  /// Longest allowed gap between two samples of one instance on the per-tick
  /// topics; zero means no deadline. Off in lockstep (a tick takes as long as
  /// the slowest process needs); in wall-clock runs a few ticks.
  std::chrono::nanoseconds deadline{0};
  /// A writer whose process has not asserted liveliness for this long counts as
  /// lost (AUTOMATIC liveliness: asserted by the DDS stack, not the
  /// application, so a process blocked in a lockstep wait stays alive). Zero
  /// means infinite, the default: Fast DDS re-arms a timer, waking its event
  /// thread, on every write to a topic with a finite lease (on the per-tick
  /// topics one thread switch per sample, a fifth of a lockstep tick's cost),
  /// and did not report a killed process's writers lost anyway. The services
  /// notice a dead process by its silence instead (docs/PROTOCOL.md).
  std::chrono::nanoseconds liveliness_lease{0};
};

enum class Reliability { best_effort, reliable };
enum class Durability { volatile_, transient_local };

/// The QoS of one topic, the same on its writers and readers.
struct TopicQos {
  Reliability reliability = Reliability::reliable;
  Durability durability = Durability::volatile_;
  std::int32_t history_depth = 1;                ///< KEEP_LAST depth, counted per instance (per key)
  std::int32_t max_instances = 1;                ///< keys one writer or reader holds at once
  std::chrono::nanoseconds deadline{0};          ///< zero: infinite
  std::chrono::nanoseconds liveliness_lease{0};  ///< zero: infinite; kind AUTOMATIC
  std::chrono::nanoseconds max_blocking{0};      ///< longest a reliable write() may block
  /// Resource limit on samples per writer or reader (max_instances * history_depth).
  [[nodiscard]] std::int32_t max_samples() const noexcept { return max_instances * history_depth; }
};

/// KEEP_LAST depth (per instance) of the per-tick data topics Pose, DragSample and EscState: a
/// reader may fall this many ticks behind one aircraft before a sample is overwritten. Code that
/// holds ticks in a ring sized by it (the wake field's poses, the recorder's ticks) uses this.
inline constexpr std::int32_t kPerTickHistoryDepth = 64;
/// KEEP_LAST depth of the Tick topic: ticks the clock may have out beyond the slowest reader's
/// take, so the largest lockstep window.
inline constexpr std::int32_t kTickHistoryDepth = 8;
static_assert(kTickHistoryDepth <= kPerTickHistoryDepth,
              "the lockstep window keeps every producer within kTickHistoryDepth ticks: inside the data topics' depth");

/// Most aircraft (or participants) one keyed writer or reader can hold. Fast
/// DDS allows only 10 instances by default, after which write() fails.
inline constexpr std::int32_t kMaxInstancesPerTopic = 128;

/// The QoS of `topic` under the deployment's `options` (the table in src/qos.cpp).
TopicQos topic_qos(Topic topic, const QosOptions& options);

}  // namespace upwash::dds
