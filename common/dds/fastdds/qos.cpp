// Fast DDS backend: the vendor-neutral TopicQos (src/qos.cpp) as Fast DDS policies.
#include <algorithm>

#include "core.hpp"

namespace upwash::dds::detail {
namespace {

// Fast DDS keeps this many samples allocated up front per endpoint (its
// default is 100) and grows up to max_samples.
constexpr std::int32_t kPreallocatedSamples = 64;

constexpr std::chrono::nanoseconds kHeartbeatPeriod = std::chrono::milliseconds{100};

// After sending a sample to a reader, the writer ignores that reader's NACKs of it for this
// long (it may still be in flight). Fast DDS re-arms the timer with every sample sent to every
// reader and, at its default of 0, wakes its event thread for each: one thread switch per sample
// and reader, measured as the largest cost left in a lockstep tick. While the timer is pending
// re-arming it costs nothing, so 5 ms turns that into one wake per 5 ms. A lost sample is then
// repaired at the next heartbeat after it (piggybacked, or kHeartbeatPeriod) rather than 5 ms
// sooner; on one host samples are lost only when a shared-memory port overflows.
constexpr std::chrono::nanoseconds kNackSuppression = std::chrono::milliseconds{5};

// Everything both endpoint kinds share. Fast DDS readers default to
// BEST_EFFORT and writers to TRANSIENT_LOCAL, so every policy is set.
template <class EndpointQos>
void apply_common(const TopicQos& qos, EndpointQos& out) {
  out.reliability().kind =
      qos.reliability == Reliability::reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  out.reliability().max_blocking_time = to_duration(qos.max_blocking, false);
  out.durability().kind = qos.durability == Durability::transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                                        : fdds::VOLATILE_DURABILITY_QOS;
  out.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  out.history().depth = qos.history_depth;
  out.resource_limits().max_instances = qos.max_instances;
  out.resource_limits().max_samples_per_instance = qos.history_depth;
  out.resource_limits().max_samples = qos.max_samples();
  out.resource_limits().allocated_samples = std::min(qos.max_samples(), kPreallocatedSamples);
  out.deadline().period = to_duration(qos.deadline, true);
  out.liveliness().kind = fdds::AUTOMATIC_LIVELINESS_QOS;
  out.liveliness().lease_duration = to_duration(qos.liveliness_lease, true);
  // The participant asserts AUTOMATIC liveliness this often; a third of the
  // lease leaves room for two lost announcements.
  out.liveliness().announcement_period = to_duration(qos.liveliness_lease / 3, true);
}

}  // namespace

eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds value, bool zero_is_infinite) {
  if (zero_is_infinite && value.count() == 0) return eprosima::fastrtps::c_TimeInfinite;
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(value);
  const auto nanoseconds = value - seconds;
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(seconds.count()),
                                        static_cast<std::uint32_t>(nanoseconds.count()));
}

void apply(const TopicQos& qos, fdds::DataWriterQos& writer_qos) {
  apply_common(qos, writer_qos);
  // Not a DDS policy but Fast DDS protocol timing: a reader acknowledges (and
  // asks for a lost sample again) only when the writer sends a heartbeat,
  // every 3 s by default. That made wait_for_acknowledgments() take 3 s and
  // would leave a lost sample 3 s behind; 100 ms is Cyclone's default. A profile may ask for a
  // shorter one (upwash-launch's host profiles for lossy links: services/launch/profile.cpp).
  auto& times = writer_qos.reliable_writer_qos().times;
  if (const auto ours = to_duration(kHeartbeatPeriod, false); ours < times.heartbeatPeriod) times.heartbeatPeriod = ours;
  writer_qos.reliable_writer_qos().times.nackSupressionDuration = to_duration(kNackSuppression, false);
}

void apply(const TopicQos& qos, fdds::DataReaderQos& reader_qos) { apply_common(qos, reader_qos); }

}  // namespace upwash::dds::detail
