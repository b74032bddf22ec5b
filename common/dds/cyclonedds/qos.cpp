// Cyclone DDS backend: the vendor-neutral TopicQos (src/qos.cpp) as Cyclone policies.
#include "core.hpp"

namespace upwash::dds::detail {

dds_duration_t to_duration(std::chrono::nanoseconds value, bool zero_is_infinite) {
  if (zero_is_infinite && value.count() == 0) return DDS_INFINITY;
  return static_cast<dds_duration_t>(value.count());
}

dds_qos_t* make_endpoint_qos(const TopicQos& qos) {
  // Cyclone writers default to RELIABLE + VOLATILE + KEEP_LAST 1 and readers
  // to BEST_EFFORT, so every policy is set.
  dds_qos_t* out = dds_create_qos();
  dds_qset_reliability(
      out, qos.reliability == Reliability::reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT,
      to_duration(qos.max_blocking, false));
  dds_qset_durability(
      out, qos.durability == Durability::transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(out, DDS_HISTORY_KEEP_LAST, qos.history_depth);
  // What a TRANSIENT_LOCAL writer keeps for late readers is Cyclone's durability_service history
  // (default KEEP_LAST 1: a late reader got one Pose of 64), not the writer's history as in Fast
  // DDS; the same depth makes both vendors hand a late reader the same samples.
  dds_qset_durability_service(out, 0, DDS_HISTORY_KEEP_LAST, qos.history_depth, qos.max_samples(), qos.max_instances,
                              qos.history_depth);
  dds_qset_resource_limits(out, qos.max_samples(), qos.max_instances, qos.history_depth);
  dds_qset_deadline(out, to_duration(qos.deadline, true));
  dds_qset_liveliness(out, DDS_LIVELINESS_AUTOMATIC, to_duration(qos.liveliness_lease, true));
  return out;
}

}  // namespace upwash::dds::detail
