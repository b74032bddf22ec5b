// Cyclone DDS 0.10 backend: the vendor entities behind Participant, Writer,
// Reader and WaitSet. Only this folder sees Cyclone headers.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <dds/dds.h>

#include "internal.hpp"
#include "upwash/dds/participant.hpp"
#include "upwash/dds/qos.hpp"
#include "upwash/dds/status.hpp"
#include "upwash/dds/writer.hpp"

namespace upwash::dds::detail {

/// Cyclone duration of a std::chrono duration; zero maps to DDS_INFINITY when
/// `zero_is_infinite`.
dds_duration_t to_duration(std::chrono::nanoseconds value, bool zero_is_infinite);

/// A new Cyclone QoS object holding the vendor-neutral description; the caller deletes it.
dds_qos_t* make_endpoint_qos(const TopicQos& qos);

/// The generated topic descriptor of the topic's type.
const dds_topic_descriptor_t& topic_descriptor(Topic topic);

/// The vendor's reason for a negative return code, for Error messages.
std::string reason(dds_return_t code);

/// Owns one Cyclone entity handle and deletes it (and its children).
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { reset(); }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  void reset() noexcept {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }
  [[nodiscard]] dds_entity_t get() const noexcept { return handle_; }

 private:
  dds_entity_t handle_ = 0;
};

class ParticipantCore {
 public:
  explicit ParticipantCore(const ParticipantOptions& options);
  ~ParticipantCore();
  ParticipantCore(const ParticipantCore&) = delete;
  ParticipantCore& operator=(const ParticipantCore&) = delete;

  /// The topic entity, created on first use.
  dds_entity_t topic(Topic topic);

  /// The other participants alive on the domain (read from the DCPSParticipant built-in topic).
  std::vector<PeerParticipant> peers() const;

  const ParticipantOptions options;
  [[nodiscard]] dds_entity_t participant() const noexcept { return participant_.get(); }

 private:
  Entity participant_;
  Entity peer_reader_;  ///< the DCPSParticipant built-in topic, read (never taken) by peers()
  std::mutex mutex_;
  std::array<dds_entity_t, kTopicCount> topics_{};
};

class WriterCore {
 public:
  WriterCore(std::shared_ptr<ParticipantCore> participant, Topic topic, const EndpointOptions& options);
  ~WriterCore();
  WriterCore(const WriterCore&) = delete;
  WriterCore& operator=(const WriterCore&) = delete;

  /// Writes one generated-type sample; throws Error on failure.
  void write(const void* wire_sample);
  /// Disposes the instance of the generated-type sample's key.
  void dispose(const void* wire_sample);
  WriterStatus status() const;
  bool wait_for_acknowledgments(std::chrono::nanoseconds timeout) const;

  const Topic topic;

 private:
  std::shared_ptr<ParticipantCore> participant_;
  Entity publisher_;  // owns the writer
  dds_entity_t writer_ = 0;
};

class ReaderCore {
 public:
  ReaderCore(std::shared_ptr<ParticipantCore> participant, Topic topic, const EndpointOptions& options);
  ~ReaderCore();
  ReaderCore(const ReaderCore&) = delete;
  ReaderCore& operator=(const ReaderCore&) = delete;

  /// Takes up to `max_samples` samples with valid data and calls
  /// `consume(const WireType&)` on each (loaned from Cyclone for the duration
  /// of the call); returns how many. Samples that only carry an instance
  /// state change are skipped.
  template <class WireType, class Consume>
  std::size_t take(std::size_t max_samples, Consume consume);
  bool wait(std::chrono::nanoseconds timeout);
  ReaderStatus status() const;
  void on_data_available(std::function<void()> callback);

  /// The condition a WaitSet attaches: "holds samples".
  [[nodiscard]] dds_entity_t condition() const noexcept { return condition_; }

  const Topic topic;

 private:
  static void on_liveliness_changed(dds_entity_t reader, dds_liveliness_changed_status_t status, void* self);
  static void on_data(dds_entity_t reader, void* self);

  std::shared_ptr<ParticipantCore> participant_;
  std::atomic<std::int32_t> alive_writers_{0};
  std::atomic<std::int64_t> liveliness_lost_{0};
  DataCallback data_callback_;  // declared before the reader: outlives its listener
  Entity waitset_;              // this reader's own wait set, for wait()
  Entity subscriber_;           // owns the reader and its read condition
  dds_entity_t reader_ = 0;
  dds_entity_t condition_ = 0;
};

class WaitSetCore {
 public:
  explicit WaitSetCore(const std::shared_ptr<ParticipantCore>& participant);
  ~WaitSetCore();
  WaitSetCore(const WaitSetCore&) = delete;
  WaitSetCore& operator=(const WaitSetCore&) = delete;

  void attach(ReaderCore& reader);
  void detach(ReaderCore& reader);
  std::size_t wait(std::chrono::nanoseconds timeout);
  void wake();

 private:
  std::shared_ptr<ParticipantCore> participant_;
  Entity waitset_;
  Entity guard_;
};

// Cyclone detaches a deleted reader's condition from every wait set itself,
// so no links need keeping (unlike Fast DDS).

template <class WireType, class Consume>
std::size_t ReaderCore::take(std::size_t max_samples, Consume consume) {
  constexpr std::size_t kBatch = 64;
  std::size_t taken = 0;
  while (taken < max_samples) {
    void* samples[kBatch] = {};  // null: Cyclone loans its own buffers
    dds_sample_info_t infos[kBatch];
    const std::size_t want = std::min(kBatch, max_samples - taken);
    const dds_return_t n = dds_take(reader_, samples, infos, want, static_cast<std::uint32_t>(want));
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      consume(*static_cast<const WireType*>(samples[i]));
      ++taken;
    }
    dds_return_loan(reader_, samples, n);
    if (static_cast<std::size_t>(n) < want) break;
  }
  return taken;
}

}  // namespace upwash::dds::detail
