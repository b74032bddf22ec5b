// Fast DDS backend: writers and readers.
#include <algorithm>
#include <string>

#include "core.hpp"
#include "internal.hpp"

namespace upwash::dds::detail {
namespace {

template <class EntityQos>
void set_partition(EntityQos& qos, const ParticipantOptions& participant, const EndpointOptions& options) {
  const std::string partition = run_partition(participant.run_id, options.partition);
  if (!partition.empty()) qos.partition().push_back(partition.c_str());
}

}  // namespace

// ---- WriterCore -------------------------------------------------------------

WriterCore::WriterCore(std::shared_ptr<ParticipantCore> participant, Topic topic_in, const EndpointOptions& options)
    : topic(topic_in), participant_(std::move(participant)) {
  fdds::Topic* topic_entity = participant_->topic(topic);
  fdds::DomainParticipant* dp = participant_->participant;
  fdds::PublisherQos publisher_qos = dp->get_default_publisher_qos();
  set_partition(publisher_qos, participant_->options, options);
  publisher_ = dp->create_publisher(publisher_qos);
  if (publisher_ == nullptr) throw Error(describe("creating a publisher", topic, "Fast DDS refused"));

  fdds::DataWriterQos writer_qos = publisher_->get_default_datawriter_qos();
  apply(topic_qos(topic, participant_->options.qos), writer_qos);
  writer_ = publisher_->create_datawriter(topic_entity, writer_qos);
  if (writer_ == nullptr) {
    dp->delete_publisher(publisher_);
    throw Error(describe("creating a writer", topic, "Fast DDS refused (see its log)"));
  }
}

WriterCore::~WriterCore() {
  publisher_->delete_datawriter(writer_);
  participant_->participant->delete_publisher(publisher_);
}

// Fast DDS takes the sample as void* but does not modify it.
void WriterCore::write(const void* wire_sample) {
  if (!writer_->write(const_cast<void*>(wire_sample))) {
    throw Error(describe("write", topic, "Fast DDS refused (history or instance limit full, or timed out)"));
  }
}

void WriterCore::dispose(const void* wire_sample) {
  const ReturnCode_t result = writer_->dispose(const_cast<void*>(wire_sample), fdds::HANDLE_NIL);
  if (result != ReturnCode_t::RETCODE_OK) {
    throw Error(describe("dispose", topic, "Fast DDS error " + std::to_string(result())));
  }
}

WriterStatus WriterCore::status() const {
  WriterStatus status;
  fdds::PublicationMatchedStatus matched;
  writer_->get_publication_matched_status(matched);
  status.matched_readers = matched.current_count;
  fdds::LivelinessLostStatus lost;
  writer_->get_liveliness_lost_status(lost);
  status.liveliness_lost_count = lost.total_count;
  fdds::OfferedDeadlineMissedStatus missed;
  writer_->get_offered_deadline_missed_status(missed);
  status.deadline_missed_count = missed.total_count;
  fdds::OfferedIncompatibleQosStatus incompatible;
  writer_->get_offered_incompatible_qos_status(incompatible);
  status.incompatible_qos_count = incompatible.total_count;
  return status;
}

bool WriterCore::wait_for_acknowledgments(std::chrono::nanoseconds timeout) const {
  return writer_->wait_for_acknowledgments(to_duration(timeout, false)) == ReturnCode_t::RETCODE_OK;
}

// ---- ReaderCore -------------------------------------------------------------

ReaderCore::ReaderCore(std::shared_ptr<ParticipantCore> participant, Topic topic_in, const EndpointOptions& options)
    : topic(topic_in), participant_(std::move(participant)) {
  fdds::Topic* topic_entity = participant_->topic(topic);
  fdds::DomainParticipant* dp = participant_->participant;
  fdds::SubscriberQos subscriber_qos = dp->get_default_subscriber_qos();
  set_partition(subscriber_qos, participant_->options, options);
  subscriber_ = dp->create_subscriber(subscriber_qos);
  if (subscriber_ == nullptr) throw Error(describe("creating a subscriber", topic, "Fast DDS refused"));

  fdds::DataReaderQos reader_qos = subscriber_->get_default_datareader_qos();
  apply(topic_qos(topic, participant_->options.qos), reader_qos);
  // The listener counts liveliness changes and calls the data callback, if one is set; data is
  // otherwise taken by polling or a WaitSet.
  reader_ = subscriber_->create_datareader(
      topic_entity, reader_qos, this, fdds::StatusMask::liveliness_changed() << fdds::StatusMask::data_available());
  if (reader_ == nullptr) {
    dp->delete_subscriber(subscriber_);
    throw Error(describe("creating a reader", topic, "Fast DDS refused (see its log)"));
  }
  condition_ =
      reader_->create_readcondition(fdds::NOT_READ_SAMPLE_STATE, fdds::ANY_VIEW_STATE, fdds::ANY_INSTANCE_STATE);
  if (condition_ == nullptr) {
    subscriber_->delete_datareader(reader_);
    dp->delete_subscriber(subscriber_);
    throw Error(describe("creating a read condition", topic, "Fast DDS refused"));
  }
}

ReaderCore::~ReaderCore() {
  {
    std::lock_guard lock(links_mutex());
    for (WaitSetCore* waitset : waitsets_) waitset->forget(*this);
    waitsets_.clear();
  }
  reader_->set_listener(nullptr);
  data_callback_.set({});  // waits for a call in progress
  reader_->delete_readcondition(condition_);
  subscriber_->delete_datareader(reader_);
  participant_->participant->delete_subscriber(subscriber_);
}

bool ReaderCore::wait(std::chrono::nanoseconds timeout) {
  return reader_->wait_for_unread_message(to_duration(timeout, false));
}

ReaderStatus ReaderCore::status() const {
  ReaderStatus status;
  fdds::SubscriptionMatchedStatus matched;
  reader_->get_subscription_matched_status(matched);
  status.matched_writers = matched.current_count;
  status.alive_writers = alive_writers_.load();
  status.liveliness_lost_count = liveliness_lost_.load();
  fdds::RequestedDeadlineMissedStatus missed;
  reader_->get_requested_deadline_missed_status(missed);
  status.deadline_missed_count = missed.total_count;
  fdds::SampleLostStatus lost;
  reader_->get_sample_lost_status(lost);
  status.sample_lost_count = lost.total_count;
  fdds::RequestedIncompatibleQosStatus incompatible;
  reader_->get_requested_incompatible_qos_status(incompatible);
  status.incompatible_qos_count = incompatible.total_count;
  return status;
}

void ReaderCore::on_liveliness_changed(fdds::DataReader* /*reader*/, const fdds::LivelinessChangedStatus& status) {
  // Fast DDS hands each change once (it resets the *_change fields after the
  // callback), so the losses can be summed. status() never reads this status
  // itself, which would reset the changes under the listener's feet.
  alive_writers_.store(status.alive_count);
  if (status.alive_count_change < 0) liveliness_lost_.fetch_add(-status.alive_count_change);
}

void ReaderCore::on_data_available(std::function<void()> callback) { data_callback_.set(std::move(callback)); }

void ReaderCore::on_data_available(fdds::DataReader* /*reader*/) { data_callback_(); }

void ReaderCore::linked(WaitSetCore* waitset) { waitsets_.push_back(waitset); }

void ReaderCore::unlinked(WaitSetCore* waitset) { std::erase(waitsets_, waitset); }

}  // namespace upwash::dds::detail
