// Vendor-neutral parts of the DDS layer: validation and the waits built on status().
#include <cstdlib>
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
  if (options.user_data.size() > kMaxUserData) {
    throw Error("participant user data has " + std::to_string(options.user_data.size()) + " bytes; at most " +
                std::to_string(kMaxUserData) + " are allowed");
  }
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

namespace upwash::dds {

const std::vector<VendorProfile>& vendor_profiles() {
  static const std::vector<VendorProfile> table{{"fastdds", "FASTRTPS_DEFAULT_PROFILES_FILE", ""},
                                                {"cyclonedds", "CYCLONEDDS_URI", "file://"}};
  return table;
}

namespace {
const VendorProfile& own_profile() {
  for (const VendorProfile& v : vendor_profiles())
    if (v.vendor == vendor_name()) return v;
  std::abort();  // not reached: vendor_profiles() has a row for every backend
}
}  // namespace

std::string_view vendor_profile_variable() noexcept { return own_profile().variable; }

std::string vendor_profile_value(std::string_view path) { return own_profile().value(path); }

}  // namespace upwash::dds
