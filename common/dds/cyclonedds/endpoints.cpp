// Cyclone DDS backend: writers and readers.
#include <string>

#include "core.hpp"
#include "internal.hpp"

namespace upwash::dds::detail {
namespace {

// Every endpoint gets its own publisher or subscriber, so that its partition
// is its own (partitions are a publisher/subscriber policy in DDS).
dds_entity_t create_group(const ParticipantCore& participant, bool publisher, const EndpointOptions& options) {
  dds_qos_t* qos = dds_create_qos();
  const std::string partition = run_partition(participant.options.run_id, options.partition);
  if (!partition.empty()) dds_qset_partition1(qos, partition.c_str());
  const dds_entity_t group = publisher ? dds_create_publisher(participant.participant(), qos, nullptr)
                                       : dds_create_subscriber(participant.participant(), qos, nullptr);
  dds_delete_qos(qos);
  return group;
}

}  // namespace

// ---- WriterCore -------------------------------------------------------------

WriterCore::WriterCore(std::shared_ptr<ParticipantCore> participant, Topic topic_in, const EndpointOptions& options)
    : topic(topic_in), participant_(std::move(participant)) {
  const dds_entity_t topic_entity = participant_->topic(topic);
  publisher_ = Entity(create_group(*participant_, true, options));
  if (publisher_.get() < 0) throw Error(describe("creating a publisher", topic, reason(publisher_.get())));
  dds_qos_t* qos = make_endpoint_qos(topic_qos(topic, participant_->options.qos));
  writer_ = dds_create_writer(publisher_.get(), topic_entity, qos, nullptr);
  dds_delete_qos(qos);
  if (writer_ < 0) throw Error(describe("creating a writer", topic, reason(writer_)));
}

WriterCore::~WriterCore() = default;  // deleting the publisher deletes the writer

void WriterCore::write(const void* wire_sample) {
  const dds_return_t result = dds_write(writer_, wire_sample);
  if (result != DDS_RETCODE_OK) throw Error(describe("write", topic, reason(result)));
}

void WriterCore::dispose(const void* wire_sample) {
  const dds_return_t result = dds_dispose(writer_, wire_sample);
  if (result != DDS_RETCODE_OK) throw Error(describe("dispose", topic, reason(result)));
}

WriterStatus WriterCore::status() const {
  WriterStatus status;
  dds_publication_matched_status_t matched{};
  dds_get_publication_matched_status(writer_, &matched);
  status.matched_readers = static_cast<std::int32_t>(matched.current_count);
  dds_liveliness_lost_status_t lost{};
  dds_get_liveliness_lost_status(writer_, &lost);
  status.liveliness_lost_count = lost.total_count;
  dds_offered_deadline_missed_status_t missed{};
  dds_get_offered_deadline_missed_status(writer_, &missed);
  status.deadline_missed_count = missed.total_count;
  dds_offered_incompatible_qos_status_t incompatible{};
  dds_get_offered_incompatible_qos_status(writer_, &incompatible);
  status.incompatible_qos_count = incompatible.total_count;
  return status;
}

bool WriterCore::wait_for_acknowledgments(std::chrono::nanoseconds timeout) const {
  return dds_wait_for_acks(writer_, to_duration(timeout, false)) == DDS_RETCODE_OK;
}

// ---- ReaderCore -------------------------------------------------------------

ReaderCore::ReaderCore(std::shared_ptr<ParticipantCore> participant, Topic topic_in, const EndpointOptions& options)
    : topic(topic_in), participant_(std::move(participant)) {
  const dds_entity_t topic_entity = participant_->topic(topic);
  subscriber_ = Entity(create_group(*participant_, false, options));
  if (subscriber_.get() < 0) throw Error(describe("creating a subscriber", topic, reason(subscriber_.get())));

  // The listener counts liveliness changes and calls the data callback, if one is set; data is
  // otherwise taken by polling or a WaitSet.
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_liveliness_changed_arg(listener, &ReaderCore::on_liveliness_changed, this, true);
  dds_lset_data_available_arg(listener, &ReaderCore::on_data, this, true);
  dds_qos_t* qos = make_endpoint_qos(topic_qos(topic, participant_->options.qos));
  reader_ = dds_create_reader(subscriber_.get(), topic_entity, qos, listener);
  dds_delete_qos(qos);
  dds_delete_listener(listener);
  if (reader_ < 0) throw Error(describe("creating a reader", topic, reason(reader_)));

  condition_ = dds_create_readcondition(reader_, DDS_ANY_STATE);
  if (condition_ < 0) throw Error(describe("creating a read condition", topic, reason(condition_)));
  waitset_ = Entity(dds_create_waitset(participant_->participant()));
  if (waitset_.get() < 0) throw Error(describe("creating a wait set", topic, reason(waitset_.get())));
  const dds_return_t attached = dds_waitset_attach(waitset_.get(), condition_, 0);
  if (attached != DDS_RETCODE_OK) throw Error(describe("attaching a read condition", topic, reason(attached)));
}

// Members go in reverse order: the subscriber (reader, condition, listener)
// before the wait set; Cyclone detaches the condition from wait sets itself.
ReaderCore::~ReaderCore() = default;

bool ReaderCore::wait(std::chrono::nanoseconds timeout) {
  return dds_waitset_wait(waitset_.get(), nullptr, 0, to_duration(timeout, false)) > 0;
}

ReaderStatus ReaderCore::status() const {
  ReaderStatus status;
  dds_subscription_matched_status_t matched{};
  dds_get_subscription_matched_status(reader_, &matched);
  status.matched_writers = static_cast<std::int32_t>(matched.current_count);
  status.alive_writers = alive_writers_.load();
  status.liveliness_lost_count = liveliness_lost_.load();
  dds_requested_deadline_missed_status_t missed{};
  dds_get_requested_deadline_missed_status(reader_, &missed);
  status.deadline_missed_count = missed.total_count;
  dds_sample_lost_status_t lost{};
  dds_get_sample_lost_status(reader_, &lost);
  status.sample_lost_count = lost.total_count;
  dds_requested_incompatible_qos_status_t incompatible{};
  dds_get_requested_incompatible_qos_status(reader_, &incompatible);
  status.incompatible_qos_count = incompatible.total_count;
  return status;
}

void ReaderCore::on_data_available(std::function<void()> callback) { data_callback_.set(std::move(callback)); }

void ReaderCore::on_data(dds_entity_t /*reader*/, void* self) { static_cast<ReaderCore*>(self)->data_callback_(); }

void ReaderCore::on_liveliness_changed(dds_entity_t /*reader*/, dds_liveliness_changed_status_t status, void* self) {
  // Registered with reset_on_invoke: each change is handed over once, so the
  // losses can be summed. status() never reads this status itself.
  auto* core = static_cast<ReaderCore*>(self);
  core->alive_writers_.store(static_cast<std::int32_t>(status.alive_count));
  if (status.alive_count_change < 0) core->liveliness_lost_.fetch_add(-status.alive_count_change);
}

}  // namespace upwash::dds::detail
