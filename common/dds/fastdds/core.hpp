// Fast DDS 2.9 backend: the vendor objects behind Participant, Writer, Reader
// and WaitSet. Only this folder sees Fast DDS headers.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/ReadCondition.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include "internal.hpp"
#include "upwash/dds/participant.hpp"
#include "upwash/dds/qos.hpp"
#include "upwash/dds/status.hpp"
#include "upwash/dds/writer.hpp"

namespace upwash::dds::detail {

namespace fdds = eprosima::fastdds::dds;
namespace fastrtps = eprosima::fastrtps;
using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

/// Fast DDS Duration_t of a std::chrono duration; zero maps to infinite when
/// `zero_is_infinite`.
eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds value, bool zero_is_infinite);

/// Fills a DataWriterQos from the vendor-neutral description.
void apply(const TopicQos& qos, fdds::DataWriterQos& writer_qos);
/// Fills a DataReaderQos from the vendor-neutral description.
void apply(const TopicQos& qos, fdds::DataReaderQos& reader_qos);

/// A new type support object for the topic's generated type.
fdds::TopicDataType* make_type_support(Topic topic);

class ParticipantCore {
 public:
  explicit ParticipantCore(const ParticipantOptions& options);
  ~ParticipantCore();
  ParticipantCore(const ParticipantCore&) = delete;
  ParticipantCore& operator=(const ParticipantCore&) = delete;

  /// The topic entity, created (and its type registered) on first use.
  fdds::Topic* topic(Topic topic);
  /// The other participants alive on the domain (kept from discovery callbacks).
  std::vector<PeerParticipant> peers() const;

  const ParticipantOptions options;

 private:
  /// Keeps what discovery says of the other participants (Fast DDS tells through a listener).
  class PeerListener : public fdds::DomainParticipantListener {
   public:
    void on_participant_discovery(fdds::DomainParticipant*, fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
    std::vector<PeerParticipant> peers() const;

   private:
    mutable std::mutex mutex_;
    std::map<fastrtps::rtps::GUID_t, PeerParticipant> peers_;
  };
  PeerListener listener_;  // before `participant`: it must outlive it

 public:
  fdds::DomainParticipant* const participant;

 private:
  std::mutex mutex_;
  std::array<fdds::Topic*, kTopicCount> topics_{};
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
  fdds::Publisher* publisher_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
};

class WaitSetCore;

class ReaderCore : private fdds::DataReaderListener {
 public:
  ReaderCore(std::shared_ptr<ParticipantCore> participant, Topic topic, const EndpointOptions& options);
  ~ReaderCore() override;
  ReaderCore(const ReaderCore&) = delete;
  ReaderCore& operator=(const ReaderCore&) = delete;

  /// Takes up to `max_samples` samples with valid data and calls
  /// `consume(const WireType&)` on each; returns how many. Samples that only
  /// carry an instance state change are skipped.
  template <class WireType, class Consume>
  std::size_t take(std::size_t max_samples, Consume consume);
  bool wait(std::chrono::nanoseconds timeout);
  ReaderStatus status() const;
  void on_data_available(std::function<void()> callback);

  /// The condition a WaitSet attaches: "holds samples not yet taken".
  fdds::ReadCondition& condition() const noexcept { return *condition_; }
  /// Bookkeeping so that a reader destroyed while attached detaches itself.
  void linked(WaitSetCore* waitset);
  void unlinked(WaitSetCore* waitset);

  const Topic topic;

 private:
  void on_liveliness_changed(fdds::DataReader* reader, const fdds::LivelinessChangedStatus& status) override;
  void on_data_available(fdds::DataReader* reader) override;

  std::shared_ptr<ParticipantCore> participant_;
  fdds::Subscriber* subscriber_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
  fdds::ReadCondition* condition_ = nullptr;
  std::atomic<std::int32_t> alive_writers_{0};
  std::atomic<std::int64_t> liveliness_lost_{0};
  DataCallback data_callback_;
  std::vector<WaitSetCore*> waitsets_;  // guarded by links_mutex()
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
  /// Called by a ReaderCore being destroyed (links_mutex() held).
  void forget(ReaderCore& reader);

 private:
  fdds::WaitSet waitset_;
  fdds::GuardCondition guard_;
  std::vector<ReaderCore*> readers_;  // guarded by links_mutex()
};

/// Guards the links between readers and wait sets.
std::mutex& links_mutex();

template <class WireType, class Consume>
std::size_t ReaderCore::take(std::size_t max_samples, Consume consume) {
  WireType wire{};
  fdds::SampleInfo info;
  std::size_t taken = 0;
  while (taken < max_samples && reader_->take_next_sample(&wire, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    consume(static_cast<const WireType&>(wire));
    ++taken;
  }
  return taken;
}

}  // namespace upwash::dds::detail
