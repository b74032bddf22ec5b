// The members of the public classes (Participant, Writer, Reader, WaitSet)
// that only forward to the backend's cores, written once for both backends.
// Each backend's glue.cpp includes its core.hpp and wire.hpp, then this file.
//
// A backend provides, in namespace upwash::dds::detail:
//   ParticipantCore(const ParticipantOptions&), member `options`, peers() (the other
//     participants alive on the domain, with the user data they announce);
//   WriterCore(shared_ptr<ParticipantCore>, Topic, const EndpointOptions&) with
//     write(const void*), dispose(const void*), status(),
//     wait_for_acknowledgments(ns), member `topic`;
//   ReaderCore(same arguments) with take<WireType>(max, consume(const WireType&)),
//     wait(ns), status(), on_data_available(std::function<void()>), member `topic`;
//   WaitSetCore(shared_ptr<ParticipantCore>) with attach, detach, wait, wake;
//   Wire<Msg>::type, to_wire(const Msg&, Wire<Msg>::type&), from_wire(const Wire<Msg>::type&),
//   serialize_wire<Msg>(const Wire<Msg>::type&) (encapsulation header, then CDR) and
//   deserialize_wire<Msg>(span of bytes, Wire<Msg>::type&) -> bool, the vendor's own code.
#pragma once

#include <memory>
#include <utility>

#include "internal.hpp"
#include "through_wire.hpp"
#include "upwash/dds/participant.hpp"
#include "upwash/dds/reader.hpp"
#include "upwash/dds/serialized.hpp"
#include "upwash/dds/waitset.hpp"
#include "upwash/dds/writer.hpp"

namespace upwash::dds {

namespace detail {
inline const std::shared_ptr<ParticipantCore>& require(const Participant& participant) {
  if (!participant.core()) throw Error("DDS entity created on a moved-from Participant");
  return participant.core();
}
}  // namespace detail

// ---- Participant ------------------------------------------------------------

Participant::Participant(const ParticipantOptions& options)
    : core_(std::make_shared<detail::ParticipantCore>(options)) {}
Participant::~Participant() = default;
Participant::Participant(Participant&&) noexcept = default;
Participant& Participant::operator=(Participant&&) noexcept = default;

std::int32_t Participant::domain_id() const noexcept { return core_->options.domain_id; }

const std::string& Participant::name() const noexcept { return core_->options.name; }

const QosOptions& Participant::qos_options() const noexcept { return core_->options.qos; }

std::vector<PeerParticipant> Participant::peers() const { return core_->peers(); }

// ---- WriterBase, Writer<Msg> ------------------------------------------------

WriterBase::WriterBase(const Participant& participant, Topic topic, const EndpointOptions& options)
    : core_(std::make_unique<detail::WriterCore>(detail::require(participant), topic, options)) {}
WriterBase::~WriterBase() = default;
WriterBase::WriterBase(WriterBase&&) noexcept = default;
WriterBase& WriterBase::operator=(WriterBase&&) noexcept = default;

WriterStatus WriterBase::status() const { return core_->status(); }

bool WriterBase::wait_for_acknowledgments(std::chrono::nanoseconds timeout) const {
  return core_->wait_for_acknowledgments(timeout);
}

std::string_view WriterBase::topic_name() const noexcept { return dds::topic_name(core_->topic); }

template <class Msg>
Writer<Msg>::Writer(const Participant& participant, const EndpointOptions& options)
    : WriterBase(participant, topic_of<Msg>, options) {}

template <class Msg>
void Writer<Msg>::write(const Msg& sample) {
  typename detail::Wire<Msg>::type wire{};
  detail::to_wire(sample, wire);
  core_->write(&wire);
}

template <class Msg>
void Writer<Msg>::dispose(const Msg& sample) {
  typename detail::Wire<Msg>::type wire{};
  detail::to_wire(sample, wire);
  core_->dispose(&wire);
}

// ---- ReaderBase, Reader<Msg> ------------------------------------------------

ReaderBase::ReaderBase(const Participant& participant, Topic topic, const EndpointOptions& options)
    : core_(std::make_unique<detail::ReaderCore>(detail::require(participant), topic, options)) {}
ReaderBase::~ReaderBase() = default;
ReaderBase::ReaderBase(ReaderBase&&) noexcept = default;
ReaderBase& ReaderBase::operator=(ReaderBase&&) noexcept = default;

bool ReaderBase::wait(std::chrono::nanoseconds timeout) { return core_->wait(timeout); }

ReaderStatus ReaderBase::status() const { return core_->status(); }

void ReaderBase::on_data_available(std::function<void()> callback) { core_->on_data_available(std::move(callback)); }

std::string_view ReaderBase::topic_name() const noexcept { return dds::topic_name(core_->topic); }

template <class Msg>
Reader<Msg>::Reader(const Participant& participant, const EndpointOptions& options)
    : ReaderBase(participant, topic_of<Msg>, options) {}

template <class Msg>
std::size_t Reader<Msg>::take(std::vector<Msg>& out, std::size_t max_samples) {
  using WireType = typename detail::Wire<Msg>::type;
  return core_->template take<WireType>(max_samples,
                                        [&out](const WireType& wire) { out.push_back(detail::from_wire(wire)); });
}

template <class Msg>
std::vector<Msg> Reader<Msg>::take(std::size_t max_samples) {
  std::vector<Msg> out;
  take(out, max_samples);
  return out;
}

template <class Msg>
std::optional<Msg> Reader<Msg>::take_one() {
  std::vector<Msg> out;
  if (take(out, 1) == 0) return std::nullopt;
  return std::move(out.front());
}

template <class Msg>
Msg detail::through_wire(const Msg& sample) {
  typename detail::Wire<Msg>::type wire{};
  detail::to_wire(sample, wire);
  return detail::from_wire(wire);
}

template <class Msg>
std::vector<std::uint8_t> serialize(const Msg& sample) {
  typename detail::Wire<Msg>::type wire{};
  detail::to_wire(sample, wire);
  return detail::serialize_wire<Msg>(wire);
}

template <class Msg>
std::optional<Msg> deserialize(std::span<const std::uint8_t> bytes) {
  typename detail::Wire<Msg>::type wire{};
  if (!detail::deserialize_wire<Msg>(bytes, wire)) return std::nullopt;
  return detail::from_wire(wire);
}

#define UPWASH_DDS_INSTANTIATE(Msg)                                                    \
  template class Writer<Msg>;                                                          \
  template class Reader<Msg>;                                                          \
  template Msg detail::through_wire(const Msg&);                                       \
  template std::vector<std::uint8_t> serialize(const Msg&);                            \
  template std::optional<Msg> deserialize(std::span<const std::uint8_t>);
UPWASH_DDS_FOR_EACH_MESSAGE(UPWASH_DDS_INSTANTIATE)
#undef UPWASH_DDS_INSTANTIATE

// ---- WaitSet ----------------------------------------------------------------

WaitSet::WaitSet(const Participant& participant)
    : core_(std::make_unique<detail::WaitSetCore>(detail::require(participant))) {}
WaitSet::~WaitSet() = default;
WaitSet::WaitSet(WaitSet&&) noexcept = default;
WaitSet& WaitSet::operator=(WaitSet&&) noexcept = default;

void WaitSet::attach(ReaderBase& reader) { core_->attach(reader.core()); }

void WaitSet::detach(ReaderBase& reader) { core_->detach(reader.core()); }

std::size_t WaitSet::wait(std::chrono::nanoseconds timeout) { return core_->wait(timeout); }

void WaitSet::wake() { core_->wake(); }

}  // namespace upwash::dds
