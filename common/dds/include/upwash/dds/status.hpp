// Communication status of one writer or reader, the same for both vendors.
#pragma once

#include <cstdint>

namespace upwash::dds {

/// What a reader knows about the writers it matched. Counters are totals since
/// the reader was created.
struct ReaderStatus {
  std::int32_t matched_writers = 0;  ///< writers matched now
  std::int32_t alive_writers = 0;    ///< matched writers whose liveliness holds now
  /// Times a matched writer stopped being alive: its lease expired (the
  /// process died or hangs in the DDS stack) or it went away. Cyclone DDS
  /// removes a dead writer when its lease expires, Fast DDS marks it not alive
  /// first; both count once here.
  std::int64_t liveliness_lost_count = 0;
  std::int64_t deadline_missed_count = 0;  ///< per-instance deadline periods without a sample
  std::int64_t sample_lost_count = 0;      ///< samples the reader will never see (e.g. overwritten)
  /// Writers not matched because their QoS does not fit (e.g. a process run
  /// with a longer deadline or liveliness lease than this one).
  std::int64_t incompatible_qos_count = 0;
};

/// What a writer knows about the readers it matched. Counters are totals since
/// the writer was created.
struct WriterStatus {
  std::int32_t matched_readers = 0;         ///< readers matched now
  std::int64_t liveliness_lost_count = 0;   ///< times this writer failed to assert its liveliness
  std::int64_t deadline_missed_count = 0;   ///< per-instance deadline periods this writer did not write
  std::int64_t incompatible_qos_count = 0;  ///< readers not matched because their QoS does not fit
};

}  // namespace upwash::dds
