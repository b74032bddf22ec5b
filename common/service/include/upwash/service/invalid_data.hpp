// Invalid samples taken from DDS: dropped, counted, the first of each kind logged once.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "upwash/dds/topics.hpp"

namespace upwash::service {

/// Why a sample was dropped (docs/PROTOCOL.md, "Invalid data").
enum class Invalid : std::uint8_t {
  non_finite,   ///< a NaN or infinite number
  unknown_id,   ///< an aircraft, follower or participant id that is not in the scenario
  unsolicited,  ///< a reply to a request this process never sent
  past_tick,    ///< a tick already done (or a second sample for a tick already held)
  future_tick,  ///< a tick too far ahead, or after the run's last tick
  mismatch,     ///< disagrees with the scenario (e.g. another AircraftInfo than ours)
  refused,      ///< the peer answered with an error status
  late,         ///< came after its deadline (wall-clock runs): valid but too late to use
};
inline constexpr std::size_t kInvalidKinds = 8;

/// A short name of each reason, for the log ("non-finite value", ...).
std::string_view describe(Invalid reason) noexcept;

/// Counts dropped samples by (reason, topic). The first sample of each (reason, topic) is logged
/// as one line on `log` (the detail text is built only then, so counting costs nothing); report()
/// prints the totals, e.g. at exit.
class InvalidData {
 public:
  /// `who` starts every line, e.g. "upwash-wake wake/0".
  explicit InvalidData(std::string who, std::FILE* log = stderr);

  /// Drops one sample of `topic` for `reason`. `detail()` returns a string describing the sample
  /// (sender, tick); it is called only for the first of its kind.
  template <class Detail>
  void drop(Invalid reason, dds::Topic topic, Detail&& detail) {
    if (count_and_is_first(reason, topic)) log_first(reason, topic, detail());
  }
  /// How many samples of `topic` were dropped for `reason`.
  [[nodiscard]] std::uint64_t count(Invalid reason, dds::Topic topic) const noexcept;
  /// How many samples were dropped in all.
  [[nodiscard]] std::uint64_t total() const noexcept { return total_; }
  /// One line per (reason, topic) seen, with its count; nothing when nothing was dropped.
  void report() const;

 private:
  bool count_and_is_first(Invalid reason, dds::Topic topic) noexcept;
  void log_first(Invalid reason, dds::Topic topic, const std::string& detail) const;

  std::string who_;
  std::FILE* log_;
  std::array<std::array<std::uint64_t, dds::kTopicCount>, kInvalidKinds> counts_{};
  std::uint64_t total_ = 0;
};

}  // namespace upwash::service
