// A participant's Progress{name, tick_done}: published as it advances (coalesced), repeated while idle.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "upwash/dds/messages.hpp"
#include "upwash/dds/participant.hpp"
#include "upwash/dds/writer.hpp"

namespace upwash::service {

using SteadyClock = std::chrono::steady_clock;

/// Repeat period of the latest Progress while a process waits (docs/PROTOCOL.md, step 1):
/// discovery may drop the first sample, and a repeat costs nothing.
inline constexpr std::chrono::milliseconds kProgressRepeat{50};
/// advance() publishes at once when tick_done is this far past the last published value...
inline constexpr std::uint64_t kProgressStride = 2;
/// ...and otherwise at the latest this long after it changed. Every Progress is a DDS sample the
/// clock must take; with the lockstep window of 4 the clock still releases every tick before it
/// is needed when it sees tick_done one tick late, so half of them are saved for nothing.
inline constexpr std::chrono::microseconds kProgressFlush{1000};

/// Owns the Progress writer of one participant.
class ProgressReporter {
 public:
  /// Creates the writer; nothing is published until publish() or advance(). With
  /// `repeats_only` (wall-clock runs, where no barrier waits for it) advance() publishes nothing
  /// and the repeats carry the value.
  ProgressReporter(const dds::Participant& participant, std::string name, bool repeats_only = false);
  /// Publishes tick_done now.
  void publish(std::uint64_t tick_done);
  /// Sets tick_done: published now when kProgressStride past the last published value, otherwise
  /// by publish_due() within kProgressFlush.
  void advance(std::uint64_t tick_done, SteadyClock::time_point now);
  /// Sets tick_done without publishing it; the repeats carry it (for participants the clock does
  /// not wait for, so that their progress costs no sample per tick).
  void set(std::uint64_t tick_done) noexcept { latest_.tick_done = tick_done; }
  /// Publishes a value advance() held back once kProgressFlush has passed, or repeats the latest
  /// value when nothing was published for kProgressRepeat. Nothing before the first publication.
  void publish_due(SteadyClock::time_point now);
  /// When publish_due() has something to do next (never before the first publication).
  [[nodiscard]] SteadyClock::time_point next_due() const noexcept;
  /// The latest tick_done.
  [[nodiscard]] std::uint64_t tick_done() const noexcept { return latest_.tick_done; }
  /// The latest tick_done actually published.
  [[nodiscard]] std::uint64_t published() const noexcept { return published_value_; }
  /// What the participant waits for, in words ("" = nothing): called for each repeat only (a
  /// participant that repeats is waiting), never on the per-tick path, so it may build a string.
  using WaitReason = std::function<std::string()>;
  void describe_wait(WaitReason reason) { wait_reason_ = std::move(reason); }

 private:
  void write(SteadyClock::time_point now);
  WaitReason wait_reason_;

  dds::Writer<dds::Progress> writer_;
  dds::Progress latest_;
  std::uint64_t published_value_ = 0;
  bool repeats_only_;
  bool published_ = false;
  bool held_back_ = false;
  SteadyClock::time_point last_{};
  SteadyClock::time_point held_since_{};
};

}  // namespace upwash::service
