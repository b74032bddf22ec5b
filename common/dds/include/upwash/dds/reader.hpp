// A typed DDS reader over the project's message structs.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "upwash/dds/participant.hpp"
#include "upwash/dds/status.hpp"
#include "upwash/dds/writer.hpp"  // EndpointOptions

namespace upwash::dds {

namespace detail {
class ReaderCore;  // defined by the vendor backend
}

/// Take everything available.
inline constexpr std::size_t kTakeAll = std::numeric_limits<std::size_t>::max();

/// What every Reader<Msg> has, independent of the message type.
class ReaderBase {
 public:
  /// Blocks until the reader holds something to take or `timeout` passes; true
  /// when it does. May return true and take() then yield nothing when only an
  /// instance state change arrived (a writer disposed or left).
  bool wait(std::chrono::nanoseconds timeout);
  /// The reader's current status.
  [[nodiscard]] ReaderStatus status() const;
  /// Blocks until at least `count` writers are matched or `timeout` passes;
  /// true when they are.
  bool wait_for_matched(std::int32_t count, std::chrono::nanoseconds timeout) const;
  /// Calls `callback` on a vendor thread each time data arrives (once per sample or per batch,
  /// as the vendor delivers them); an empty function removes it. Processing in that thread saves
  /// the thread switch a WaitSet costs per sample. For a writer in the same process the vendor
  /// may call it inside that write(), where a take() can still come out empty (Fast DDS): do
  /// not rely on it for local data. The callback must not block for long and must not destroy
  /// the reader; setting or removing it waits for a call in progress, so after
  /// on_data_available({}) returns the callback is no longer running.
  void on_data_available(std::function<void()> callback);
  /// The topic read, e.g. "upwash/Pose".
  [[nodiscard]] std::string_view topic_name() const noexcept;

  /// The backend's reader (for WaitSet only).
  [[nodiscard]] detail::ReaderCore& core() const noexcept { return *core_; }

  ReaderBase(ReaderBase&&) noexcept;
  ReaderBase& operator=(ReaderBase&&) noexcept;
  ReaderBase(const ReaderBase&) = delete;
  ReaderBase& operator=(const ReaderBase&) = delete;

 protected:
  ReaderBase(const Participant& participant, Topic topic, const EndpointOptions& options);
  ~ReaderBase();
  std::unique_ptr<detail::ReaderCore> core_;
};

/// Subscribes to Msg on its topic (topic_of<Msg>) with the topic's QoS
/// (src/qos.cpp). Instantiated by the vendor backend for every message type.
/// Samples come out oldest first per instance, as the project's structs.
template <class Msg>
class Reader : public ReaderBase {
 public:
  /// Creates the reader; throws Error when the vendor refuses.
  explicit Reader(const Participant& participant, const EndpointOptions& options = {});
  /// Removes up to `max_samples` samples from the reader and appends them to
  /// `out`; returns how many were appended. Never blocks.
  std::size_t take(std::vector<Msg>& out, std::size_t max_samples = kTakeAll);
  /// Removes and returns up to `max_samples` samples. Never blocks.
  std::vector<Msg> take(std::size_t max_samples = kTakeAll);
  /// Removes and returns the oldest sample, if any. Never blocks.
  std::optional<Msg> take_one();
  /// Removes every available sample and calls `fn(const Msg&)` on each, oldest first per
  /// instance; returns how many. Never blocks. The samples pass through a buffer kept per thread
  /// and type of `fn`, so that a warm reader allocates nothing; `fn` may call take_each itself.
  template <class Fn>
  std::size_t take_each(Fn&& fn) {
    thread_local std::vector<Msg> spare;
    std::vector<Msg> batch = std::move(spare);  // a nested take_each finds `spare` empty
    batch.clear();
    const std::size_t n = take(batch);
    for (const Msg& sample : batch) fn(sample);
    spare = std::move(batch);
    return n;
  }
};

}  // namespace upwash::dds
