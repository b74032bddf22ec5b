// Vendor-neutral parts of the DDS layer: validation and the waits built on status().
#include <cstring>
#include <string>

#include "internal.hpp"
#include "upwash/dds/reader.hpp"
#include "upwash/dds/writer.hpp"

namespace upwash::dds::detail {

void validate(const ParticipantOptions& options) {
  if (options.domain_id < 0 || options.domain_id > kMaxDomainId) {
    throw Error("DDS domain id " + std::to_string(options.domain_id) + " is outside 0.." +
                std::to_string(kMaxDomainId));
  }
  if (options.qos.deadline.count() < 0) throw Error("DDS deadline must not be negative");
  if (options.qos.liveliness_lease.count() < 0) throw Error("DDS liveliness lease must not be negative");
}

void require_bounded(std::string_view value, std::size_t max_length, std::string_view field) {
  if (value.size() > max_length) {
    throw Error(std::string(field) + " \"" + std::string(value) + "\" has " + std::to_string(value.size()) +
                " characters; the wire allows at most " + std::to_string(max_length));
  }
}

std::string from_char_array(const char* chars, std::size_t capacity) {
  return std::string(chars, strnlen(chars, capacity));
}

std::string describe(std::string_view what, Topic topic, std::string_view reason) {
  std::string text(what);
  text.append(" on ").append(topic_name(topic)).append(": ").append(reason);
  return text;
}

}  // namespace upwash::dds::detail

namespace upwash::dds {

bool WriterBase::wait_for_matched(std::int32_t count, std::chrono::nanoseconds timeout) const {
  return detail::poll_until(timeout, [&] { return status().matched_readers >= count; });
}

bool ReaderBase::wait_for_matched(std::int32_t count, std::chrono::nanoseconds timeout) const {
  return detail::poll_until(timeout, [&] { return status().matched_writers >= count; });
}

}  // namespace upwash::dds
